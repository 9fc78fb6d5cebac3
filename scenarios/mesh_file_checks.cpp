#include "scenarios/mesh_file_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/mesh_import.hpp"

namespace gfem {

namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MeshImportError(fmt::format("{}: cannot be opened", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

constexpr std::uintmax_t kStlHeaderBytes = 84;    // 80-byte header and the uint32 triangle count
constexpr std::uintmax_t kStlTriangleBytes = 50;  // 12 floats and a 2-byte attribute

// Whether VTK's STL reader will read the file as binary. VTK 9.1 does not
// look for "solid": it asks kwsys' DetectFileType, which calls the first 256
// bytes binary when 5 % or more of them are neither printable ASCII
// (0x20-0x7f) nor tab, newline or carriage return (an empty file: binary
// too). The checks must follow the same call, or a file that starts with
// "solid" but has a few stray bytes is checked as ASCII while VTK reads its
// bytes 80-83 as a triangle count (the fuzzer found one that asked for 18 GB).
bool vtk_reads_stl_as_binary(const std::string& first_bytes) {
  if (first_bytes.empty()) return true;
  std::size_t text = 0;
  for (const char c : first_bytes) {
    const auto byte = static_cast<unsigned char>(c);
    text += (byte >= 0x20 && byte <= 0x7f) || byte == '\n' || byte == '\r' || byte == '\t';
  }
  const double binary_fraction = static_cast<double>(first_bytes.size() - text) / static_cast<double>(first_bytes.size());
  return binary_fraction >= 0.05;
}

// Whitespace-separated words of a text, one at a time.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}
  bool next(std::string_view& word) {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    if (at_ >= text_.size()) return false;
    const std::size_t start = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    word = text_.substr(start, at_ - start);
    return true;
  }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
};

// The word as a number (NaN and infinities included), or nothing.
std::optional<double> number_of(std::string_view word) {
  const std::string text(word);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

std::optional<long long> count_of(std::string_view word) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || value < 0) return std::nullopt;
  return value;
}

void check_ascii_stl(const std::filesystem::path& file, const std::string& text) {
  Words words(text);
  std::string_view w;
  long long begun = 0, ended = 0, vertices = 0;
  bool end_solid = false;
  while (words.next(w)) {
    if (w == "facet") ++begun;
    else if (w == "endfacet") ++ended;
    else if (w == "vertex") ++vertices;
    else if (w == "endsolid") end_solid = true;
  }
  if (begun != ended || vertices != 3 * ended || !end_solid)
    throw MeshImportError(fmt::format("{}: the ASCII STL file is truncated or malformed: {} facets begun, {} ended, "
                                      "{} vertices (3 per facet expected){}",
                                      file.string(), begun, ended, vertices, end_solid ? "" : ", and no endsolid"));
}

}  // namespace

void check_stl_file(const std::filesystem::path& file) {
  const std::uintmax_t size = std::filesystem::file_size(file);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw MeshImportError(fmt::format("{}: cannot be opened", file.string()));
  constexpr std::size_t kSniffedBytes = 256;  // what VTK looks at to choose
  std::string head(kSniffedBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (!vtk_reads_stl_as_binary(head)) {
    check_ascii_stl(file, file_text(file));
    return;
  }
  std::uint32_t count = 0;
  const bool has_count = head.size() >= kStlHeaderBytes;
  if (has_count)
    for (int k = 3; k >= 0; --k) count = (count << 8) | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(k)]);
  const std::uintmax_t binary_size = kStlHeaderBytes + kStlTriangleBytes * std::uintmax_t{count};
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  const std::string why_binary = first != std::string::npos && head.compare(first, 5, "solid") == 0
                                     ? " (it starts like ASCII STL, but 5 % or more of its first 256 bytes are not "
                                       "ASCII text, so it is read as binary)"
                                     : "";
  if (!has_count)
    throw MeshImportError(fmt::format("{}: the binary STL file is truncated: {} bytes, less than its {}-byte header{}",
                                      file.string(), size, kStlHeaderBytes, why_binary));
  if (size < binary_size)
    throw MeshImportError(fmt::format("{}: the binary STL header declares {} triangles ({} bytes), but the file has "
                                      "{} bytes: room for {} triangles; it is truncated or its count is wrong{}",
                                      file.string(), count, binary_size, size,
                                      (size - kStlHeaderBytes) / kStlTriangleBytes, why_binary));
}

