#pragma once
// Frames and VTK files written on a thread of their own, from copies
// (docs/architecture.md rule 7): the run hands a FrameData over and steps on
// while the frame is drawn and written. The run waits only when `max_queued`
// copies are already waiting, which bounds the memory they take.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_data.hpp"
#include "render/frame_renderer.hpp"

namespace gfem::render {

struct PipelineSettings {
  std::filesystem::path dir;  // the run's output folder: frames/, vtk/ and the .pvd files go in it
  FrameStyle style;
  ExplicitCamera camera;
  std::vector<std::uint64_t> frame_steps;  // sorted: frame k is drawn at frame_steps[k]
  std::vector<std::uint64_t> vtk_steps;    // sorted: VTK output k is written at vtk_steps[k]
  bool vtk_contacts = false;
  std::size_t max_queued = 3;
  // The pipeline removes nothing: a fresh run's folder is cleared of an
  // earlier run's files beforehand, from gfem's manifest (tasks/output_folder.hpp).
};

struct PipelineReport {
  std::size_t frames = 0;
  std::size_t vtk_outputs = 0;
  double median_frame_s = 0.0;  // wall time to draw and write one PNG
  double waited_s = 0.0;        // wall time the run spent waiting for a free slot
};

// FRAMES_DIR/frame_NNNNN.png, NNNNN the frame's index in its series (a run
// draws into DIR/frames): names that sort in time order, and the pattern
// frame_%05d.png that ffmpeg reads.
std::filesystem::path frame_file(const std::filesystem::path& frames_dir, std::size_t index);

// Every file the pipeline may write for these settings, relative to
// settings.dir (for the folder's manifest, tasks/output_manifest.hpp); walls
// files only when the scene has walls (shells, rigid triangles), solids files
// only when it has tetrahedra.
std::vector<std::string> pipeline_files(const PipelineSettings& settings, bool with_walls, bool with_solids = false);

class OutputPipeline {
 public:
  explicit OutputPipeline(PipelineSettings settings);
  ~OutputPipeline();  // finishes; an error it finds then is dropped (call finish() to see it)
  OutputPipeline(const OutputPipeline&) = delete;
  OutputPipeline& operator=(const OutputPipeline&) = delete;

  // Whether anything is due at this step.
  bool wants(std::uint64_t step) const;
  // Queues a copy; throws std::runtime_error if an earlier frame or file failed.
  void submit(FrameData frame);
  // Waits until everything queued so far is written, and takes more after;
  // throws the first failure. Before a checkpoint: a run resumed from it
  // then finds every earlier frame and file in place.
  void drain();
  // Waits until everything queued is written; throws the first failure.
  PipelineReport finish();

 private:
  void work();

  PipelineSettings settings_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<FrameData> queue_;
  bool closing_ = false;
  std::string failure_;
  PipelineReport report_;
  std::vector<double> frame_seconds_;
  std::thread worker_;  // last: starts after everything it uses exists
};

}  // namespace gfem::render
