// VTK XML files for ParaView (render/vtk_files.hpp): what is written reads
// back the same, with VTK's own readers and with ours; the .pvd series is
// valid after every add; failures leave nothing behind and say which file.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <unistd.h>
#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "../support/program.hpp"
#include "render/vtk_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace gfem::render;
using Catch::Matchers::Contains;

// A fresh folder per test, removed at its end (tests/support/program.hpp).
using TempFolder = gfem_test::TempDir;

// Every regular file under `dir`, relative to it, sorted.
std::vector<std::string> files_under(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) names.push_back(entry.path().lexically_relative(dir).generic_string());
  std::sort(names.begin(), names.end());
  return names;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Three spheres with a distinct value in every field, among them values that
// only an exact binary round trip keeps: 0.1, -0.0, a subnormal, 1/3.
ParticleFrame three_spheres() {
  ParticleFrame p;
  p.id = {7, 3, 4000000000u};
  p.position = {{0.1, 0.2, 0.3}, {-1.0 / 3.0, 2.5e-3, -0.0}, {1e-310, 12.75, -7.125}};
  p.velocity = {{1.5, -2.25, 0.125}, {0.0, 0.0, -9.81}, {3e8, -1e-9, 4.0}};
  p.angular_velocity = {{10.0, 20.0, 30.0}, {-0.5, 0.25, 1.0 / 7.0}, {0.0, -0.0, 5e-7}};
  p.radius = {0.005, 0.0075, 0.01};
  p.stress = {{1e5, 2e5, 3e5, -4e3, 5e3, -6e3},
              {-1.0 / 3.0, 2.0 / 3.0, 0.1, 0.2, 0.3, 0.4},
              {7.0, 8.0, 9.0, 10.0, 11.0, 12.0}};
  p.contacts = {0, 5, 12};
  p.initial_layer = {0, 1, 2};
  return p;
}

// A quad (a shell element) and a triangle (a rigid facet) sharing an edge.
WallFrame quad_and_triangle() {
  WallFrame w;
  w.position = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 1.0, 0.0}, {2.0, 0.5, 0.1}};
  w.displacement = {{0.0, 0.0, 0.0}, {1e-4, 0.0, -2e-5}, {0.1, 0.2, 0.3}, {-0.0, 1e-310, 1.0 / 3.0}, {0.0, 0.0, 0.0}};
  w.cells = {{0, 1, 2, 3}, {1, 4, 2, kNoCorner}};
  w.von_mises = {2.5e8, 0.0};
  return w;
}

ContactNetwork two_contacts() {
  ContactNetwork c;
  c.pair = {{0, 1}, {1, 2}};
  c.normal_force = {12.5, 1.0 / 3.0};
  return c;
}

FrameData a_frame(double time_s) {
  FrameData f;
  f.step = 4200;
  f.time = time_s;
  f.particles = three_spheres();
  f.walls = quad_and_triangle();
  f.contacts = two_contacts();
  return f;
}

vtkSmartPointer<vtkPolyData> read_polydata(const fs::path& file) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  return reader->GetOutput();
}

vtkSmartPointer<vtkUnstructuredGrid> read_grid(const fs::path& file) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  REQUIRE(reader->GetErrorCode() == 0);
  return reader->GetOutput();
}

// The named Float64 array holds `expected`, bit for bit, N per tuple.
template <std::size_t N>
void check_doubles(vtkFieldData* arrays, const char* name, const std::vector<std::array<double, N>>& expected) {
  INFO("array " << name);
  auto* array = vtkDoubleArray::SafeDownCast(arrays->GetAbstractArray(name));
  REQUIRE(array != nullptr);
  REQUIRE(array->GetNumberOfComponents() == static_cast<int>(N));
  REQUIRE(array->GetNumberOfTuples() == static_cast<vtkIdType>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i)
    for (std::size_t c = 0; c < N; ++c) {
      CAPTURE(i, c, expected[i][c]);
      CHECK(bits(array->GetTypedComponent(static_cast<vtkIdType>(i), static_cast<int>(c))) == bits(expected[i][c]));
    }
}

