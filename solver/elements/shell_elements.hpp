#pragma once
// Four-node shell quads (Belytschko-Lin-Tsay, docs/shells.md): four nodes of
// the NodeStore, a thickness, a material and the per-element state of the
// rate-form constitutive update.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gfem {

inline constexpr double kShellShearFactor = 5.0 / 6.0;  // transverse shear correction
// Drilling modulus gamma of the one-point Hughes-Brezzi term, as a fraction
// of G: U = 1/2 gamma t A (mean theta_z - omega)^2. Without it a warped mesh
// is tens of times too flexible (docs/shells.md, "Drilling stiffness"); 0.1
// is inside the plateau where the twisted beam hardly depends on it (from
// 0.04 G to 4 G its tip stays within 0.8 % of the published values) and keeps
// the drilling frequencies well below the translational ones.
inline constexpr double kShellDrillingModulus = 0.1;

// Layout of ShellState::resultant: generalised stresses in the element's
// corotational local frame (e1, e2 in the plane, e3 the normal), conjugate to
// the generalised strains of the same index (shell_quad.hpp).
enum ShellResultant : std::size_t {
  kShellMembrane = 0,            // 3: Nxx, Nyy, Nxy            N/m
  kShellBending = 3,             // 3: Mxx, Myy, Mxy            N m/m
  kShellShear = 6,               // 2: Qx, Qy                   N/m
  kShellMembraneHourglass = 8,   // 2: local x, y               N
  kShellBendingHourglass = 10,   // 2: conjugate to (theta_y, -theta_x) hourglass   N m
  kShellShearHourglass = 12,     // 2: conjugate to the xi, eta shear gradients     N
  kShellDrilling = 14,           // 1: conjugate to mean theta_z - omega (in-plane rotation)   N m
  kShellResultantCount = 15,
};

struct ShellState {
  // stress(n) = stress(n-1) + dt * rate, see ShellResultant for the layout.
  std::array<double, kShellResultantCount> resultant{};
};

struct ShellElements {
  std::vector<std::array<std::uint32_t, 4>> nodes;  // NodeStore indices, counter-clockwise seen from +normal
  std::vector<double> thickness;                     // m
  std::vector<std::uint16_t> material;               // index into std::vector<Material>
  std::vector<ShellState> state;                     // one per element
  std::vector<double> pressure;  // Pa, a follower load along each element's +e3 normal; empty: none
  // beta of the stiffness-proportional damping C = alpha M + beta K, the
  // same for every element ([run] stiffness_damping, s): the kernel adds
  // beta times the resultant rates to the forces, never to the state.
  double stiffness_damping_s = 0.0;

  std::size_t size() const { return nodes.size(); }

  // Appends an unstressed element and returns its index.
  std::size_t add(const std::array<std::uint32_t, 4>& corner_nodes, double thickness_m, std::uint16_t material_id) {
    nodes.push_back(corner_nodes);
    thickness.push_back(thickness_m);
    material.push_back(material_id);
    state.emplace_back();
    return nodes.size() - 1;
  }
};

}  // namespace gfem
