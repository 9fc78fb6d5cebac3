#include "render/frame_renderer.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "render/osmesa_context.hpp"
#include "render/solid_surface.hpp"
#include "scenarios/vtk_serial.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem::render {

namespace {

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Point3& a) { return std::sqrt(dot(a, a)); }
Point3 scaled(const Point3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }

void configure_scalar_bar(vtkScalarBarActor* bar, vtkLookupTable* lut, const char* title, double left,
                          int font_px) {
  bar->SetLookupTable(lut);
  bar->SetTitle(title);
  bar->SetNumberOfLabels(5);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(left, 0.12);
  bar->SetWidth(0.07);
  bar->SetHeight(0.6);
  bar->UnconstrainedFontSizeOn();
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    p->SetColor(0.1, 0.1, 0.1);
    p->SetFontSize(font_px);
    p->ShadowOff();
    p->BoldOff();
    p->ItalicOff();
  }
}

}  // namespace

struct FrameRenderer::Scene {
  FrameStyle style;
  OsmesaContext context;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;

  vtkNew<vtkPolyData> particles;
  vtkNew<vtkPoints> particle_points;
  vtkNew<vtkCellArray> particle_verts;
  vtkNew<vtkFloatArray> radius;  // float: vtkOpenGLSphereMapper reads its scale array as floats
  vtkNew<vtkDoubleArray> particle_scalar;
  vtkNew<vtkLookupTable> particle_lut;
  vtkNew<vtkOpenGLSphereMapper> particle_mapper;
  vtkNew<vtkActor> particle_actor;
  vtkNew<vtkScalarBarActor> particle_bar;

  vtkNew<vtkPolyData> walls;
  vtkNew<vtkPoints> wall_points;
  vtkNew<vtkCellArray> wall_polys;
  vtkNew<vtkDoubleArray> von_mises_mpa;
  vtkNew<vtkLookupTable> wall_lut;
  vtkNew<vtkPolyDataMapper> wall_mapper;
  vtkNew<vtkActor> wall_actor;
  vtkNew<vtkScalarBarActor> wall_bar;  // the von Mises scale of walls and solids alike

  vtkNew<vtkPolyData> planes;  // plane_patches
  vtkNew<vtkPoints> plane_points;
  vtkNew<vtkCellArray> plane_polys;
  vtkNew<vtkPolyDataMapper> plane_mapper;
  vtkNew<vtkActor> plane_actor;

  vtkNew<vtkPolyData> solids;  // the solids' boundary triangles
  vtkNew<vtkPoints> solid_points;
  vtkNew<vtkCellArray> solid_polys;
  vtkNew<vtkDoubleArray> solid_von_mises_mpa;
  vtkNew<vtkPolyDataMapper> solid_mapper;
  vtkNew<vtkActor> solid_actor;
  std::vector<std::array<std::uint32_t, 4>> surface_of_cells;  // the cells `surface` was made from
  SolidSurface surface;

  vtkNew<vtkTextActor> time_text;
  vtkNew<vtkWindowToImageFilter> grab;
  vtkNew<vtkPNGWriter> png;
  std::size_t vert_count = 0;

