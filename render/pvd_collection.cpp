#include "render/pvd_collection.hpp"

#include "scenarios/vtk_serial.hpp"

#include <fmt/format.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

#include "render/vtk_errors.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem::render {

namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}", file.string(), what));
}

std::string xml_attribute(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Strict: the whole attribute must be one finite number, as "{}" printed it.
bool parse_time(const char* text, double& value) {
  const char* end = text + std::strlen(text);
  const auto [rest, error] = std::from_chars(text, end, value);
  return error == std::errc() && rest == end && rest != text && std::isfinite(value);
}

// The DataSet entries of a .pvd as written (paths relative to its folder).
std::vector<PvdEntry> parse_pvd(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) bad(file, "no such file");
  if (!std::filesystem::is_regular_file(status)) bad(file, "is not a file");

  vtkNew<vtkXMLDataParser> parser;
  detail::VtkErrors errors;
  errors.observe(*parser);
  parser->SetFileName(file.c_str());
  // The parser's message carries the line and column ("Error parsing XML in
  // stream at line 3, column 5, ...: mismatched tag").
  if (!parser->Parse() || errors.any())
    bad(file, errors.any() ? errors.message() : std::string("cannot be parsed as XML"));

  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root || std::string_view(root->GetName()) != "VTKFile")
    bad(file, fmt::format("the root element is <{}>, expected <VTKFile>", root ? root->GetName() : ""));
  const char* type = root->GetAttribute("type");
  if (!type || std::string_view(type) != "Collection")
    bad(file, fmt::format("<VTKFile type=\"{}\">, expected type=\"Collection\" (a .pvd)", type ? type : ""));
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection) bad(file, "no <Collection> element in <VTKFile>");

  std::vector<PvdEntry> entries;
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* element = collection->GetNestedElement(k);
    const std::string where = fmt::format("entry {} of <Collection>", k + 1);
    if (std::string_view(element->GetName()) != "DataSet")
      bad(file, fmt::format("{} is <{}>, expected <DataSet>", where, element->GetName()));
    const char* timestep = element->GetAttribute("timestep");
    const char* path = element->GetAttribute("file");
    if (!timestep) bad(file, fmt::format("{} has no timestep attribute", where));
    PvdEntry entry;
    if (!parse_time(timestep, entry.time_s))
      bad(file, fmt::format("{} has timestep=\"{}\", expected a finite number (s)", where, timestep));
    if (!path || !*path) bad(file, fmt::format("{} has no file attribute", where));
    entry.file = path;
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace

PvdCollection::PvdCollection(std::filesystem::path pvd_file) : pvd_file_(std::move(pvd_file)) {}

PvdCollection PvdCollection::resume(std::filesystem::path pvd_file, double time_s) {
  PvdCollection series(std::move(pvd_file));
  std::error_code ec;
  if (!std::filesystem::exists(series.pvd_file_, ec)) return series;
  for (PvdEntry& entry : parse_pvd(series.pvd_file_))
    if (entry.time_s < time_s) series.entries_.push_back(std::move(entry));
  return series;
}

void PvdCollection::add(double time_s, const std::filesystem::path& dataset_relative_path) {
  if (!std::isfinite(time_s))
    throw std::invalid_argument(fmt::format("{}: time {} s is not finite", pvd_file_.string(), time_s));
  if (!entries_.empty() && time_s < entries_.back().time_s)
    throw std::invalid_argument(fmt::format("{}: time {} s is before the last entry's, {} s", pvd_file_.string(), time_s,
                                            entries_.back().time_s));
  entries_.push_back({time_s, dataset_relative_path});
  try {
    write();
  } catch (...) {
    entries_.pop_back();  // the file on disk still lists what entries_ now does
    throw;
  }
}

void PvdCollection::write() const {
  std::string text = "<?xml version=\"1.0\"?>\n"
                     "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                     "  <Collection>\n";
  for (const PvdEntry& entry : entries_)
    // "{}" prints the shortest text that reads back as the same double.
    fmt::format_to(std::back_inserter(text), "    <DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", entry.time_s,
                   xml_attribute(entry.file.generic_string()));
  text += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(pvd_file_, [&](std::FILE* f) {
    if (std::fwrite(text.data(), 1, text.size(), f) != text.size())
      throw std::runtime_error(fmt::format("cannot write {}: {}", pvd_file_.string(), std::strerror(errno)));
  });
}

std::vector<PvdEntry> read_pvd(const std::filesystem::path& pvd_file) {
  keep_vtk_on_calling_thread();
  std::vector<PvdEntry> entries = parse_pvd(pvd_file);
  const std::filesystem::path folder = pvd_file.parent_path();
  for (PvdEntry& entry : entries)
    if (entry.file.is_relative()) entry.file = folder / entry.file;
  return entries;
}

}  // namespace gfem::render
