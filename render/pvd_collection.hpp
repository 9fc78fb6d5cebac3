#pragma once
// A ParaView collection (.pvd): the time series of one kind of VTK file,
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="0.001" part="0" file="vtk/particles_00000.vtp"/>
//       ...
// with file paths relative to the .pvd's folder and times printed so that
// they read back to the same double.
#include <filesystem>
#include <vector>

namespace gfem::render {

struct PvdEntry {
  double time_s = 0.0;
  std::filesystem::path file;  // read_pvd: resolved against the .pvd's folder; PvdCollection: as written
};

class PvdCollection {
 public:
  // A new, empty series. Nothing is written until the first add, so a file
  // of an earlier run stays as it was until then.
  explicit PvdCollection(std::filesystem::path pvd_file);

  // For a run restarted from a checkpoint at `time_s`: the entries of an
  // existing `pvd_file` strictly before time_s (the restarted run writes its
  // own from there on), or none if there is no such file. Throws
  // std::runtime_error when the file exists but cannot be read.
  static PvdCollection resume(std::filesystem::path pvd_file, double time_s);

  // Appends an entry and rewrites the whole .pvd atomically
  // (write_file_atomically), so that a killed run leaves a valid file listing
  // the data sets that were written before it. Call it after the data set
  // itself is published. The rewrite costs O(entries): fine for thousands of
  // outputs. Throws std::invalid_argument for a non-finite time or a time
  // before the last one (a restart that did not resume), std::runtime_error when the file cannot be written.
  void add(double time_s, const std::filesystem::path& dataset_relative_path);

  const std::filesystem::path& file() const { return pvd_file_; }
  const std::vector<PvdEntry>& entries() const { return entries_; }  // paths relative to file()'s folder

 private:
  void write() const;
  std::filesystem::path pvd_file_;
  std::vector<PvdEntry> entries_;
};

// The entries of a .pvd in file order, each path resolved against the .pvd's
// folder. Throws std::runtime_error naming the file (and the line, where the
// XML parser gives one) when it is missing, not XML, not a collection, or a
// DataSet lacks a usable timestep or file.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& pvd_file);

}  // namespace gfem::render