  Scene(const FrameStyle& s, const ExplicitCamera& camera) : style(s), context(s.width, s.height) {
    keep_vtk_on_calling_thread();
    context.make_current();
    window->SetSize(s.width, s.height);
    window->SetOffScreenRendering(1);
    window->SetIsCurrent(true);
    window->SetReadyForRendering(true);
    window->SetOwnContext(false);
    window->AddRenderer(renderer);
    renderer->SetBackground(kBackground[0], kBackground[1], kBackground[2]);

    vtkCamera* c = renderer->GetActiveCamera();
    c->SetPosition(camera.position.data());
    c->SetFocalPoint(camera.focal_point.data());
    c->SetViewUp(camera.up.data());
    c->SetViewAngle(camera.view_angle_deg);
    c->OrthogonalizeViewUp();

    const int font_px = std::max(10, s.height / 36);
    radius->SetName("radius");
    particle_scalar->SetName("colour");
    particles->SetPoints(particle_points);
    particles->SetVerts(particle_verts);
    particles->GetPointData()->AddArray(radius);
    particles->GetPointData()->SetScalars(particle_scalar);
    particle_mapper->SetInputData(particles);
    particle_mapper->SetScaleArray("radius");
    particle_mapper->SetLookupTable(particle_lut);
    particle_actor->SetMapper(particle_mapper);
    particle_actor->GetProperty()->SetSpecular(0.25);
    particle_actor->GetProperty()->SetSpecularPower(30.0);
    switch (s.particle_colour) {
      case ParticleColouring::speed:
        particle_lut->SetHueRange(0.667, 0.0);
        particle_lut->SetTableRange(0.0, s.speed_range);
        particle_lut->Build();
        particle_mapper->SetScalarRange(0.0, s.speed_range);
        configure_scalar_bar(particle_bar, particle_lut, "speed (m/s)", 0.90, font_px);
        break;
      case ParticleColouring::layer: {
        // One colour per layer; over [0, n - 1] with n bins each whole layer
        // number falls in its own bin, and the labels are whole numbers.
        const std::uint32_t n = std::max<std::uint32_t>(2, s.layer_count);
        particle_lut->SetNumberOfTableValues(n);
        particle_lut->SetHueRange(0.667, 0.0);
        particle_lut->SetTableRange(0.0, n - 1.0);
        particle_lut->Build();
        particle_mapper->SetScalarRange(0.0, n - 1.0);
        configure_scalar_bar(particle_bar, particle_lut, "initial layer", 0.90, font_px);
        particle_bar->SetNumberOfLabels(static_cast<int>(n <= 14 ? n : 7));
        particle_bar->SetLabelFormat("%.0f");
        break;
      }
      case ParticleColouring::uniform:
        particle_mapper->ScalarVisibilityOff();
        particle_actor->GetProperty()->SetColor(s.uniform_colour[0], s.uniform_colour[1], s.uniform_colour[2]);
        break;
    }
    renderer->AddActor(particle_actor);

    von_mises_mpa->SetName("von_mises_mpa");
    walls->SetPoints(wall_points);
    walls->SetPolys(wall_polys);
    walls->GetCellData()->SetScalars(von_mises_mpa);
    wall_mapper->SetInputData(walls);
    wall_mapper->SetScalarModeToUseCellData();
    wall_mapper->SetLookupTable(wall_lut);
    wall_actor->SetMapper(wall_mapper);
    wall_actor->GetProperty()->SetOpacity(s.wall_opacity);
    if (s.wall_colour == WallColouring::von_mises) {
      wall_lut->SetHueRange(0.667, 0.0);
      wall_lut->Build();
      // On the left (the particles' bar is on the right), far enough in for the longest title.
      configure_scalar_bar(wall_bar, wall_lut, "walls: von Mises (MPa)", 0.10, font_px);
      wall_bar->SetLabelFormat("%.3g");
    } else {
      wall_mapper->ScalarVisibilityOff();
      wall_actor->GetProperty()->SetColor(0.55, 0.60, 0.68);
    }
    renderer->AddActor(wall_actor);

    planes->SetPoints(plane_points);
    planes->SetPolys(plane_polys);
    plane_mapper->SetInputData(planes);
    plane_mapper->ScalarVisibilityOff();
    plane_actor->SetMapper(plane_mapper);
    plane_actor->GetProperty()->SetColor(kPlaneColour[0], kPlaneColour[1], kPlaneColour[2]);
    plane_actor->GetProperty()->SetOpacity(s.wall_opacity);
    renderer->AddActor(plane_actor);

    add_solids();

    if (s.annotate) {
      if (s.particle_colour != ParticleColouring::uniform) renderer->AddActor2D(particle_bar);
      time_text->GetTextProperty()->SetFontSize(std::max(12, s.height / 24));
      time_text->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
      time_text->SetDisplayPosition(s.height / 40, s.height - s.height / 40 - std::max(12, s.height / 24));
      renderer->AddActor2D(time_text);
    }

    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();  // the frame is drawn once, by draw()
    png->SetInputConnection(grab->GetOutputPort());
    png->WriteToMemoryOn();
    png->SetCompressionLevel(3);  // level 5 costs twice the time for 5 % smaller files
  }

  // Solids are bodies, not sheets: opaque, so that what is behind them stays
  // hidden; coloured on the walls' von Mises scale.
  void add_solids() {
    solid_von_mises_mpa->SetName("von_mises_mpa");
    solids->SetPoints(solid_points);
    solids->SetPolys(solid_polys);
    solids->GetCellData()->SetScalars(solid_von_mises_mpa);
    solid_mapper->SetInputData(solids);
    solid_mapper->SetScalarModeToUseCellData();
    solid_mapper->SetLookupTable(wall_lut);
    solid_actor->SetMapper(solid_mapper);
    // Some ambient light, so that a face seen at a grazing angle still shows its stress colour.
    solid_actor->GetProperty()->SetAmbient(0.35);
    solid_actor->GetProperty()->SetDiffuse(0.65);
    if (style.wall_colour != WallColouring::von_mises) {
      solid_mapper->ScalarVisibilityOff();
      solid_actor->GetProperty()->SetColor(kSolidColour[0], kSolidColour[1], kSolidColour[2]);
    }
    renderer->AddActor(solid_actor);
  }
};

