#pragma once
// One writer per output folder (issue 17): two runs writing into one --out
// would interleave their rows and cut each other's files on restart. A run
// holds an exclusive flock(2) on DIR/.gfem.lock from before it touches
// anything in DIR until it ends; the lock goes with the process (also on
// kill -9), so a stale lock file never blocks the next run.
#include <filesystem>
#include <stdexcept>

namespace gfem {

// Another process holds the folder, or the lock file cannot be made. The
// message names the folder and, when the holder wrote it, its PID and host.
class OutputLockError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kOutputLockName = ".gfem.lock";

class OutputLock {
 public:
  // Creates dir if needed and takes the lock without waiting; throws
  // OutputLockError if another process holds it.
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace gfem
