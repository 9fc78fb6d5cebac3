#include "tasks/row_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string_view>

namespace gfem {

namespace {
[[noreturn]] void fail(const std::filesystem::path& path, int error) {
  throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), std::strerror(error)));
}
}  // namespace

RowFile::RowFile(const std::filesystem::path& path, const std::string& header, const std::uint64_t* resume_at)
    : path_(path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (resume_at && !ec && size >= *resume_at) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd_ < 0) fail(path, errno);
    if (::ftruncate(fd_, static_cast<off_t>(*resume_at)) != 0) {
      const int error = errno;
      ::close(fd_);
      fail(path, error);
    }
    bytes_ = *resume_at;
    return;
  }
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path, errno);
  pending_ = header;
  end_row();
  try {
    flush();  // the header is there as soon as the file is
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

RowFile::~RowFile() {
  try {
    flush();
  } catch (const std::exception&) {  // the run already reported, or will see it at its last flush
  }
  ::close(fd_);
}

void RowFile::end_row() {
  whole_ = pending_.size();
  if (whole_ >= kFlushBytes) flush();
}

void RowFile::flush() {
  if (whole_ == 0) return;
  try {
    write_rows(pending_.data(), whole_);
  } catch (...) {
    // A full disk may take part of the rows: cut back to the last whole row,
    // and drop these rows rather than write them twice.
    [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(bytes_));
    pending_.clear();
    whole_ = 0;
    throw;
  }
  pending_.erase(0, whole_);
  whole_ = 0;
}

// Linux copies a write into the page cache a page at a time and gives up
// between pages on a fatal signal: a kill -9 can stop a write that spans a
// page boundary there, and nowhere else. So the rows go out as writes that
// stay within one page, and the one row that spans a boundary on its own:
// only that row, while it is copied, is ever at risk.
void RowFile::write_rows(const char* rows, std::size_t size) {
  constexpr std::uint64_t kPage = 4096;
  while (size > 0) {
    const std::uint64_t to_boundary = kPage - bytes_ % kPage;
    std::size_t piece = size;
    if (size > to_boundary) {
      // The rows that end before the boundary; if none, the row across it.
      const std::string_view before(rows, static_cast<std::size_t>(to_boundary));
      const std::size_t last = before.rfind('\n');
      const std::size_t across = std::string_view(rows, size).find('\n', before.size());
      if (last != std::string_view::npos) piece = last + 1;
      else if (across != std::string_view::npos) piece = across + 1;
    }
    write_all(rows, piece);
    bytes_ += piece;
    rows += piece;
    size -= piece;
  }
}

void RowFile::write_all(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path_, errno);
    if (n == 0) fail(path_, EIO);
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace gfem