FrameRenderer::FrameRenderer(const FrameStyle& style, const ExplicitCamera& camera)
    : scene_(std::make_unique<Scene>(style, camera)) {}

FrameRenderer::~FrameRenderer() {
  if (scene_) scene_->context.make_current();  // VTK frees its GL objects in this context
}

void FrameRenderer::update(const FrameData& frame) {
  Scene& s = *scene_;
  const ParticleFrame& p = frame.particles;
  const std::size_t n = p.size();
  s.particle_points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  s.radius->SetNumberOfTuples(static_cast<vtkIdType>(n));
  s.particle_scalar->SetNumberOfTuples(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<vtkIdType>(i);
    s.particle_points->SetPoint(k, p.position[i].data());
    s.radius->SetValue(k, static_cast<float>(p.radius[i]));
    double value = 0.0;
    if (s.style.particle_colour == ParticleColouring::speed) value = norm(p.velocity[i]);
    if (s.style.particle_colour == ParticleColouring::layer && i < p.initial_layer.size()) value = p.initial_layer[i];
    s.particle_scalar->SetValue(k, value);
  }
  if (s.vert_count != n) {
    s.particle_verts->Reset();
    for (vtkIdType k = 0; k < static_cast<vtkIdType>(n); ++k) s.particle_verts->InsertNextCell(1, &k);
    s.vert_count = n;
  }
  s.particle_points->Modified();
  s.radius->Modified();
  s.particle_scalar->Modified();
  s.particle_verts->Modified();
  s.particles->Modified();

  const WallFrame& w = frame.walls;
  s.wall_points->SetNumberOfPoints(static_cast<vtkIdType>(w.position.size()));
  for (std::size_t i = 0; i < w.position.size(); ++i)
    s.wall_points->SetPoint(static_cast<vtkIdType>(i), w.position[i].data());
  s.wall_polys->Reset();
  s.von_mises_mpa->SetNumberOfTuples(static_cast<vtkIdType>(w.size()));
  double largest_mpa = 0.0;
  for (std::size_t c = 0; c < w.size(); ++c) {
    const auto& cell = w.cells[c];
    const vtkIdType ids[4] = {cell[0], cell[1], cell[2], cell[3]};
    s.wall_polys->InsertNextCell(cell[3] == kNoCorner ? 3 : 4, ids);
    const double mpa = c < w.von_mises.size() ? w.von_mises[c] * 1e-6 : 0.0;
    s.von_mises_mpa->SetValue(static_cast<vtkIdType>(c), mpa);
    largest_mpa = std::max(largest_mpa, mpa);
  }
  s.wall_points->Modified();
  s.wall_polys->Modified();
  s.von_mises_mpa->Modified();
  s.walls->Modified();
  s.wall_actor->SetVisibility(w.size() > 0);
  update_planes(frame);
  largest_mpa = std::max(largest_mpa, update_solids(frame.solids));
  if (s.style.wall_colour == WallColouring::von_mises) {
    // One scale for walls and solids, following each frame's largest stress (the legend says it).
    const double top = largest_mpa > 0.0 ? largest_mpa : 1.0;
    s.wall_lut->SetTableRange(0.0, top);
    s.wall_mapper->SetScalarRange(0.0, top);
    s.solid_mapper->SetScalarRange(0.0, top);
    const bool walls = w.size() > 0, solids = frame.solids.size() > 0;
    s.wall_bar->SetTitle(walls && solids ? "walls, solids: von Mises (MPa)"
                         : solids        ? "solids: von Mises (MPa)"
                                         : "walls: von Mises (MPa)");
    if (s.style.annotate && (walls || solids) && !s.renderer->HasViewProp(s.wall_bar)) s.renderer->AddActor2D(s.wall_bar);
  }
  // No spheres (a structure alone, a static solution's picture): no speed or layer scale.
  s.particle_bar->SetVisibility(frame.particles.position.empty() ? 0 : 1);
  s.time_text->SetInput(frame.caption.empty() ? fmt::format("t = {:.3f} s", frame.time).c_str() : frame.caption.c_str());
}

