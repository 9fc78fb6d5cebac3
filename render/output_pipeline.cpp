#include "render/output_pipeline.hpp"

#include <fmt/format.h>
#include <tbb/tick_count.h>

#include <algorithm>
#include <exception>
#include <memory>
#include <optional>

#include "render/vtk_files.hpp"

namespace gfem::render {

std::filesystem::path frame_file(const std::filesystem::path& frames_dir, std::size_t index) {
  return frames_dir / fmt::format("frame_{:05d}.png", index);
}

namespace {
// The index of `step` in the sorted `steps`, if it is there.
std::optional<std::size_t> index_of(const std::vector<std::uint64_t>& steps, std::uint64_t step) {
  const auto it = std::lower_bound(steps.begin(), steps.end(), step);
  if (it == steps.end() || *it != step) return std::nullopt;
  return static_cast<std::size_t>(it - steps.begin());
}
}  // namespace

std::vector<std::string> pipeline_files(const PipelineSettings& settings, bool with_walls, bool with_solids) {
  std::vector<std::string> files;
  for (std::size_t k = 0; k < settings.frame_steps.size(); ++k)
    files.push_back(frame_file("frames", k).generic_string());
  for (std::size_t k = 0; k < settings.vtk_steps.size(); ++k) {
    files.push_back(particles_vtk_path(k).generic_string());
    if (with_walls) files.push_back(walls_vtk_path(k).generic_string());
    if (with_solids) files.push_back(solids_vtk_path(k).generic_string());
    if (settings.vtk_contacts) files.push_back(contacts_vtk_path(k).generic_string());
  }
  if (!settings.vtk_steps.empty()) {
    files.push_back("particles.pvd");
    if (with_walls) files.push_back("walls.pvd");
    if (with_solids) files.push_back("solids.pvd");
    if (settings.vtk_contacts) files.push_back("contacts.pvd");
  }
  return files;
}

OutputPipeline::OutputPipeline(PipelineSettings settings)
    : settings_(std::move(settings)), worker_([this] { work(); }) {}

OutputPipeline::~OutputPipeline() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

bool OutputPipeline::wants(std::uint64_t step) const {
  return index_of(settings_.frame_steps, step) || index_of(settings_.vtk_steps, step);
}

void OutputPipeline::submit(FrameData frame) {
  std::unique_lock lock(mutex_);
  if (queue_.size() >= settings_.max_queued) {
    const auto start = tbb::tick_count::now();
    changed_.wait(lock, [&] { return queue_.size() < settings_.max_queued || !failure_.empty(); });
    report_.waited_s += (tbb::tick_count::now() - start).seconds();
  }
  if (!failure_.empty()) throw std::runtime_error(failure_);
  queue_.push_back(std::move(frame));
  lock.unlock();
  changed_.notify_all();
}

void OutputPipeline::drain() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() || !failure_.empty(); });
  if (!failure_.empty()) throw std::runtime_error(failure_);
}

PipelineReport OutputPipeline::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (!failure_.empty()) throw std::runtime_error(failure_);
  if (!frame_seconds_.empty()) {
    std::vector<double> s = frame_seconds_;
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(s.size() / 2), s.end());
    report_.median_frame_s = s[s.size() / 2];
  }
  return report_;
}

void OutputPipeline::work() {
  // The OpenGL context and VTK's pipeline live on this thread only.
  std::unique_ptr<FrameRenderer> renderer;
  std::optional<VtkSeries> series;
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;  // closing, and everything is written
    FrameData frame = std::move(queue_.front());
    lock.unlock();
    try {
      if (const auto k = index_of(settings_.vtk_steps, frame.step)) {
        if (!series) {
          // A resumed run continues the series: it keeps what came before its first instant.
          series = frame.step == settings_.vtk_steps.front() ? VtkSeries(settings_.dir)
                                                               : VtkSeries::resume(settings_.dir, frame.time);
        }
        write_vtk_snapshot(settings_.dir, *k, frame, settings_.vtk_contacts, *series);
        ++report_.vtk_outputs;
      }
      if (const auto k = index_of(settings_.frame_steps, frame.step)) {
        const auto start = tbb::tick_count::now();
        if (!renderer) {
          std::filesystem::create_directories(settings_.dir / "frames");
          renderer = std::make_unique<FrameRenderer>(settings_.style, settings_.camera);
        }
        renderer->draw_png(frame, frame_file(settings_.dir / "frames", *k));
        frame_seconds_.push_back((tbb::tick_count::now() - start).seconds());
        ++report_.frames;
      }
    } catch (const std::exception& e) {
      lock.lock();
      failure_ = e.what();
      queue_.clear();
      lock.unlock();
      changed_.notify_all();
      return;
    }
    lock.lock();
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();
  }
}

}  // namespace gfem::render
