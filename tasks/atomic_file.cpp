#include "tasks/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace gfem {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int error) {
  throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), std::strerror(error)));
}

void sync_directory_of(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::FILE*)>& fill) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  std::FILE* f = std::fopen(temporary.c_str(), "wb");
  if (!f) fail(temporary, errno);
  int error = 0;
  try {
    fill(f);
    if (std::fflush(f) != 0 || std::ferror(f)) error = errno ? errno : EIO;
    if (!error && ::fsync(::fileno(f)) != 0) error = errno;
  } catch (...) {
    std::fclose(f);
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  if (std::fclose(f) != 0 && !error) error = errno;
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    fail(temporary, error);
  }
  std::filesystem::rename(temporary, path);
  sync_directory_of(path);
}

void publish_file(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(temporary, errno);
  const int synced = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (synced != 0) fail(temporary, error);
  std::filesystem::rename(temporary, path);
  sync_directory_of(path);
}

}  // namespace gfem
