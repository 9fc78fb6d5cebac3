#pragma once
// The tetrahedron's explicit kernel written once for a scalar type T:
// double for one element, Lanes<4> for a block of four side by side
// (solver/lanes.hpp). Each lane does the operations of the scalar code in
// the same order, so a lane's result has the bits of the element alone
// (docs/architecture.md rule 2). The formulas are those of tet_geometry.hpp
// and tet_stress.cpp, with every sum in the order Eigen evaluates it there,
// so that the kernel gives the bits the Eigen-based code gave.
#include "solver/elements/tet/tet_elements.hpp"
#include "solver/lanes.hpp"

namespace gfem::tet {

// A symmetric tensor (Pa or 1/s), the components of TetStressComponent.
template <class T>
struct Sym3 {
  T xx, yy, zz, yz, zx, xy;
};

// A general 3 x 3 tensor, m[row][column].
template <class T>
struct Mat3Of {
  T m[3][3];
};

template <class T>
struct Shape {
  T volume;                // m3, signed
  Vec3Of<T> gradient[4];   // 1/m, grad N_a
};

// tet_shape() of tet_geometry.hpp.
template <class T>
GFEM_ALWAYS_INLINE Shape<T> shape(const Vec3Of<T> (&x)[4]) {
  const Vec3Of<T> a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
  const Vec3Of<T> bc = cross(b, c), ca = cross(c, a), ab = cross(a, b);
  const T det = dot(a, bc);  // 6 V
  Shape<T> s;
  s.volume = det / T(6.0);
  const T inverse = T(1.0) / det;
  s.gradient[1] = inverse * bc;
  s.gradient[2] = inverse * ca;
  s.gradient[3] = inverse * ab;
  s.gradient[0] = -((s.gradient[1] + s.gradient[2]) + s.gradient[3]);
  return s;
}

template <class T>
GFEM_ALWAYS_INLINE const T& component(const Vec3Of<T>& v, int i) {
  return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

// sum_a p_a (x) g_a, summed from zero as Eigen's h += p g^T does (the zero
// decides the sign of a zero sum).
template <class T>
GFEM_ALWAYS_INLINE Mat3Of<T> field_gradient(const Vec3Of<T> (&p)[4], const Vec3Of<T> (&g)[4]) {
  Mat3Of<T> h;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      T sum = T(0.0) + component(p[0], i) * component(g[0], j);
      for (int a = 1; a < 4; ++a) sum = sum + component(p[a], i) * component(g[a], j);
      h.m[i][j] = sum;
    }
  return h;
}

// (h + h^T) / 2.
template <class T>
GFEM_ALWAYS_INLINE Sym3<T> symmetric_part(const Mat3Of<T>& h) {
  return {T(0.5) * (h.m[0][0] + h.m[0][0]), T(0.5) * (h.m[1][1] + h.m[1][1]), T(0.5) * (h.m[2][2] + h.m[2][2]),
          T(0.5) * (h.m[1][2] + h.m[2][1]), T(0.5) * (h.m[2][0] + h.m[0][2]), T(0.5) * (h.m[0][1] + h.m[1][0])};
}

// isotropic_stress() of tet_stress.cpp: lambda tr(e) I + 2 mu e, the trace
// summed as Eigen's trace() sums it. The off-diagonal terms drop
// lambda tr(e) * 0, which changes no finite result.
template <class T>
GFEM_ALWAYS_INLINE Sym3<T> isotropic(const Sym3<T>& e, const T& lambda, const T& mu) {
  const T pressure = lambda * (e.xx + (e.yy + e.zz)), shear = T(2.0) * mu;
  return {pressure + shear * e.xx, pressure + shear * e.yy, pressure + shear * e.zz,
          shear * e.yz,            shear * e.zx,            shear * e.xy};
}

// hughes_winget_update() of tet_stress.cpp on a symmetric stress s.
template <class T>
GFEM_ALWAYS_INLINE Sym3<T> hughes_winget(const Sym3<T>& s, const Mat3Of<T>& l, double dt_s, const T& lambda,
                                         const T& mu) {
  const auto& L = l.m;
  const T dt(dt_s), half(0.5 * dt_s), quarter(0.25 * dt_s);
  const T dxx = L[0][0] * dt, dyy = L[1][1] * dt, dzz = L[2][2] * dt;
  const T dyz = half * (L[1][2] + L[2][1]), dzx = half * (L[2][0] + L[0][2]), dxy = half * (L[0][1] + L[1][0]);
  const T wx = quarter * (L[2][1] - L[1][2]), wy = quarter * (L[0][2] - L[2][0]), wz = quarter * (L[1][0] - L[0][1]);
  const T w2 = (wx * wx + wy * wy) + wz * wz;
  const T k = T(2.0) / (T(1.0) + w2);
  const T q[3][3] = {{T(1.0) + k * (wx * wx - w2), k * (wx * wy - wz), k * (wx * wz + wy)},
                     {k * (wy * wx + wz), T(1.0) + k * (wy * wy - w2), k * (wy * wz - wx)},
                     {k * (wz * wx - wy), k * (wz * wy + wx), T(1.0) + k * (wz * wz - w2)}};
  const T sigma[3][3] = {{s.xx, s.xy, s.zx}, {s.xy, s.yy, s.yz}, {s.zx, s.yz, s.zz}};
  T t[3][3];  // Q sigma, in the order of Eigen's 3 x 3 product: rows 0 and 1 in SSE2 pairs, row 2 alone
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 2; ++i) t[i][j] = (q[i][0] * sigma[0][j] + q[i][1] * sigma[1][j]) + q[i][2] * sigma[2][j];
    t[2][j] = q[2][0] * sigma[0][j] + (q[2][1] * sigma[1][j] + q[2][2] * sigma[2][j]);
  }
  // (Q sigma Q^T)(i, j), symmetric: the upper half.
  const auto turned = [&](int i, int j) { return (t[i][0] * q[j][0] + t[i][1] * q[j][1]) + t[i][2] * q[j][2]; };
  const T pressure = lambda * ((dxx + dyy) + dzz), shear = T(2.0) * mu;
  return {turned(0, 0) + (pressure + shear * dxx), turned(1, 1) + (pressure + shear * dyy),
          turned(2, 2) + (pressure + shear * dzz), turned(1, 2) + shear * dyz,
          turned(0, 2) + shear * dzx,              turned(0, 1) + shear * dxy};
}

