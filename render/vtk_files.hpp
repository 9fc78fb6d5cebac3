#pragma once
// VTK XML files for ParaView, written atomically, and read back for
// `gfem render`.
//
// Layout under a run's output folder DIR:
//   DIR/particles.pvd, DIR/walls.pvd, DIR/solids.pvd, DIR/contacts.pvd
//       the time series,
//       listing their files relative to DIR ("vtk/particles_00042.vtp")
//   DIR/vtk/particles_NNNNN.vtp   vtkPolyData, one vertex per sphere
//   DIR/vtk/walls_NNNNN.vtu       vtkUnstructuredGrid, quads and triangles
//                                 (only when the run has walls: shells,
//                                 rigid triangles)
//   DIR/vtk/solids_NNNNN.vtu      vtkUnstructuredGrid, tetrahedra (only when
//                                 the run has solids)
//   DIR/vtk/contacts_NNNNN.vtp    vtkPolyData, one line per contact (only
//                                 when asked for)
// NNNNN is the output index, zero-padded to 5 digits so that names sort in
// time order (beyond 99999 it grows to 6 digits and name order breaks; the
// .pvd order does not). The arrays are described in render/vtk_datasets.hpp.
//
// Files are binary, appended, raw (not base64), zlib-compressed, and go to
// NAME.tmp first, then are fsync'ed and renamed over NAME (publish_file), so
// that a killed run never leaves half a file under a final name, and a .pvd
// only ever lists files that were published before it.
#include <cstddef>
#include <filesystem>
#include <string>

#include "render/frame_data.hpp"
#include "render/pvd_collection.hpp"
#include "render/vtk_datasets.hpp"

namespace gfem::render {

// Write one data set to `file` atomically. Throws std::runtime_error naming
// the file (and VTK's reason) when VTK cannot write it; then neither `file`
// nor `file`.tmp has changed or remains from this call.
void write_vtk_file(vtkPolyData& data, const std::filesystem::path& file);          // .vtp
void write_vtk_file(vtkUnstructuredGrid& data, const std::filesystem::path& file);  // .vtu

// Read a file written by write_vtk_snapshot back. Throws std::runtime_error
// naming the file: missing, not readable by VTK's XML readers, or lacking an
// array gfem writes (the message names the array).
// With `planes`, the instant's planes too (stamp_planes).
ParticleFrame read_particles_file(const std::filesystem::path& file, PlaneFrame* planes = nullptr);
WallFrame read_walls_file(const std::filesystem::path& file);
SolidFrame read_solids_file(const std::filesystem::path& file);
ContactNetwork read_contacts_file(const std::filesystem::path& file);

// File names of the layout, relative to DIR.
std::filesystem::path particles_vtk_path(std::size_t index);  // vtk/particles_NNNNN.vtp
std::filesystem::path walls_vtk_path(std::size_t index);      // vtk/walls_NNNNN.vtu
std::filesystem::path solids_vtk_path(std::size_t index);     // vtk/solids_NNNNN.vtu
std::filesystem::path contacts_vtk_path(std::size_t index);   // vtk/contacts_NNNNN.vtp

// The four time series of a run's output folder.
struct VtkSeries {
  explicit VtkSeries(const std::filesystem::path& dir);  // new, empty series
  // A run restarted from a checkpoint at time_s keeps the entries before it.
  static VtkSeries resume(const std::filesystem::path& dir, double time_s);

  PvdCollection particles;  // DIR/particles.pvd
  PvdCollection walls;      // DIR/walls.pvd
  PvdCollection solids;     // DIR/solids.pvd
  PvdCollection contacts;   // DIR/contacts.pvd

 private:
  VtkSeries(PvdCollection p, PvdCollection w, PvdCollection s, PvdCollection c);
};

// Writes the files of one instant (creating DIR/vtk), stamped with
// frame.step and frame.time, then adds them to the series: particles always,
// walls when frame.walls has cells, solids when frame.solids has cells,
// contacts when with_contacts. All files
// are published before any series is rewritten, so that every .pvd lists an
// instant or none of it. Throws std::runtime_error naming the file or folder
// that could not be written; the series then do not list this instant.
void write_vtk_snapshot(const std::filesystem::path& dir, std::size_t index, const FrameData& frame,
                        bool with_contacts, VtkSeries& series);

}  // namespace gfem::render
