#pragma once
// L doubles side by side, one per element of a block, with element-wise
// arithmetic. A kernel written once for a scalar type T (double for one
// element, the stiffness and the tests) runs on T = Lanes<L> over L elements
// at a time: the compiler turns the element-wise loops into SIMD
// instructions, and the latency chains of L elements (square roots,
// divisions) run side by side instead of one after the other.
#include <cmath>
#include <limits>

// For the small helpers of lane kernels: GCC's inliner gives up on them
// inside large kernels, and a call per 3-vector dot product costs more
// than the product.
#define GFEM_ALWAYS_INLINE inline __attribute__((always_inline))

namespace gfem {

template <int L>
struct LaneMask {
  bool lane[L];
  LaneMask& operator|=(const LaneMask& o) {
    for (int l = 0; l < L; ++l) lane[l] = lane[l] || o.lane[l];
    return *this;
  }
};

template <int L>
struct Lanes {
  double v[L];

  Lanes() = default;
  // Implicit: constants of the scalar code mix with lanes.
  Lanes(double a) {  // NOLINT(google-explicit-constructor)
    for (int l = 0; l < L; ++l) v[l] = a;
  }

#define GFEM_LANES_OP(op)                                              \
  friend Lanes operator op(const Lanes& a, const Lanes& b) {           \
    Lanes r;                                                           \
    for (int l = 0; l < L; ++l) r.v[l] = a.v[l] op b.v[l];             \
    return r;                                                          \
  }                                                                    \
  Lanes& operator op##=(const Lanes& b) {                              \
    for (int l = 0; l < L; ++l) v[l] = v[l] op b.v[l];                 \
    return *this;                                                      \
  }
  GFEM_LANES_OP(+)
  GFEM_LANES_OP(-)
  GFEM_LANES_OP(*)
  GFEM_LANES_OP(/)
#undef GFEM_LANES_OP

  friend Lanes operator-(const Lanes& a) {
    Lanes r;
    for (int l = 0; l < L; ++l) r.v[l] = -a.v[l];
    return r;
  }
  friend Lanes sqrt(const Lanes& a) {
    Lanes r;
    for (int l = 0; l < L; ++l) r.v[l] = std::sqrt(a.v[l]);
    return r;
  }
  friend LaneMask<L> operator<=(const Lanes& a, const Lanes& b) {
    LaneMask<L> m;
    for (int l = 0; l < L; ++l) m.lane[l] = a.v[l] <= b.v[l];
    return m;
  }
  // True where the value is not a positive finite number (NaN included).
  friend LaneMask<L> not_positive_finite(const Lanes& a) {
    LaneMask<L> m;
    for (int l = 0; l < L; ++l) m.lane[l] = !(a.v[l] > 0.0 && a.v[l] <= std::numeric_limits<double>::max());
    return m;
  }
};

inline bool not_positive_finite(double a) { return !(a > 0.0 && a <= std::numeric_limits<double>::max()); }

// bool for double, LaneMask<L> for Lanes<L>.
template <class T>
using MaskOf = decltype(T{} <= T{});

}  // namespace gfem