namespace {
// Whether VTK's legacy reader takes the word for `keyword` (lower case): it
// compares a word's lower-cased start with it, so "CELLSxyz" is CELLS to it
// (a fuzzer finding), and the checks must see what it will read.
bool vtk_keyword(std::string_view word, std::string_view keyword) {
  if (word.size() < keyword.size()) return false;
  for (std::size_t k = 0; k < keyword.size(); ++k)
    if (std::tolower(static_cast<unsigned char>(word[k])) != keyword[k]) return false;
  return true;
}

// The cell section a word opens for VTK, by the name used in messages, or
// null (no name is a prefix of another, nor of CELL_DATA or POINT_DATA).
const char* cell_section_keyword(std::string_view word) {
  for (const char* keyword : {"POLYGONS", "CELLS", "CELL_TYPES", "LINES", "VERTICES", "TRIANGLE_STRIPS"}) {
    std::string lower(keyword);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (vtk_keyword(word, lower)) return keyword;
  }
  return nullptr;
}

// A legacy cell section is, per cell, its point count and that many point
// ids: the values must be exactly n such runs. VTK 9.1 trusts the cell count
// and reads past a shorter section (a fuzzer finding: CELLS 341 3).
void check_cell_section(const std::filesystem::path& file, const std::string& keyword, long long cells,
                        const std::vector<long long>& values, long long points) {
  // VTK reads these as int: a larger value overflows its reader (a fuzzer
  // finding), and a point id must name a declared point.
  for (std::size_t k = 0; k < values.size(); ++k)
    if (values[k] > std::numeric_limits<int>::max())
      throw MeshImportError(fmt::format("{}: value {} of the {} section is too large", file.string(), k, keyword));
  std::size_t at = 0;
  for (long long c = 0; c < cells; ++c) {
    if (at >= values.size() || values[at] > static_cast<long long>(values.size() - at - 1))
      throw MeshImportError(fmt::format("{}: the {} line declares {} cells in {} values, but cell {} does not fit in "
                                        "them",
                                        file.string(), keyword, cells, values.size(), c));
    for (std::size_t k = at + 1; k <= at + static_cast<std::size_t>(values[at]); ++k)
      if (values[k] >= points)
        throw MeshImportError(fmt::format("{}: cell {} of the {} section names point {}, but the file declares {} "
                                          "points",
                                          file.string(), c, keyword, values[k], points));
    at += 1 + static_cast<std::size_t>(values[at]);
  }
  if (at != values.size())
    throw MeshImportError(fmt::format("{}: the {} line declares {} cells in {} values, but the cells take {}",
                                      file.string(), keyword, cells, values.size(), at));
}

// Whether VTK's legacy reader takes the file for ASCII: it reads two lines,
// then one word, and compares the word's lower-cased start with "ascii", so
// "aSCII" is ASCII to it, and so is a word after a blank third line. A check
// that only knew "ASCII" at the start of line 3 let such a file through
// unchecked, and VTK 9.1 crashed on a byte 0xff in its POLYGONS section (a
// fuzzer finding).
bool vtk_reads_as_ascii(const std::string& text) {
  std::size_t at = 0;
  for (int k = 0; k < 2 && at != std::string::npos; ++k) {
    at = text.find('\n', at);
    if (at != std::string::npos) ++at;
  }
  if (at == std::string::npos) return false;  // VTK stops at the header
  Words words(std::string_view(text).substr(at));
  std::string_view type;
  return words.next(type) && vtk_keyword(type, "ascii");
}
}  // namespace