void check_doubles(vtkFieldData* arrays, const char* name, const std::vector<double>& expected) {
  std::vector<std::array<double, 1>> one;
  for (const double x : expected) one.push_back({x});
  check_doubles(arrays, name, one);
}

void check_uints(vtkFieldData* arrays, const char* name, const std::vector<std::uint32_t>& expected) {
  INFO("array " << name);
  // VTK's reader makes a vtkUnsignedIntArray; the type is UInt32 either way.
  auto* array = vtkAOSDataArrayTemplate<std::uint32_t>::SafeDownCast(arrays->GetAbstractArray(name));
  REQUIRE(array != nullptr);
  REQUIRE(array->GetNumberOfComponents() == 1);
  REQUIRE(array->GetNumberOfTuples() == static_cast<vtkIdType>(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CAPTURE(i);
    CHECK(array->GetValue(static_cast<vtkIdType>(i)) == expected[i]);
  }
}

void check_points(vtkPointSet& data, const std::vector<Point3>& expected) {
  REQUIRE(data.GetNumberOfPoints() == static_cast<vtkIdType>(expected.size()));
  REQUIRE(vtkDoubleArray::SafeDownCast(data.GetPoints()->GetData()) != nullptr);  // Float64, not converted
  for (std::size_t i = 0; i < expected.size(); ++i) {
    double x[3];
    data.GetPoint(static_cast<vtkIdType>(i), x);
    for (std::size_t d = 0; d < 3; ++d) {
      CAPTURE(i, d, expected[i][d]);
      CHECK(bits(x[d]) == bits(expected[i][d]));
    }
  }
}

template <std::size_t N>
bool same_bits(const std::vector<std::array<double, N>>& a, const std::vector<std::array<double, N>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t c = 0; c < N; ++c)
      if (bits(a[i][c]) != bits(b[i][c])) return false;
  return true;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (bits(a[i]) != bits(b[i])) return false;
  return true;
}

// The .pvd parsed by VTK's XML parser, independently of read_pvd: its
// DataSet elements as (timestep text, file) pairs.
std::vector<std::pair<std::string, std::string>> pvd_datasets(const fs::path& pvd) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.c_str());
  REQUIRE(parser->Parse() == 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  REQUIRE(root != nullptr);
  CHECK(std::string(root->GetName()) == "VTKFile");
  CHECK(std::string(root->GetAttribute("type")) == "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  REQUIRE(collection != nullptr);
  std::vector<std::pair<std::string, std::string>> datasets;
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* e = collection->GetNestedElement(k);
    CHECK(std::string(e->GetName()) == "DataSet");
    CHECK(std::string(e->GetAttribute("part")) == "0");
    datasets.emplace_back(e->GetAttribute("timestep"), e->GetAttribute("file"));
  }
  return datasets;
}

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

}  // namespace

TEST_CASE("particles written as .vtp read back by VTK's reader with the same points, vertices and values, bit for bit",
          "[vtk]") {
  const TempFolder dir("particles_vtk");
  const ParticleFrame p = three_spheres();
  const fs::path file = dir.path() / "particles.vtp";
  write_vtk_file(*particles_to_vtk(p), file);

  const auto data = read_polydata(file);
  check_points(*data, p.position);
  CHECK(data->GetNumberOfVerts() == 3);
  CHECK(data->GetNumberOfCells() == 3);
  for (vtkIdType i = 0; i < 3; ++i) {
    CAPTURE(i);
    CHECK(data->GetCellType(i) == VTK_VERTEX);
  }
  vtkPointData* pd = data->GetPointData();
  check_uints(pd, "id", p.id);
  check_doubles(pd, "radius", p.radius);
  check_doubles(pd, "velocity", p.velocity);
  check_doubles(pd, "angular_velocity", p.angular_velocity);
  check_doubles(pd, "stress", p.stress);
  check_uints(pd, "contacts", p.contacts);
  check_uints(pd, "initial_layer", p.initial_layer);
  std::vector<double> speed;
  for (const Point3& v : p.velocity) speed.push_back(std::hypot(v[0], v[1], v[2]));
  check_doubles(pd, "speed", speed);

  // ParaView names a symmetric tensor's components by these.
  vtkDataArray* stress = pd->GetArray("stress");
  const char* names[] = {"xx", "yy", "zz", "xy", "yz", "zx"};
  for (int c = 0; c < 6; ++c) {
    CAPTURE(c);
    REQUIRE(stress->GetComponentName(c) != nullptr);
    CHECK(std::string(stress->GetComponentName(c)) == names[c]);
  }
}