double FrameRenderer::update_solids(const SolidFrame& solids) {
  Scene& s = *scene_;
  // The surface changes only with the cells: found once for a run's frames.
  if (solids.cells != s.surface_of_cells) {
    s.surface = solid_surface(solids.cells);
    s.surface_of_cells = solids.cells;
    s.solid_polys->Reset();
    for (const auto& t : s.surface.triangles) {
      const vtkIdType ids[3] = {t[0], t[1], t[2]};
      s.solid_polys->InsertNextCell(3, ids);
    }
    s.solid_polys->Modified();
  }
  s.solid_points->SetNumberOfPoints(static_cast<vtkIdType>(solids.position.size()));
  for (std::size_t i = 0; i < solids.position.size(); ++i)
    s.solid_points->SetPoint(static_cast<vtkIdType>(i), solids.position[i].data());
  s.solid_von_mises_mpa->SetNumberOfTuples(static_cast<vtkIdType>(s.surface.size()));
  double largest_mpa = 0.0;
  for (std::size_t k = 0; k < s.surface.size(); ++k) {  // each face shows its tetrahedron's stress
    const std::uint32_t cell = s.surface.cell[k];
    const double mpa = cell < solids.von_mises.size() ? solids.von_mises[cell] * 1e-6 : 0.0;
    s.solid_von_mises_mpa->SetValue(static_cast<vtkIdType>(k), mpa);
    largest_mpa = std::max(largest_mpa, mpa);
  }
  s.solid_points->Modified();
  s.solid_von_mises_mpa->Modified();
  s.solids->Modified();
  s.solid_actor->SetVisibility(solids.size() > 0);
  return largest_mpa;
}

void FrameRenderer::update_planes(const FrameData& frame) {
  Scene& s = *scene_;
  const std::vector<std::array<Point3, 4>> patches = plane_patches(frame);
  s.plane_points->SetNumberOfPoints(static_cast<vtkIdType>(4 * patches.size()));
  s.plane_polys->Reset();
  for (std::size_t k = 0; k < patches.size(); ++k) {
    vtkIdType ids[4];
    for (int c = 0; c < 4; ++c) {
      ids[c] = static_cast<vtkIdType>(4 * k + c);
      s.plane_points->SetPoint(ids[c], patches[k][c].data());
    }
    s.plane_polys->InsertNextCell(4, ids);
  }
  s.plane_points->Modified();
  s.plane_polys->Modified();
  s.planes->Modified();
  s.plane_actor->SetVisibility(!patches.empty());
}

void FrameRenderer::clip_to(const FrameData& frame) {
  // From the spheres' extent, radii included: the mappers' own bounds hold
  // only the centres, and one sphere's would put its surface outside the
  // clipping range. The planes' patches count too, so that none is cut.
  auto [lo, hi] = scene_bounds(frame);
  for (const auto& patch : plane_patches(frame))
    for (const Point3& x : patch)
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], x[d]);
        hi[d] = std::max(hi[d], x[d]);
      }
  double bounds[6] = {lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]};
  scene_->renderer->ResetCameraClippingRange(bounds);
}

Image FrameRenderer::draw(const FrameData& frame) {
  Scene& s = *scene_;
  s.context.make_current();
  update(frame);
  clip_to(frame);
  s.window->Render();
  s.grab->Modified();
  s.grab->Update();
  vtkImageData* pixels = s.grab->GetOutput();
  int dims[3];
  pixels->GetDimensions(dims);
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(static_cast<std::size_t>(dims[0]) * dims[1] * 3);
  const auto* data = static_cast<const std::uint8_t*>(pixels->GetScalarPointer());
  const std::size_t row = static_cast<std::size_t>(dims[0]) * 3;
  for (int y = 0; y < dims[1]; ++y)  // VTK's rows run bottom-up
    std::memcpy(&image.rgb[static_cast<std::size_t>(y) * row], data + static_cast<std::size_t>(dims[1] - 1 - y) * row,
                row);
  return image;
}

void FrameRenderer::draw_png(const FrameData& frame, const std::filesystem::path& png) {
  Scene& s = *scene_;
  s.context.make_current();
  update(frame);
  clip_to(frame);
  s.window->Render();
  s.grab->Modified();
  s.png->Write();
  vtkUnsignedCharArray* bytes = s.png->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0) throw std::runtime_error(fmt::format("cannot encode {}", png.string()));
  write_file_atomically(png, [&](std::FILE* f) {
    const auto size = static_cast<std::size_t>(bytes->GetNumberOfValues());
    if (std::fwrite(bytes->GetPointer(0), 1, size, f) != size)
      throw std::runtime_error(fmt::format("cannot write {}: {}", png.string(), std::strerror(errno != 0 ? errno : EIO)));
  });
}

