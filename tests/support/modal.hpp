#pragma once
// Models for the modal analysis's tests: the test meshes (shell.hpp,
// tet.hpp) as a Model, and the closed forms the tests compare with.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "solver/model.hpp"
#include "shell.hpp"
#include "tet.hpp"

namespace gfem::test {

inline Model model_of(const ShellMesh& mesh) {
  Model model;
  model.nodes = mesh.nodes;
  model.elements = mesh.elements;
  model.materials = mesh.materials;
  return model;
}

inline Model model_of(const TetMesh& mesh) {
  Model model;
  model.nodes = mesh.nodes;
  solid_elements(model) = mesh.tets;
  model.materials = mesh.materials;
  return model;
}

// omega_mn = pi^2 (m^2 / a^2 + n^2 / b^2) sqrt(D / (rho t)) of a simply
// supported Kirchhoff plate a x b, the lowest `count`, ascending (rad/s).
inline std::vector<double> simply_supported_plate_omegas(double a, double b, double t, const Material& material,
                                                         std::size_t count) {
  const double root = std::sqrt(plate_rigidity(material, t) / (material.density * t));
  std::vector<double> omega;
  for (int m = 1; m <= 8; ++m)
    for (int n = 1; n <= 8; ++n)
      omega.push_back(std::numbers::pi * std::numbers::pi * (m * m / (a * a) + n * n / (b * b)) * root);
  std::sort(omega.begin(), omega.end());
  omega.resize(count);
  return omega;
}

}  // namespace gfem::test