TEST_CASE("walls written as .vtu read back by VTK's reader as a quad and a triangle with the same values, bit for bit",
          "[vtk]") {
  const TempFolder dir("walls_vtk");
  const WallFrame w = quad_and_triangle();
  const fs::path file = dir.path() / "walls.vtu";
  write_vtk_file(*walls_to_vtk(w), file);

  const auto data = read_grid(file);
  check_points(*data, w.position);
  REQUIRE(data->GetNumberOfCells() == 2);
  CHECK(data->GetCellType(0) == VTK_QUAD);
  CHECK(data->GetCellType(1) == VTK_TRIANGLE);
  vtkNew<vtkIdList> ids;
  data->GetCellPoints(0, ids);
  REQUIRE(ids->GetNumberOfIds() == 4);
  for (vtkIdType c = 0; c < 4; ++c) CHECK(ids->GetId(c) == static_cast<vtkIdType>(w.cells[0][static_cast<std::size_t>(c)]));
  data->GetCellPoints(1, ids);
  REQUIRE(ids->GetNumberOfIds() == 3);
  for (vtkIdType c = 0; c < 3; ++c) CHECK(ids->GetId(c) == static_cast<vtkIdType>(w.cells[1][static_cast<std::size_t>(c)]));
  check_doubles(data->GetPointData(), "displacement", w.displacement);
  check_doubles(data->GetCellData(), "von_mises", w.von_mises);
}

TEST_CASE("contacts written as .vtp read back by VTK's reader as lines between the two centres with their normal force",
          "[vtk]") {
  const TempFolder dir("contacts_vtk");
  const ParticleFrame p = three_spheres();
  const ContactNetwork c = two_contacts();
  const fs::path file = dir.path() / "contacts.vtp";
  write_vtk_file(*contacts_to_vtk(p, c), file);

  const auto data = read_polydata(file);
  REQUIRE(data->GetNumberOfLines() == 2);
  REQUIRE(data->GetNumberOfCells() == 2);
  vtkNew<vtkIdList> ids;
  for (vtkIdType k = 0; k < 2; ++k) {
    CAPTURE(k);
    CHECK(data->GetCellType(k) == VTK_LINE);
    data->GetCellPoints(k, ids);
    REQUIRE(ids->GetNumberOfIds() == 2);
    for (vtkIdType end = 0; end < 2; ++end) {
      double x[3];
      data->GetPoint(ids->GetId(end), x);
      const Point3& centre = p.position[c.pair[static_cast<std::size_t>(k)][static_cast<std::size_t>(end)]];
      for (int d = 0; d < 3; ++d) CHECK(bits(x[d]) == bits(centre[static_cast<std::size_t>(d)]));
    }
  }
  check_doubles(data->GetCellData(), "normal_force", c.normal_force);
}

