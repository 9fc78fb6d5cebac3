#include "tasks/kinetic_watch.hpp"

namespace gfem {

bool watch_kinetic_energy(KineticWatch& watch, double fraction, double kinetic_j, double t_s) {
  if (kinetic_j > watch.peak_j) {
    watch.peak_j = kinetic_j;
    watch.peak_time_s = t_s;
    watch.quiet_since_s = -1.0;
    return false;
  }
  if (!(kinetic_j < fraction * watch.peak_j)) {  // not quiet (a NaN is not quiet either)
    watch.quiet_since_s = -1.0;
    return false;
  }
  if (watch.quiet_since_s < 0.0) watch.quiet_since_s = t_s;
  return t_s - watch.quiet_since_s >= 2.0 * watch.peak_time_s;
}

}  // namespace gfem