void check_legacy_vtk_file(const std::filesystem::path& file) {
  const std::string text = file_text(file);
  // The word after the two header lines says ASCII or BINARY; binary data
  // VTK checks against the declared sizes itself, and gfem compares the
  // counts after reading.
  if (!vtk_reads_as_ascii(text)) return;
  // VTK's legacy reader dereferences a null pointer on a NUL byte where it
  // reads a keyword (a fuzzer finding, bench/RESULTS.md); an ASCII file has no
  // business holding any byte that is not text.
  const auto binary = std::find_if(text.begin(), text.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return (byte < 0x20 && byte != '\n' && byte != '\r' && byte != '\t') || byte == 0x7f;
  });
  if (binary != text.end()) {
    const auto offset = static_cast<std::size_t>(binary - text.begin());
    const auto line_number = 1 + std::count(text.begin(), binary, '\n');
    throw MeshImportError(fmt::format("{}: line {} (byte {}) holds a control character (code {}), which an ASCII "
                                      "VTK file cannot hold",
                                      file.string(), line_number, offset, static_cast<int>(static_cast<unsigned char>(*binary))));
  }
  Words words(text);
  long long declared_points = 0;  // cells may only name these
  std::string_view w;
  auto truncated = [&](const std::string& what) {
    throw MeshImportError(fmt::format("{}: the file is truncated: {}", file.string(), what));
  };
  while (words.next(w)) {
    if (vtk_keyword(w, "points")) {
      std::string_view n_word, type;
      if (!words.next(n_word) || !words.next(type)) truncated("it ends inside the POINTS line");
      const auto n = count_of(n_word);
      if (!n) throw MeshImportError(fmt::format("{}: the POINTS line has no valid point count", file.string()));
      // VTK counts points in an int; three coordinates each must not overflow the loop below either.
      if (*n > std::numeric_limits<int>::max())
        throw MeshImportError(fmt::format("{}: the POINTS line declares {} points, more than a VTK file can hold",
                                          file.string(), *n));
      declared_points = *n;
      for (long long i = 0; i < 3 * *n; ++i) {
        if (!words.next(w)) truncated(fmt::format("it declares {} points and ends inside point {}", *n, i / 3));
        const auto x = number_of(w);
        if (!x) throw MeshImportError(fmt::format("{}: point {} has a coordinate that is not a number", file.string(), i / 3));
        if (!std::isfinite(*x))
          throw MeshImportError(fmt::format("{}: point {} is not finite (a coordinate is {})", file.string(), i / 3, *x));
      }
    } else if (const char* keyword_name = cell_section_keyword(w)) {
      const std::string keyword(keyword_name);
      std::string_view n_word, size_word;
      if (!words.next(n_word)) truncated(fmt::format("it ends inside the {} line", keyword));
      const auto n = count_of(n_word);
      std::optional<long long> values = n;
      if (keyword != "CELL_TYPES") {
        if (!words.next(size_word)) truncated(fmt::format("it ends inside the {} line", keyword));
        values = count_of(size_word);
      }
      // The counts too: VTK 9.1 crashes on a count it cannot read.
      if (!n || !values || *n > std::numeric_limits<int>::max() || *values > std::numeric_limits<int>::max())
        throw MeshImportError(
            fmt::format("{}: the {} line's counts are not non-negative integers", file.string(), keyword));
      // Every value is a count or a point id: VTK 9.1's reader crashes on a
      // word it cannot read as an integer there (a fuzzer finding).
      std::vector<long long> section;
      for (long long i = 0; i < *values; ++i) {
        if (!words.next(w))
          truncated(fmt::format("its {} section declares {} values and ends after {}", keyword, *values, i));
        const auto value = count_of(w);
        if (!value)
          throw MeshImportError(fmt::format("{}: value {} of the {} section is not a non-negative integer",
                                            file.string(), i, keyword));
        section.push_back(*value);
      }
      if (keyword != "CELL_TYPES") check_cell_section(file, keyword, *n, section, declared_points);
    }
  }
}

}  // namespace gfem