TEST_CASE("read_particles_file of a written file gives back the ParticleFrame it was written from", "[vtk]") {
  const TempFolder dir("particles_back");
  const ParticleFrame p = three_spheres();
  const fs::path file = dir.path() / "particles.vtp";
  write_vtk_file(*particles_to_vtk(p), file);

  const ParticleFrame back = read_particles_file(file);
  CHECK(back.id == p.id);
  CHECK(same_bits(back.position, p.position));
  CHECK(same_bits(back.velocity, p.velocity));
  CHECK(same_bits(back.angular_velocity, p.angular_velocity));
  CHECK(same_bits(back.radius, p.radius));
  CHECK(same_bits(back.stress, p.stress));
  CHECK(back.contacts == p.contacts);
  CHECK(back.initial_layer == p.initial_layer);
}

TEST_CASE("the planes stamped on a particles file come back with it, bit for bit; a file without has none", "[vtk]") {
  const TempFolder dir("planes_back");
  PlaneFrame planes;
  planes.point = {{0.0, 0.0, -0.1}, {0.3, 1.0 / 3.0, 0.0}};
  planes.normal = {{0.0, 0.0, 1.0}, {-0.6, 0.0, 0.8}};
  const auto data = particles_to_vtk(three_spheres());
  stamp_planes(*data, planes);
  write_vtk_file(*data, dir.path() / "with.vtp");
  write_vtk_file(*particles_to_vtk(three_spheres()), dir.path() / "without.vtp");
  PlaneFrame back, none;
  (void)read_particles_file(dir.path() / "with.vtp", &back);
  (void)read_particles_file(dir.path() / "without.vtp", &none);
  CHECK(same_bits(back.point, planes.point));
  CHECK(same_bits(back.normal, planes.normal));
  CHECK(none.size() == 0);
}

TEST_CASE("read_walls_file of a written file gives back the WallFrame it was written from", "[vtk]") {
  const TempFolder dir("walls_back");
  const WallFrame w = quad_and_triangle();
  const fs::path file = dir.path() / "walls.vtu";
  write_vtk_file(*walls_to_vtk(w), file);

  const WallFrame back = read_walls_file(file);
  CHECK(same_bits(back.position, w.position));
  CHECK(same_bits(back.displacement, w.displacement));
  CHECK(back.cells == w.cells);  // the triangle's fourth corner is kNoCorner again
  CHECK(same_bits(back.von_mises, w.von_mises));
}

TEST_CASE("read_contacts_file of a written file gives back the ContactNetwork it was written from", "[vtk]") {
  const TempFolder dir("contacts_back");
  const ContactNetwork c = two_contacts();
  const fs::path file = dir.path() / "contacts.vtp";
  write_vtk_file(*contacts_to_vtk(three_spheres(), c), file);

  const ContactNetwork back = read_contacts_file(file);
  CHECK(back.pair == c.pair);
  CHECK(same_bits(back.normal_force, c.normal_force));
}

TEST_CASE("an empty frame writes files that read back empty", "[vtk]") {
  const TempFolder dir("empty");
  const fs::path file = dir.path() / "particles.vtp";
  write_vtk_file(*particles_to_vtk(ParticleFrame{}), file);
  CHECK(read_particles_file(file).size() == 0);
}

TEST_CASE("write_vtk_snapshot lays out DIR/vtk/KIND_NNNNN files, lists them in DIR/KIND.pvd, and leaves no .tmp",
          "[vtk]") {
  const TempFolder dir("snapshot");
  VtkSeries series(dir.path());
  write_vtk_snapshot(dir.path(), 0, a_frame(0.0), true, series);
  write_vtk_snapshot(dir.path(), 1, a_frame(0.001), true, series);

  const std::vector<std::string> expected = {
      "contacts.pvd", "particles.pvd", "vtk/contacts_00000.vtp", "vtk/contacts_00001.vtp", "vtk/particles_00000.vtp",
      "vtk/particles_00001.vtp", "vtk/walls_00000.vtu", "vtk/walls_00001.vtu", "walls.pvd"};
  CHECK(files_under(dir.path()) == expected);

  for (const char* kind : {"particles", "walls", "contacts"}) {
    INFO(kind);
    const auto entries = read_pvd(dir.path() / fmt::format("{}.pvd", kind));
    REQUIRE(entries.size() == 2);
    CHECK(entries[0].time_s == 0.0);
    CHECK(entries[1].time_s == 0.001);
    const char* extension = std::string(kind) == "walls" ? "vtu" : "vtp";
    CHECK(entries[1].file == dir.path() / fmt::format("vtk/{}_00001.{}", kind, extension));
  }

  // ParaView takes the time from the .pvd; the files carry it too.
  const auto data = read_polydata(dir.path() / "vtk/particles_00001.vtp");
  auto* time = vtkDoubleArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("TimeValue"));
  REQUIRE(time != nullptr);
  CHECK(time->GetValue(0) == 0.001);
}

