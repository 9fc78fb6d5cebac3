#pragma once
// Tetrahedral meshes for the tests, an element stiffness formed
// independently of the kernel, and the serial gather the tet tests share.
#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "scenarios/solid_mesh.hpp"
#include "solver/elements/tet/tet_kernel.hpp"
#include "solver/elements/tet/tet_stress.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"

namespace gfem::test {

struct TetMesh {
  NodeStore nodes;
  TetElements tets;
  std::vector<Material> materials;
  std::size_t nx = 0, ny = 0, nz = 0;  // cubes; node (i, j, k) is i + (nx + 1) (j + (ny + 1) k)
  std::uint32_t node(std::size_t i, std::size_t j, std::size_t k) const {
    return static_cast<std::uint32_t>(i + (nx + 1) * (j + (ny + 1) * k));
  }
};

inline const char* formulation_name(TetFormulation f) {
  switch (f) {
    case TetFormulation::updated_lagrangian: return "updated_lagrangian";
    case TetFormulation::almansi: return "almansi";
    case TetFormulation::linear: return "linear";
  }
  return "?";
}

// The box [0, nx h.x] x [0, ny h.y] x [0, nz h.z] in cubes of h, each split
// into the six tetrahedra around its main diagonal (freudenthal_tetrahedra
// of scenarios/solid_mesh.hpp: conforming across cubes), the nodes placed
// by place(grid point) before the elements take their reference shape, and
// the mass lumped.
inline TetMesh box_mesh(std::size_t nx, std::size_t ny, std::size_t nz, const Vec3& h, const Material& material,
                        TetFormulation how, const std::function<Vec3(const Vec3&)>& place = {}) {
  TetMesh m;
  m.nx = nx;
  m.ny = ny;
  m.nz = nz;
  m.materials = {material};
  for (std::size_t k = 0; k <= nz; ++k)
    for (std::size_t j = 0; j <= ny; ++j)
      for (std::size_t i = 0; i <= nx; ++i) {
        const Vec3 grid(h.x() * double(i), h.y() * double(j), h.z() * double(k));
        m.nodes.add(place ? place(grid) : grid, 0.0, 0.0);
      }
  for (std::array<std::uint32_t, 4> corner : freudenthal_tetrahedra(nx, ny, nz)) {
    std::array<Vec3, 4> x;
    for (int a = 0; a < 4; ++a) x[a] = m.nodes.position[corner[a]];
    if (tet_shape(x).volume < 0.0) std::swap(corner[2], corner[3]);
    m.tets.add(corner, 0, how, m.nodes);
  }
  add_tet_lumped_mass(m.tets, m.materials, m.nodes);
  return m;
}

// Sums corner loads into nodes.force (serial gather; torques untouched).
inline void gather(const TetElements& tets, const TetCornerLoads& loads, NodeStore& nodes) {
  for (Vec3& f : nodes.force) f.setZero();
  for (std::size_t e = 0; e < tets.size(); ++e)
    for (int a = 0; a < 4; ++a) nodes.force[tets.nodes[e][a]] += loads.force[e][a];
}

// The 12 x 12 stiffness V B^T C B of one element (DOFs: corner a, axis d at
// 3 a + d), formed here from the inverse Jacobian, not by the kernel.
inline Eigen::Matrix<double, 12, 12> element_stiffness(const std::array<Vec3, 4>& x, const Material& material) {
  Mat3 jacobian;  // columns x_b - x_0
  for (int b = 1; b < 4; ++b) jacobian.col(b - 1) = x[b] - x[0];
  const Mat3 inverse = jacobian.inverse();  // row b - 1: grad N_b
  std::array<Vec3, 4> g;
  g[0] = -(inverse.row(0) + inverse.row(1) + inverse.row(2)).transpose();
  for (int b = 1; b < 4; ++b) g[b] = inverse.row(b - 1).transpose();
  Eigen::Matrix<double, 6, 12> b = Eigen::Matrix<double, 6, 12>::Zero();  // xx yy zz, 2yz 2zx 2xy
  for (int a = 0; a < 4; ++a) {
    for (int d = 0; d < 3; ++d) b(d, 3 * a + d) = g[a][d];
    b(3, 3 * a + 1) = g[a].z(), b(3, 3 * a + 2) = g[a].y();
    b(4, 3 * a + 2) = g[a].x(), b(4, 3 * a + 0) = g[a].z();
    b(5, 3 * a + 0) = g[a].y(), b(5, 3 * a + 1) = g[a].x();
  }
  const double nu = material.poisson, e = material.young;
  const double lambda = e * nu / ((1 + nu) * (1 - 2 * nu)), mu = e / (2 * (1 + nu));
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  for (int p = 0; p < 3; ++p) {
    for (int q = 0; q < 3; ++q) c(p, q) = lambda;
    c(p, p) += 2 * mu;
    c(p + 3, p + 3) = mu;
  }
  const double volume = jacobian.determinant() / 6.0;
  return volume * b.transpose() * c * b;
}

// A tetrahedral mesh as an ASCII VTK XML unstructured grid (.vtu), each
// coordinate with 17 digits (read back to the same bits), VTK_TETRA cells
// (type 10) unless cell_types says otherwise per cell.
inline void write_vtu_tetrahedra(const std::filesystem::path& file, const std::vector<Vec3>& points,
                                 const std::vector<std::array<std::uint32_t, 4>>& tets,
                                 const std::vector<int>& cell_types = {}) {
  std::ofstream out(file);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<UnstructuredGrid>\n"
      << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", points.size(), tets.size())
      << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& x : points) out << fmt::format("{:.17g} {:.17g} {:.17g}\n", x.x(), x.y(), x.z());
  out << "</DataArray></Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& t : tets) out << fmt::format("{} {} {} {}\n", t[0], t[1], t[2], t[3]);
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < tets.size(); ++c) out << 4 * (c + 1) << "\n";
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < tets.size(); ++c) out << (c < cell_types.size() ? cell_types[c] : 10) << "\n";
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

