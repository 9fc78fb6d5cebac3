#pragma once
// The JKR adhesive elastic contact (Johnson, Kendall & Roberts 1971), the
// normal law of `cohesion = "jkr"` (docs/scenarios.md, "Cohesion"). With w
// the work of adhesion (J/m2, twice a surface energy), E* and R* as for
// Hertz, and a the contact radius:
//   delta(a) = a^2 / R* - sqrt(2 pi w a / E*)
//   F(a)     = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3)        (> 0 repulsive)
// A given overlap has one contact radius on the stable branch a > a_c,
// a_c^3 = pi w R*^2 / (8 E*), where d(delta)/da = 0: there the contact of
// prescribed displacement breaks, at delta_c = -3 a_c^2 / R* and
// F = -5/6 pi w R*. The force-controlled pull-off, min F = -3/2 pi w R*, is
// at a^3 = 9 pi w R*^2 / (8 E*); F = 0 at a0^3 = 9 pi w R*^2 / (2 E*).

namespace gfem {

struct JkrParameters {
  double work_of_adhesion;  // w, J/m2
  double effective_young;   // E*, Pa
  double r_eff;             // R*, m
};

struct JkrState {
  double contact_radius = 0.0;  // a, m (on the stable branch, a >= a_c)
  double force = 0.0;           // F(a), N, > 0 pushing apart
  double stiffness = 0.0;       // dF/d(delta), N/m: negative between a_c and the pull-off's radius
  // J: the work of F from first touch (delta = 0) to delta along the branch,
  // so that a snap-in keeps the energy and a break at delta_c loses what
  // it holds there (positive: the hysteresis' loss).
  double energy = 0.0;
};

// The contact at overlap delta (m, >= delta_c; below it, the state at a_c).
// Newton on u = sqrt(a) from above the root, where the quartic
// u^4 / R* - sqrt(2 pi w / E*) u - delta is convex and rising: it converges
// monotonically; it stops once a step is below 1e-14 u (or after 100: 6 to
// 9 usually, 16 next to delta_c, where the root becomes double), a fixed
// sequence of operations for given inputs.
JkrState jkr_state(const JkrParameters& p, double delta);

// delta(a) (m) of the contact radius a (m).
double jkr_overlap(const JkrParameters& p, double a);

// a_c (m), where d(delta)/da = 0: the stable branch's end.
double jkr_critical_radius(const JkrParameters& p);

// delta_c = -3 a_c^2 / R* (m, < 0): a touching contact separated beyond it breaks.
double jkr_separation_overlap(const JkrParameters& p);

// 3/2 pi w R* (N): the largest pull a contact can hold, force controlled.
double jkr_pull_off_force(const JkrParameters& p);

// a0 (m): the contact radius of zero force, a0^3 = 9 pi w R*^2 / (2 E*).
double jkr_rest_radius(const JkrParameters& p);

// The contact radius (m) where the energy (jkr_state's) reaches `energy`
// (J, >= 0) beyond the rest radius: the deepest an undamped contact that
// touches with that kinetic energy goes (bisection to 1e-12 relative).
double jkr_largest_radius(const JkrParameters& p, double energy);

}  // namespace gfem