TEST_CASE("write_vtk_snapshot writes walls only when there are walls and contacts only when asked", "[vtk]") {
  const TempFolder dir("snapshot_parts");
  VtkSeries series(dir.path());
  FrameData frame = a_frame(0.5);
  frame.walls = WallFrame{};
  write_vtk_snapshot(dir.path(), 3, frame, false, series);
  CHECK(files_under(dir.path()) == std::vector<std::string>{"particles.pvd", "vtk/particles_00003.vtp"});
}

TEST_CASE("a .pvd rewritten after each add is a valid collection listing every time and file in order", "[vtk]") {
  const TempFolder dir("pvd");
  const fs::path pvd = dir.path() / "particles.pvd";
  PvdCollection series(pvd);

  series.add(0.0, "vtk/particles_00000.vtp");
  auto after_first = pvd_datasets(pvd);
  REQUIRE(after_first.size() == 1);
  CHECK(after_first[0] == std::pair<std::string, std::string>{"0", "vtk/particles_00000.vtp"});

  series.add(0.25, "vtk/particles_00001.vtp");
  auto after_second = pvd_datasets(pvd);
  REQUIRE(after_second.size() == 2);
  CHECK(after_second[0] == after_first[0]);
  CHECK(after_second[1] == std::pair<std::string, std::string>{"0.25", "vtk/particles_00001.vtp"});

  const auto entries = read_pvd(pvd);
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].time_s == 0.0);
  CHECK(entries[0].file == dir.path() / "vtk/particles_00000.vtp");
  CHECK(entries[1].time_s == 0.25);
  CHECK(entries[1].file == dir.path() / "vtk/particles_00001.vtp");
  CHECK(files_under(dir.path()) == std::vector<std::string>{"particles.pvd"});
}

TEST_CASE("times in a .pvd read back as the same doubles", "[vtk]") {
  const TempFolder dir("pvd_times");
  const fs::path pvd = dir.path() / "t.pvd";
  const std::vector<double> times = {2.5e-7, 0.1 + 0.2, 1.0 / 3.0, std::nextafter(1.0, 2.0), 1e300};
  PvdCollection series(pvd);
  for (std::size_t k = 0; k < times.size(); ++k) series.add(times[k], fmt::format("f{}.vtp", k));
  const auto entries = read_pvd(pvd);
  REQUIRE(entries.size() == times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    CAPTURE(k, times[k]);
    CHECK(bits(entries[k].time_s) == bits(times[k]));
  }
}

TEST_CASE("PvdCollection::resume keeps the entries before the restart time and continues the series", "[vtk]") {
  const TempFolder dir("pvd_resume");
  const fs::path pvd = dir.path() / "particles.pvd";
  {
    PvdCollection first_run(pvd);
    for (int k = 0; k < 4; ++k) first_run.add(0.1 * k, fmt::format("vtk/particles_{:05}.vtp", k));
  }
  PvdCollection restarted = PvdCollection::resume(pvd, 0.2);
  REQUIRE(restarted.entries().size() == 2);
  CHECK(restarted.entries()[1].file == "vtk/particles_00001.vtp");  // as written, relative
  restarted.add(0.2, "vtk/particles_00002.vtp");

  const auto entries = read_pvd(pvd);
  REQUIRE(entries.size() == 3);
  CHECK(entries[2].time_s == 0.2);
  CHECK(entries[2].file == dir.path() / "vtk/particles_00002.vtp");

  CHECK(PvdCollection::resume(dir.path() / "none.pvd", 1.0).entries().empty());
}

