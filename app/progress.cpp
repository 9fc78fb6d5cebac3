#include "app/progress.hpp"

#include <fmt/format.h>

#include <string>

namespace gfem {

namespace {
std::string clock(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}
}  // namespace

void ProgressReporter::operator()(const RunProgress& p) {
  const double fraction = p.total_steps ? static_cast<double>(p.step) / static_cast<double>(p.total_steps) : 1.0;
  const double rate = p.wall_s > 0.0 ? static_cast<double>(p.step * particles_) / p.wall_s : 0.0;
  const double eta = fraction > 0.0 ? p.wall_s * (1.0 - fraction) / fraction : 0.0;
  if (terminal_) {
    constexpr int kWidth = 40;
    const int filled = static_cast<int>(fraction * kWidth);
    fmt::print(stderr, "\r[{}{}] {:5.1f}%  ETA {}  {:.3g} particle-steps/s ", std::string(filled, '#'),
               std::string(kWidth - filled, '.'), 100.0 * fraction, clock(eta), rate);
    drawn_ = true;
    return;
  }
  const int decile = static_cast<int>(fraction * 10.0);
  if (decile > last_decile_ || p.wall_s - last_line_wall_s_ > 60.0) {
    last_decile_ = decile;
    last_line_wall_s_ = p.wall_s;
    fmt::print(stderr, "progress: step {}/{} ({:.0f}%), wall {}, ETA {}, {:.3g} particle-steps/s\n", p.step,
               p.total_steps, 100.0 * fraction, clock(p.wall_s), clock(eta), rate);
  }
}

void ProgressReporter::finish() {
  if (drawn_) fmt::print(stderr, "\n");
}

}  // namespace gfem