// almansi_stress(I + h) of tet_stress.cpp: F^-1 by Eigen's cofactors,
// e = (I - F^-T F^-1) / 2, sigma = C e.
template <class T>
GFEM_ALWAYS_INLINE Sym3<T> almansi(const Mat3Of<T>& h, const T& lambda, const T& mu) {
  T f[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f[i][j] = T(i == j ? 1.0 : 0.0) + h.m[i][j];
  const auto cofactor = [&](int i, int j) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    return f[i1][j1] * f[i2][j2] - f[i1][j2] * f[i2][j1];
  };
  const T c00 = cofactor(0, 0), c10 = cofactor(1, 0), c20 = cofactor(2, 0);
  const T inverse_det = T(1.0) / ((c00 * f[0][0] + c10 * f[1][0]) + c20 * f[2][0]);
  Mat3Of<T> g;  // F^-1 (i, j) = cofactor (j, i) / det
  g.m[0][0] = c00 * inverse_det;
  g.m[0][1] = c10 * inverse_det;
  g.m[0][2] = c20 * inverse_det;
  for (int i = 1; i < 3; ++i)
    for (int j = 0; j < 3; ++j) g.m[i][j] = cofactor(j, i) * inverse_det;
  // F^-T F^-1 is symmetric to the bit (the same products, summed alike).
  const auto strain = [&](int i, int j) {
    return T(0.5) * (T(i == j ? 1.0 : 0.0) - ((g.m[0][i] * g.m[0][j] + g.m[1][i] * g.m[1][j]) + g.m[2][i] * g.m[2][j]));
  };
  return isotropic(Sym3<T>{strain(0, 0), strain(1, 1), strain(2, 2), strain(1, 2), strain(2, 0), strain(0, 1)},
                   lambda, mu);
}

template <class T>
GFEM_ALWAYS_INLINE Sym3<T> operator+(const Sym3<T>& a, const Sym3<T>& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.yz + b.yz, a.zx + b.zx, a.xy + b.xy};
}
template <class T>
GFEM_ALWAYS_INLINE Sym3<T> operator*(const T& s, const Sym3<T>& a) {
  return {s * a.xx, s * a.yy, s * a.zz, s * a.yz, s * a.zx, s * a.xy};
}

// Minus the internal forces: -V (sigma grad N_a) = (-V sigma) grad N_a, as
// Eigen evaluates a scalar times a product (the scalar into the matrix),
// in the order of its 3 x 3 times 3 product (rows 0 and 1 paired, row 2 alone).
template <class T>
GFEM_ALWAYS_INLINE void corner_loads(const Sym3<T>& s, const T& volume, const Vec3Of<T> (&g)[4], Vec3Of<T> (&load)[4]) {
  const Sym3<T> m = (-volume) * s;
  for (int a = 0; a < 4; ++a)
    load[a] = {(m.xx * g[a].x + m.xy * g[a].y) + m.zx * g[a].z, (m.xy * g[a].x + m.yy * g[a].y) + m.yz * g[a].z,
               m.zx * g[a].x + (m.yz * g[a].y + m.zz * g[a].z)};
}

}  // namespace gfem::tet