ExplicitCamera fit_camera(const CameraSettings& settings, const Point3& default_up, const Point3& bounds_min,
                          const Point3& bounds_max, double aspect_ratio) {
  ExplicitCamera camera;
  const Point3 centre{0.5 * (bounds_min[0] + bounds_max[0]), 0.5 * (bounds_min[1] + bounds_max[1]),
                      0.5 * (bounds_min[2] + bounds_max[2])};
  const Point3 half{0.5 * (bounds_max[0] - bounds_min[0]), 0.5 * (bounds_max[1] - bounds_min[1]),
                    0.5 * (bounds_max[2] - bounds_min[2])};
  const double radius = std::max(norm(half), 1e-9);  // m, of the box's bounding sphere
  const Point3 look = scaled(settings.direction, 1.0 / norm(settings.direction));
  // The sphere fits the narrower of the two view angles.
  const double half_angle = 0.5 * camera.view_angle_deg * M_PI / 180.0;
  const double narrower = aspect_ratio >= 1.0 ? half_angle : std::atan(std::tan(half_angle) * aspect_ratio);
  const double distance = radius / std::sin(narrower) / settings.zoom;
  camera.focal_point = centre;
  camera.position = {centre[0] - look[0] * distance, centre[1] - look[1] * distance, centre[2] - look[2] * distance};
  Point3 up = settings.up.value_or(default_up);
  // An up along the view direction has no meaning: take the nearest axis that is not.
  if (std::abs(dot(up, look)) > 0.999 * norm(up)) up = std::abs(look[2]) < 0.9 ? Point3{0, 0, 1} : Point3{0, 1, 0};
  camera.up = up;
  return camera;
}

std::pair<Point3, Point3> scene_bounds(const FrameData& frame) {
  Point3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  auto grow = [&](const Point3& x, double r) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], x[d] - r);
      hi[d] = std::max(hi[d], x[d] + r);
    }
  };
  for (std::size_t i = 0; i < frame.particles.size(); ++i)
    grow(frame.particles.position[i], frame.particles.radius[i]);
  for (const Point3& x : frame.walls.position) grow(x, 0.0);
  for (const Point3& x : frame.solids.position) grow(x, 0.0);
  if (lo[0] > hi[0]) return {{-1, -1, -1}, {1, 1, 1}};  // an empty scene: a unit box
  return {lo, hi};
}

std::vector<std::array<Point3, 4>> plane_patches(const FrameData& frame) {
  std::vector<std::array<Point3, 4>> patches;
  if (frame.planes.size() == 0) return patches;
  const auto [lo, hi] = scene_bounds(frame);
  const Point3 centre{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  const double half = 0.6 * norm(Point3{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});  // m
  for (std::size_t k = 0; k < frame.planes.size(); ++k) {
    const Point3& n = frame.planes.normal[k];
    const Point3& p = frame.planes.point[k];
    const double height = dot(Point3{centre[0] - p[0], centre[1] - p[1], centre[2] - p[2]}, n);
    const Point3 foot{centre[0] - height * n[0], centre[1] - height * n[1], centre[2] - height * n[2]};
    // u: the axis least along n, made normal to it; v = n x u.
    Point3 axis{0.0, 0.0, 0.0};
    axis[std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2]) ? 0 : std::abs(n[1]) <= std::abs(n[2]) ? 1 : 2] = 1.0;
    const double along = dot(axis, n);
    const Point3 tangent{axis[0] - along * n[0], axis[1] - along * n[1], axis[2] - along * n[2]};
    const Point3 u = scaled(tangent, 1.0 / norm(tangent));
    const Point3 v{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    std::array<Point3, 4> patch;
    const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int c = 0; c < 4; ++c)
      for (int d = 0; d < 3; ++d) patch[c][d] = foot[d] + half * (signs[c][0] * u[d] + signs[c][1] * v[d]);
    patches.push_back(patch);
  }
  return patches;
}

double free_fall_speed(const Point3& gravity, const Point3& bounds_min, const Point3& bounds_max) {
  const double g = norm(gravity);
  if (g == 0.0) return 1.0;
  const Point3 extent{bounds_max[0] - bounds_min[0], bounds_max[1] - bounds_min[1], bounds_max[2] - bounds_min[2]};
  // m: the box's extent along gravity
  const double height = (std::abs(extent[0] * gravity[0]) + std::abs(extent[1] * gravity[1]) +
                         std::abs(extent[2] * gravity[2])) / g;
  return std::max(std::sqrt(2.0 * g * height), 1e-3);
}

}  // namespace gfem::render