// The same mesh as a legacy ASCII VTK unstructured grid (.vtk).
inline void write_vtk_tetrahedra(const std::filesystem::path& file, const std::vector<Vec3>& points,
                                 const std::vector<std::array<std::uint32_t, 4>>& tets) {
  std::ofstream out(file);
  out << "# vtk DataFile Version 3.0\ntetrahedra\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      << fmt::format("POINTS {} double\n", points.size());
  for (const Vec3& x : points) out << fmt::format("{:.17g} {:.17g} {:.17g}\n", x.x(), x.y(), x.z());
  out << fmt::format("CELLS {} {}\n", tets.size(), 5 * tets.size());
  for (const auto& t : tets) out << fmt::format("4 {} {} {} {}\n", t[0], t[1], t[2], t[3]);
  out << fmt::format("CELL_TYPES {}\n", tets.size());
  for (std::size_t c = 0; c < tets.size(); ++c) out << "10\n";
}

// The same mesh as a Gmsh ASCII .msh file (format 2.2): node tags from 1,
// element tags from 1, type 4 (4-node tetrahedron) unless element_types says
// otherwise (only types with 4 nodes can be written this way).
inline void write_msh_tetrahedra(const std::filesystem::path& file, const std::vector<Vec3>& points,
                                 const std::vector<std::array<std::uint32_t, 4>>& tets,
                                 const std::vector<int>& element_types = {}) {
  std::ofstream out(file);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << points.size() << "\n";
  for (std::size_t p = 0; p < points.size(); ++p)
    out << fmt::format("{} {:.17g} {:.17g} {:.17g}\n", p + 1, points[p].x(), points[p].y(), points[p].z());
  out << "$EndNodes\n$Elements\n" << tets.size() << "\n";
  for (std::size_t e = 0; e < tets.size(); ++e)
    out << fmt::format("{} {} 2 1 1 {} {} {} {}\n", e + 1, e < element_types.size() ? element_types[e] : 4,
                       tets[e][0] + 1, tets[e][1] + 1, tets[e][2] + 1, tets[e][3] + 1);
  out << "$EndElements\n";
}

// The assembled stiffness of the elements on their reference shape, dense
// (small meshes only), DOF 3 v + d for node v and axis d.
inline Eigen::MatrixXd assembled_stiffness(const TetElements& tets, const std::vector<Material>& materials,
                                           std::size_t node_count) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3 * node_count, 3 * node_count);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const Eigen::Matrix<double, 12, 12> ke = element_stiffness(tets.reference[e].position, materials[tets.material[e]]);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        k.block<3, 3>(3 * tets.nodes[e][a], 3 * tets.nodes[e][b]) += ke.block<3, 3>(3 * a, 3 * b);
  }
  return k;
}

// The translational DOFs 3 v + d that are not fixed (bit d of nodes.fixed).
inline std::vector<Eigen::Index> free_dofs(const NodeStore& nodes) {
  std::vector<Eigen::Index> free;
  for (std::size_t v = 0; v < nodes.size(); ++v)
    for (int d = 0; d < 3; ++d)
      if (((nodes.fixed[v] >> d) & 1) == 0) free.push_back(static_cast<Eigen::Index>(3 * v + d));
  return free;
}

// The highest eigenvalue of M^-1 K (1/s2) over the free DOFs, M the lumped
// masses: omega_max^2 of the discrete system, from the symmetric
// M^-1/2 K M^-1/2.
inline double highest_eigenvalue(const Eigen::MatrixXd& k, const NodeStore& nodes) {
  const std::vector<Eigen::Index> free = free_dofs(nodes);
  const auto n = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      a(i, j) = k(free[i], free[j]) / std::sqrt(nodes.mass[free[i] / 3] * nodes.mass[free[j] / 3]);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(a, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff();
}

}  // namespace gfem::test
