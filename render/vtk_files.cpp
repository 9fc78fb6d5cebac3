#include "render/vtk_files.hpp"

#include "scenarios/vtk_serial.hpp"

#include <fmt/format.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <stdexcept>
#include <system_error>
#include <utility>

#include "render/vtk_errors.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem::render {

namespace {

void remove_quietly(const std::filesystem::path& file) {
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
}

// Why VTK's writer failed, in gfem's words (VTK's own messages are not
// passed on: its readers' quote the file's text).
std::string writer_failure(unsigned long code) {
  switch (code) {
    case vtkErrorCode::OutOfDiskSpaceError: return "the disk is full (no space left on device)";
    case vtkErrorCode::CannotOpenFileError: return "it cannot be opened for writing (is the folder writable?)";
    case vtkErrorCode::NoError: return "VTK's writer failed";
    default: return fmt::format("VTK's writer failed ({})", vtkErrorCode::GetStringFromErrorCode(code));
  }
}

// VTK's XML writers open files by name themselves, so they write NAME.tmp
// and publish_file moves it over NAME once it is complete and on disk.
template <typename Writer, typename Data>
void write_atomically(Data& data, const std::filesystem::path& file) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  vtkNew<Writer> writer;
  detail::VtkErrors errors;
  errors.observe(*writer);
  writer->SetInputData(&data);
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw bytes: a third smaller than base64, and ParaView reads them
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();  // block sizes of arrays over 4 GiB fit
  const int written = writer->Write();
  if (!written || errors.any() || writer->GetErrorCode() != 0) {
    remove_quietly(temporary);
    throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), writer_failure(writer->GetErrorCode())));
  }
  try {
    publish_file(temporary, file);
  } catch (const std::filesystem::filesystem_error& e) {
    remove_quietly(temporary);
    throw std::runtime_error(fmt::format("cannot write {}: cannot rename {} over it: {}", file.string(),
                                         temporary.filename().string(), e.code().message()));
  } catch (...) {
    remove_quietly(temporary);
    throw;
  }
}

template <typename Reader, typename Data>
vtkSmartPointer<Data> read_dataset(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw std::runtime_error(fmt::format("{}: no such file", file.string()));
  if (!std::filesystem::is_regular_file(status)) throw std::runtime_error(fmt::format("{}: is not a file", file.string()));
  vtkNew<Reader> reader;
  detail::VtkErrors errors;
  errors.observe(*reader);
  reader->SetReaderErrorObserver(errors.command());
  reader->SetParserErrorObserver(errors.command());
  reader->SetFileName(file.c_str());
  reader->Update();
  // VTK's message is not passed on: some quote the file's first line.
  if (errors.any() || reader->GetErrorCode() != 0)
    throw std::runtime_error(fmt::format("{}: cannot be read: it is not a complete VTK XML file of the kind gfem "
                                         "writes (VTK's reader refused it)",
                                         file.string()));
  vtkSmartPointer<Data> data = reader->GetOutput();
  if (!data) throw std::runtime_error(fmt::format("{}: holds no data set", file.string()));
  return data;
}

std::filesystem::path numbered(const char* kind, std::size_t index, const char* extension) {
  return std::filesystem::path("vtk") / fmt::format("{}_{:05}.{}", kind, index, extension);
}

}  // namespace

void write_vtk_file(vtkPolyData& data, const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  write_atomically<vtkXMLPolyDataWriter>(data, file);
}

void write_vtk_file(vtkUnstructuredGrid& data, const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  write_atomically<vtkXMLUnstructuredGridWriter>(data, file);
}

ParticleFrame read_particles_file(const std::filesystem::path& file, PlaneFrame* planes) {
  keep_vtk_on_calling_thread();
  const auto data = read_dataset<vtkXMLPolyDataReader, vtkPolyData>(file);
  if (planes) *planes = planes_from_vtk(data, file.string());
  return particles_from_vtk(data, file.string());
}

WallFrame read_walls_file(const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  return walls_from_vtk(read_dataset<vtkXMLUnstructuredGridReader, vtkUnstructuredGrid>(file), file.string());
}

SolidFrame read_solids_file(const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  return solids_from_vtk(read_dataset<vtkXMLUnstructuredGridReader, vtkUnstructuredGrid>(file), file.string());
}

ContactNetwork read_contacts_file(const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  return contacts_from_vtk(read_dataset<vtkXMLPolyDataReader, vtkPolyData>(file), file.string());
}

std::filesystem::path particles_vtk_path(std::size_t index) { return numbered("particles", index, "vtp"); }
std::filesystem::path walls_vtk_path(std::size_t index) { return numbered("walls", index, "vtu"); }
std::filesystem::path solids_vtk_path(std::size_t index) { return numbered("solids", index, "vtu"); }
std::filesystem::path contacts_vtk_path(std::size_t index) { return numbered("contacts", index, "vtp"); }

VtkSeries::VtkSeries(const std::filesystem::path& dir)
    : particles(dir / "particles.pvd"),
      walls(dir / "walls.pvd"),
      solids(dir / "solids.pvd"),
      contacts(dir / "contacts.pvd") {}

VtkSeries::VtkSeries(PvdCollection p, PvdCollection w, PvdCollection s, PvdCollection c)
    : particles(std::move(p)), walls(std::move(w)), solids(std::move(s)), contacts(std::move(c)) {}

VtkSeries VtkSeries::resume(const std::filesystem::path& dir, double time_s) {
  return VtkSeries(PvdCollection::resume(dir / "particles.pvd", time_s), PvdCollection::resume(dir / "walls.pvd", time_s),
                   PvdCollection::resume(dir / "solids.pvd", time_s), PvdCollection::resume(dir / "contacts.pvd", time_s));
}

void write_vtk_snapshot(const std::filesystem::path& dir, std::size_t index, const FrameData& frame,
                        bool with_contacts, VtkSeries& series) {
  std::error_code ec;
  std::filesystem::create_directories(dir / "vtk", ec);
  if (ec) throw std::runtime_error(fmt::format("cannot make the folder {}: {}", (dir / "vtk").string(), ec.message()));

  const bool with_walls = frame.walls.size() > 0;
  const bool with_solids = frame.solids.size() > 0;
  {
    const auto data = particles_to_vtk(frame.particles);
    stamp_time(*data, frame.step, frame.time);
    stamp_planes(*data, frame.planes);
    write_vtk_file(*data, dir / particles_vtk_path(index));
  }
  if (with_walls) {
    const auto data = walls_to_vtk(frame.walls);
    stamp_time(*data, frame.step, frame.time);
    write_vtk_file(*data, dir / walls_vtk_path(index));
  }
  if (with_solids) {
    const auto data = solids_to_vtk(frame.solids);
    stamp_time(*data, frame.step, frame.time);
    write_vtk_file(*data, dir / solids_vtk_path(index));
  }
  if (with_contacts) {
    const auto data = contacts_to_vtk(frame.particles, frame.contacts);
    stamp_time(*data, frame.step, frame.time);
    write_vtk_file(*data, dir / contacts_vtk_path(index));
  }
  series.particles.add(frame.time, particles_vtk_path(index));
  if (with_walls) series.walls.add(frame.time, walls_vtk_path(index));
  if (with_solids) series.solids.add(frame.time, solids_vtk_path(index));
  if (with_contacts) series.contacts.add(frame.time, contacts_vtk_path(index));
}

}  // namespace gfem::render
