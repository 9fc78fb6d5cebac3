#include "tasks/row_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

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
    write_all(pending_.data(), whole_);
  } catch (...) {
    // A full disk may take part of the rows: cut back to the last whole row,
    // and drop these rows rather than write them twice.
    [[maybe_unused]] const int cut = ::ftruncate(fd_, static_cast<off_t>(bytes_));
    pending_.clear();
    whole_ = 0;
    throw;
  }
  bytes_ += whole_;
  pending_.erase(0, whole_);
  whole_ = 0;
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
