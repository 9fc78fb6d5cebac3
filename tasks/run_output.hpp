#pragma once
// The run's CSV files: series.csv (energies and contacts in time) and one
// probe_<id>.csv per probed sphere. Rows are the synchronised state of a step.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "tasks/simulation.hpp"

namespace gfem {

class RunOutput {
 public:
  // Creates dir (if needed) and the files with their headers.
  RunOutput(const std::filesystem::path& dir, std::vector<std::uint32_t> probed_spheres);
  ~RunOutput();
  RunOutput(const RunOutput&) = delete;
  RunOutput& operator=(const RunOutput&) = delete;

  // Appends the rows for the step just taken.
  void write_rows(const Simulation& sim);
  void flush();

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  using File = std::unique_ptr<std::FILE, FileCloser>;
  File series_;
  std::vector<std::uint32_t> probed_;
  std::vector<File> probes_;
  SynchronisedState state_;  // reused between rows
};

}  // namespace gfem
