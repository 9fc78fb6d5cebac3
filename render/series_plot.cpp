#include "render/series_plot.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <vtkAxis.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/osmesa_context.hpp"
#include "scenarios/vtk_serial.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem::render {

namespace {

struct Columns {
  std::vector<std::string> name;
  std::vector<std::vector<double>> value;  // per column
  int index(const std::string& n) const {
    for (std::size_t k = 0; k < name.size(); ++k)
      if (name[k] == n) return static_cast<int>(k);
    return -1;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> items;
  std::istringstream in(line);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

Columns read_series(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("cannot read {}", file.string()));
  Columns c;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(fmt::format("{}: empty file", file.string()));
  c.name = split(line);
  c.value.resize(c.name.size());
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> items = split(line);
    if (items.size() != c.name.size())
      throw std::runtime_error(fmt::format("{}:{}: {} fields, the header has {}", file.string(), number, items.size(),
                                           c.name.size()));
    for (std::size_t k = 0; k < items.size(); ++k) {
      try {
        c.value[k].push_back(std::stod(items[k]));
      } catch (const std::exception&) {
        throw std::runtime_error(
            fmt::format("{}:{}: '{}' in column {} is not a number", file.string(), number, items[k], c.name[k]));
      }
    }
  }
  for (const char* needed : {"t", "kinetic_translational", "kinetic_rotational", "contacts"})
    if (c.index(needed) < 0)
      throw std::runtime_error(fmt::format("{}: no column '{}' (not a gfem series.csv?)", file.string(), needed));
  return c;
}

void style_chart(vtkChartXY* chart, const char* title, const char* y_label, int font_px) {
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(font_px + 4);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("t (s)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(y_label);
  for (int a : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    chart->GetAxis(a)->GetTitleProperties()->SetFontSize(font_px);
    chart->GetAxis(a)->GetLabelProperties()->SetFontSize(font_px);
  }
}

}  // namespace

void plot_series(const std::filesystem::path& series_csv, const std::filesystem::path& png, int width, int height) {
  keep_vtk_on_calling_thread();
  const Columns c = read_series(series_csv);
  const std::size_t rows = c.value[0].size();
  vtkNew<vtkTable> table;
  auto add_column = [&](const std::string& name, const std::vector<double>& values) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfValues(static_cast<vtkIdType>(rows));
    for (std::size_t i = 0; i < rows; ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
    table->AddColumn(a);
    return table->GetNumberOfColumns() - 1;
  };
  const vtkIdType t = add_column("t", c.value[c.index("t")]);
  std::vector<double> kinetic(rows);
  for (std::size_t i = 0; i < rows; ++i)
    kinetic[i] = c.value[c.index("kinetic_translational")][i] + c.value[c.index("kinetic_rotational")][i];
  const vtkIdType ke = add_column("kinetic energy", kinetic);
  const vtkIdType contacts = add_column("contacts", c.value[c.index("contacts")]);
  std::vector<vtkIdType> census;  // in_<region> columns, then elsewhere and lost
  for (std::size_t k = 0; k < c.name.size(); ++k)
    if (c.name[k].rfind("in_", 0) == 0 || c.name[k] == "elsewhere" || c.name[k] == "lost")
      census.push_back(add_column(c.name[k], c.value[k]));

  OsmesaContext context(width, height);
  context.make_current();
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetSize(width, height);
  window->SetOffScreenRendering(1);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  window->SetOwnContext(false);
  vtkNew<vtkContextView> view;
  view->SetRenderWindow(window);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartMatrix> matrix;
  const int panels = census.empty() ? 2 : 3;
  matrix->SetSize(vtkVector2i(1, panels));
  // Room for the axis labels and titles (pixels), and between the panels.
  matrix->SetBorders(width / 14, height / 24, width / 40, height / 30);
  matrix->SetGutter(vtkVector2f(0.0f, static_cast<float>(height) / 10.0f));
  view->GetScene()->AddItem(matrix);
  const int font_px = std::max(10, height / 60);

  // Panels from the bottom: census, contacts, kinetic energy on top.
  vtkChartXY* energy = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, panels - 1)));
  style_chart(energy, "kinetic energy", "J", font_px);
  energy->AddPlot(vtkChart::LINE)->SetInputData(table, t, ke);
  vtkChartXY* touching = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, panels - 2)));
  style_chart(touching, "touching contacts", "contacts", font_px);
  touching->AddPlot(vtkChart::LINE)->SetInputData(table, t, contacts);
  if (!census.empty()) {
    vtkChartXY* counts = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, 0)));
    style_chart(counts, "particles per region", "particles", font_px);
    counts->SetShowLegend(true);
    static constexpr unsigned char kColours[][3] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                                                    {214, 39, 40},  {148, 103, 189}, {140, 86, 75}};
    for (std::size_t k = 0; k < census.size(); ++k) {
      vtkPlot* line = counts->AddPlot(vtkChart::LINE);
      line->SetInputData(table, t, census[k]);
      const auto& rgb = kColours[k % 6];
      line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    }
  }

  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0) throw std::runtime_error(fmt::format("cannot encode {}", png.string()));
  write_file_atomically(png, [&](std::FILE* f) {
    const auto size = static_cast<std::size_t>(bytes->GetNumberOfValues());
    if (std::fwrite(bytes->GetPointer(0), 1, size, f) != size)
      throw std::runtime_error(fmt::format("cannot write {}: {}", png.string(), std::strerror(errno != 0 ? errno : EIO)));
  });
}

}  // namespace gfem::render
