#pragma once
// Progress on stderr: a bar with ETA and throughput on a terminal, a status
// line about every 10 % (and at least once a minute) otherwise.
#include <cstdint>
#include <cstdio>

#include "tasks/run_driver.hpp"

namespace gfem {

class ProgressReporter {
 public:
  ProgressReporter(std::size_t particles, bool terminal) : particles_(particles), terminal_(terminal) {}
  void operator()(const RunProgress& p);
  void finish();

 private:
  std::size_t particles_;
  bool terminal_;
  bool drawn_ = false;
  double last_line_wall_s_ = 0.0;
  int last_decile_ = 0;
};

}  // namespace gfem
