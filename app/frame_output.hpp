#pragma once
// The frames and VTK files a scenario's [output] table asks for, wired into
// a run: schedules, copies between steps, and the render/ pipeline that
// draws and writes them on its own thread.
#include <memory>
#include <string>
#include <vector>

#include "scenarios/scenario.hpp"
#include "tasks/run_driver.hpp"

namespace gfem {

class FrameOutput {
 public:
  // From the scenario as parsed (before its model moves into the
  // simulation): the camera is fitted to the initial scene and layers are
  // counted in it. Throws ScenarioError at [output] if this gfem was built
  // without rendering and the scenario asks for frames or VTK files.
  // It writes nothing until the run hands it a snapshot.
  FrameOutput(const Scenario& scenario, const RunPlan& plan);
  ~FrameOutput();

  bool active() const;
  // Every file it may write, relative to the output folder (for the
  // folder's manifest, tasks/output_manifest.hpp).
  std::vector<std::string> planned_files() const;
  // Sets plan.snapshot_steps and plan.on_snapshot.
  void attach(RunPlan& plan);
  // Waits for the last frame and file; prints what was written to stdout.
  // Throws std::runtime_error if a frame or file could not be written.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gfem
