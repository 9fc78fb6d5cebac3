#pragma once
// L doubles side by side, one per element or contact of a block, with
// element-wise arithmetic. A kernel written once for a scalar type T (double
// for one item: the stiffness, the tests, the odd cases) runs on T = Lanes<L>
// over L items at a time: the compiler turns the element-wise loops into
// SIMD instructions, and the latency chains of L items (square roots,
// divisions) run side by side instead of one after the other. Each lane does
// the very operations the scalar code does, in the same order, so a lane's
// result has the bits of the scalar one: results do not depend on which
// items happened to share a block (docs/architecture.md rule 2: the same
// bits on any number of threads).
#include <cmath>
#include <limits>

// For the small helpers of lane kernels: GCC's inliner gives up on them
// inside large kernels, and a call per 3-vector dot product costs more
// than the product.
#define GFEM_ALWAYS_INLINE inline __attribute__((always_inline))

// A kernel compiled twice, for AVX2 and for the baseline x86-64, the loader
// choosing by the processor (GCC's target_clones, an ifunc); no FMA, so the
// same bits. Not under ThreadSanitizer: the loader runs the chooser before
// TSan's runtime has started, and the instrumented chooser crashes the
// program as it loads.
#if defined(__SANITIZE_THREAD__)
#define GFEM_AVX2_CLONES
#else
#define GFEM_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif

namespace gfem {

template <int L>
struct LaneMask {
  bool lane[L];

  friend GFEM_ALWAYS_INLINE LaneMask operator|(const LaneMask& a, const LaneMask& b) {
    LaneMask m;
    for (int l = 0; l < L; ++l) m.lane[l] = a.lane[l] || b.lane[l];
    return m;
  }
  friend GFEM_ALWAYS_INLINE LaneMask operator&(const LaneMask& a, const LaneMask& b) {
    LaneMask m;
    for (int l = 0; l < L; ++l) m.lane[l] = a.lane[l] && b.lane[l];
    return m;
  }
  friend GFEM_ALWAYS_INLINE LaneMask operator!(const LaneMask& a) {
    LaneMask m;
    for (int l = 0; l < L; ++l) m.lane[l] = !a.lane[l];
    return m;
  }
  LaneMask& operator|=(const LaneMask& o) { return *this = *this | o; }
  bool all() const {
    bool r = true;
    for (int l = 0; l < L; ++l) r = r && lane[l];
    return r;
  }
};

// GCC takes no vector_size that depends on a template parameter: one
// specialisation per block width in use.
template <int L>
struct LaneVector;
template <>
struct LaneVector<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct LaneVector<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct LaneVector<8> {
  typedef double type __attribute__((vector_size(64)));
};

template <int L>
struct Lanes {
  // GCC's vector type, not double[L]: a block value is then one register
  // (or a pair of SSE2 ones) that the compiler copies as a whole; with an
  // array it split every copy of a struct of lanes into integer moves and
  // re-packs (the tetrahedron kernel spent a fifth of its instructions on
  // them). v[l] still indexes a lane. The element-wise operators are IEEE
  // operations lane by lane, the bits of the scalar ones.
  using Vector = typename LaneVector<L>::type;
  Vector v;

  Lanes() = default;
  GFEM_ALWAYS_INLINE explicit Lanes(Vector a) : v(a) {}
  // Implicit: constants of the scalar code mix with lanes.
  // a - 0 is a in every lane to the bit, -0 included (0 + a would make +0).
  GFEM_ALWAYS_INLINE Lanes(double a) {  // NOLINT(google-explicit-constructor)
    v = a - Vector{};
  }

#define GFEM_LANES_OP(op)                                                     \
  friend GFEM_ALWAYS_INLINE Lanes operator op(const Lanes& a, const Lanes& b) { \
    return Lanes(a.v op b.v);                                                 \
  }                                                                           \
  GFEM_ALWAYS_INLINE Lanes& operator op##=(const Lanes& b) {                  \
    v = v op b.v;                                                             \
    return *this;                                                             \
  }
  GFEM_LANES_OP(+)
  GFEM_LANES_OP(-)
  GFEM_LANES_OP(*)
  GFEM_LANES_OP(/)
#undef GFEM_LANES_OP

#define GFEM_LANES_COMPARE(op)                                                        \
  friend GFEM_ALWAYS_INLINE LaneMask<L> operator op(const Lanes& a, const Lanes& b) { \
    LaneMask<L> m;                                                                    \
    for (int l = 0; l < L; ++l) m.lane[l] = a.v[l] op b.v[l];                         \
    return m;                                                                         \
  }
  GFEM_LANES_COMPARE(<)
  GFEM_LANES_COMPARE(<=)
  GFEM_LANES_COMPARE(>)
  GFEM_LANES_COMPARE(==)
#undef GFEM_LANES_COMPARE

  friend GFEM_ALWAYS_INLINE Lanes operator-(const Lanes& a) { return Lanes(-a.v); }
  friend GFEM_ALWAYS_INLINE Lanes sqrt(const Lanes& a) {
    Lanes r;
    for (int l = 0; l < L; ++l) r.v[l] = std::sqrt(a.v[l]);
    return r;
  }
  friend GFEM_ALWAYS_INLINE Lanes abs(const Lanes& a) {
    Lanes r;
    for (int l = 0; l < L; ++l) r.v[l] = std::abs(a.v[l]);
    return r;
  }
  // m ? a : b lane by lane.
  friend GFEM_ALWAYS_INLINE Lanes select(const LaneMask<L>& m, const Lanes& a, const Lanes& b) {
    Lanes r;
    for (int l = 0; l < L; ++l) r.v[l] = m.lane[l] ? a.v[l] : b.v[l];
    return r;
  }
  // True where the value is not a positive finite number (NaN included).
  friend GFEM_ALWAYS_INLINE LaneMask<L> not_positive_finite(const Lanes& a) {
    LaneMask<L> m;
    for (int l = 0; l < L; ++l) m.lane[l] = !(a.v[l] > 0.0 && a.v[l] <= std::numeric_limits<double>::max());
    return m;
  }
};

GFEM_ALWAYS_INLINE double select(bool m, double a, double b) { return m ? a : b; }
GFEM_ALWAYS_INLINE bool not_positive_finite(double a) {
  return !(a > 0.0 && a <= std::numeric_limits<double>::max());
}

// bool for double, LaneMask<L> for Lanes<L>.
template <class T>
using MaskOf = decltype(T{} <= T{});

// A 3-vector of T: one vector, or one per lane.
template <class T>
struct Vec3Of {
  T x, y, z;
};
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> operator+(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> operator-(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> operator-(const Vec3Of<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> operator*(const T& s, const Vec3Of<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
GFEM_ALWAYS_INLINE T dot(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
GFEM_ALWAYS_INLINE Vec3Of<T> cross(const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
GFEM_ALWAYS_INLINE Vec3Of<T> select(const M& m, const Vec3Of<T>& a, const Vec3Of<T>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace gfem