TEST_CASE("a PvdCollection refuses a time before the last one", "[vtk]") {
  const TempFolder dir("pvd_order");
  PvdCollection series(dir.path() / "p.pvd");
  series.add(1.0, "a.vtp");
  CHECK_THROWS_AS(series.add(0.5, "b.vtp"), std::invalid_argument);
  CHECK(read_pvd(dir.path() / "p.pvd").size() == 1);
}

TEST_CASE("writing a VTK file under a regular file throws naming the file and leaves no file behind", "[vtk]") {
  const TempFolder dir("unwritable");
  const fs::path blocker = dir.path() / "blocker";
  write_text(blocker, "not a folder");
  const fs::path file = blocker / "particles.vtp";
  REQUIRE_THROWS_WITH(write_vtk_file(*particles_to_vtk(three_spheres()), file), Contains(file.string()));
  CHECK(files_under(dir.path()) == std::vector<std::string>{"blocker"});
}

TEST_CASE("when the finished file cannot be moved to its name, the .tmp is removed and the error names the file",
          "[vtk]") {
  const TempFolder dir("unpublishable");
  const fs::path file = dir.path() / "walls.vtu";
  fs::create_directories(file / "occupied");  // a folder with content cannot be renamed over
  REQUIRE_THROWS_WITH(write_vtk_file(*walls_to_vtk(quad_and_triangle()), file), Contains(file.string()));
  CHECK_FALSE(fs::exists(dir.path() / "walls.vtu.tmp"));
  CHECK(fs::is_directory(file / "occupied"));
}

TEST_CASE("write_vtk_snapshot into a folder that cannot be made throws and lists nothing", "[vtk]") {
  const TempFolder dir("snapshot_unwritable");
  write_text(dir.path() / "run", "a file where the output folder should be");
  VtkSeries series(dir.path() / "run");
  REQUIRE_THROWS_WITH(write_vtk_snapshot(dir.path() / "run", 0, a_frame(0.0), true, series),
                      Contains((dir.path() / "run").string()));
  CHECK(series.particles.entries().empty());
  CHECK(files_under(dir.path()) == std::vector<std::string>{"run"});
}

TEST_CASE("a particles file missing an array is refused with the array and the file named", "[vtk]") {
  const TempFolder dir("missing_array");
  const auto data = particles_to_vtk(three_spheres());
  data->GetPointData()->RemoveArray("angular_velocity");
  const fs::path file = dir.path() / "particles.vtp";
  write_vtk_file(*data, file);
  REQUIRE_THROWS_WITH(read_particles_file(file), Contains(file.string()) && Contains("'angular_velocity'"));
}

TEST_CASE("a walls file missing its von Mises stress is refused with the array and the file named", "[vtk]") {
  const TempFolder dir("missing_von_mises");
  const auto data = walls_to_vtk(quad_and_triangle());
  data->GetCellData()->RemoveArray("von_mises");
  const fs::path file = dir.path() / "walls.vtu";
  write_vtk_file(*data, file);
  REQUIRE_THROWS_WITH(read_walls_file(file), Contains(file.string()) && Contains("'von_mises'"));
}

