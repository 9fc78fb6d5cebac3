#include "tasks/output_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string>

namespace gfem {

namespace {

// What the holder wrote into the lock file ("PID HOST"), or empty.
std::string holder_of(int fd) {
  std::array<char, 256> text{};
  const ssize_t n = ::pread(fd, text.data(), text.size() - 1, 0);
  if (n <= 0) return {};
  std::string holder(text.data(), static_cast<std::size_t>(n));
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
  return holder;
}

std::string describe(const std::string& holder) {
  const auto space = holder.find(' ');
  if (holder.empty()) return "another process";
  if (space == std::string::npos) return fmt::format("another process (PID {})", holder);
  return fmt::format("another process (PID {} on {})", holder.substr(0, space), holder.substr(space + 1));
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputLockError(fmt::format("cannot make the output folder {}: {}", dir.string(), ec.message()));
  const std::filesystem::path file = dir / kOutputLockName;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputLockError(fmt::format("cannot open {}: {}", file.string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = holder_of(fd_);
    ::close(fd_);
    if (error == EWOULDBLOCK)
      throw OutputLockError(fmt::format("{} is in use: {} is writing into it ({} is locked); wait for it to end or "
                                        "choose another --out",
                                        dir.string(), describe(holder), file.string()));
    throw OutputLockError(fmt::format("cannot lock {}: {}", file.string(), std::strerror(error)));
  }
  // Who holds it, for the message a second writer gets. Best effort: the
  // flock is the lock, the text only names its holder.
  std::array<char, 128> host{};
  if (::gethostname(host.data(), host.size() - 1) != 0) host[0] = '\0';
  const std::string text = fmt::format("{} {}\n", ::getpid(), host.data());
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd_, text.data(), text.size(), 0);
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  // Cleared while still held, so that the file never names a process that
  // has ended normally.
  [[maybe_unused]] const int cleared = ::ftruncate(fd_, 0);
  ::close(fd_);  // releases the flock
}

}  // namespace gfem
