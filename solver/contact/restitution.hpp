#pragma once
// Damping that makes a contact law hit a coefficient of restitution e.
//
// For a normal law F = K delta^p with a dashpot a sqrt(m* K) delta^((p-1)/2)
// delta_dot, scaling delta and t removes m*, K and the impact speed: the
// restitution depends on the dimensionless coefficient a alone
//   x'' = -x^p - a x^((p-1)/2) x',  x(0) = 0, x'(0) = 1,  e = -x'(t_end).
// Closed forms exist for p = 1 (a = 2 zeta) and p = 3/2 (a = Tsuji's alpha);
// other exponents are calibrated numerically from the same equation.
namespace gfem {

// zeta = -ln e / sqrt(pi^2 + ln^2 e); 1 (critical) for e = 0.
double linear_damping_ratio(double restitution);

// Tsuji et al. (1992) alpha = sqrt(5) (-ln e) / sqrt(pi^2 + ln^2 e);
// sqrt(5) for e = 0. Exact for the unclipped damped Hertz spring
// (Antypov & Elliott 2011).
double tsuji_alpha(double restitution);

// e of the dimensionless equation above, integrated with RK4; 0 when the
// contact does not open (overdamped).
double power_law_restitution(double exponent, double damping_coefficient);

// The a that gives restitution e for exponent p, by bisection on
// power_law_restitution.
double power_law_damping_for_restitution(double exponent, double restitution);

}  // namespace gfem