TEST_CASE("a file gfem did not write, or of the wrong kind, is refused naming the file", "[vtk]") {
  const TempFolder dir("foreign");
  SECTION("an array of another type") {
    const auto data = particles_to_vtk(three_spheres());
    vtkNew<vtkDoubleArray> ids;  // gfem writes ids as UInt32
    ids->SetName("id");
    ids->SetNumberOfTuples(3);
    ids->FillValue(1.0);
    data->GetPointData()->AddArray(ids);
    const fs::path file = dir.path() / "float_ids.vtp";
    write_vtk_file(*data, file);
    REQUIRE_THROWS_WITH(read_particles_file(file), Contains(file.string()) && Contains("'id'") && Contains("UInt32"));
  }
  SECTION("contacts read as particles") {
    const fs::path file = dir.path() / "contacts.vtp";
    write_vtk_file(*contacts_to_vtk(three_spheres(), two_contacts()), file);
    REQUIRE_THROWS_WITH(read_particles_file(file), Contains(file.string()) && Contains("'id'"));
  }
  SECTION("a .vtu read as particles") {
    const fs::path file = dir.path() / "walls.vtu";
    write_vtk_file(*walls_to_vtk(quad_and_triangle()), file);
    REQUIRE_THROWS_WITH(read_particles_file(file), Contains(file.string()));
  }
  SECTION("text that is not XML") {
    const fs::path file = dir.path() / "junk.vtp";
    write_text(file, "not xml at all\n");
    REQUIRE_THROWS_WITH(read_particles_file(file), Contains(file.string()));
  }
  SECTION("no such file") {
    const fs::path file = dir.path() / "absent.vtp";
    REQUIRE_THROWS_WITH(read_particles_file(file), Contains(file.string()) && Contains("no such file"));
  }
}

TEST_CASE("read_pvd of a missing or malformed .pvd names the file, and the line where XML breaks", "[vtk]") {
  const TempFolder dir("pvd_errors");
  SECTION("missing") {
    const fs::path pvd = dir.path() / "absent.pvd";
    REQUIRE_THROWS_WITH(read_pvd(pvd), Contains(pvd.string()) && Contains("no such file"));
  }
  SECTION("broken XML") {
    const fs::path pvd = dir.path() / "broken.pvd";
    write_text(pvd,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "  <Collection>\n    <DataSet timestep=\"0\" part=\"0\" file=\"a.vtp\">\n  </Collection>\n</VTKFile>\n");
    REQUIRE_THROWS_WITH(read_pvd(pvd), Contains(pvd.string()) && Contains("line 5"));
  }
  SECTION("not a collection") {
    const fs::path pvd = dir.path() / "grid.pvd";
    write_text(pvd, "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\"><UnstructuredGrid/></VTKFile>\n");
    REQUIRE_THROWS_WITH(read_pvd(pvd), Contains(pvd.string()) && Contains("Collection"));
  }
  SECTION("a timestep that is not a number") {
    const fs::path pvd = dir.path() / "time.pvd";
    write_text(pvd,
               "<VTKFile type=\"Collection\" version=\"0.1\"><Collection>"
               "<DataSet timestep=\"0\" part=\"0\" file=\"a.vtp\"/><DataSet timestep=\"soon\" part=\"0\" file=\"b.vtp\"/>"
               "</Collection></VTKFile>\n");
    REQUIRE_THROWS_WITH(read_pvd(pvd), Contains(pvd.string()) && Contains("entry 2") && Contains("soon"));
  }
  SECTION("a DataSet without a file") {
    const fs::path pvd = dir.path() / "nofile.pvd";
    write_text(pvd, "<VTKFile type=\"Collection\" version=\"0.1\"><Collection><DataSet timestep=\"0\"/>"
                    "</Collection></VTKFile>\n");
    REQUIRE_THROWS_WITH(read_pvd(pvd), Contains(pvd.string()) && Contains("file attribute"));
  }
}

TEST_CASE("an inconsistent frame is refused before anything is written", "[vtk]") {
  ParticleFrame p = three_spheres();
  p.radius.pop_back();
  REQUIRE_THROWS_WITH(particles_to_vtk(p), Contains("'radius'"));
  ContactNetwork c = two_contacts();
  c.pair[1][1] = 3;  // there are three spheres
  REQUIRE_THROWS_AS(contacts_to_vtk(three_spheres(), c), std::invalid_argument);
  WallFrame w = quad_and_triangle();
  w.cells[0][2] = 5;
  REQUIRE_THROWS_AS(walls_to_vtk(w), std::invalid_argument);
}
