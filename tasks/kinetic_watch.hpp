#pragma once
// [run] stop_when_kinetic_below = f (docs/scenarios.md, "Stopping when the
// motion has died down"): a relaxation run stops itself once its kinetic
// energy has fallen below f times its peak and stayed there. The rule sees
// the kinetic energy of the output rows (every probe_every), the same
// numbers series.csv shows, so that what stopped a run can be read there.
//
// The rule: the peak is the largest kinetic energy of the rows so far, t_p
// the time of its row (from t = 0 of the run, also after a restart). A row
// is quiet when its kinetic energy is below f times the peak (a peak of 0,
// a model at rest, makes no row quiet: a run starting at rest under a load
// does not stop at once). The run stops at the row that has been quiet,
// with every row before it back to the first of the streak, for at least
// 2 t_p. Why 2 t_p: from rest under a suddenly applied load the motion peaks
// at about a quarter period T/4 of the mode that carries it, and its kinetic
// energy swings with period T/2, so a quiet span of 2 t_p holds one of the
// swings' crests: the instants when the motion passes through its end
// state and is fastest are quiet too, not only its turning points. A run
// whose peak is its first row (it starts moving) stops at its first quiet row.
#include <cstdint>

namespace gfem {

// The rule's state: it evolves with the run and is kept by checkpoints
// (tasks/checkpoint.hpp, format 9) and by the last good state.
struct KineticWatch {
  double peak_j = 0.0;          // J, the largest kinetic energy of a row so far
  double peak_time_s = 0.0;     // s, the time of that row
  double quiet_since_s = -1.0;  // s, the first row of the current quiet streak; < 0: the last row was not quiet
};

// Takes the kinetic energy (J) of the row at time t (s); true when the run
// should stop at this row. fraction f in (0, 1).
bool watch_kinetic_energy(KineticWatch& watch, double fraction, double kinetic_j, double t_s);

}  // namespace gfem
