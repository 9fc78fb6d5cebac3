#pragma once
// The nodes of deformable bodies that touch other bodies' surfaces (node-to-
// surface penalty contact, docs/solids.md "Contact between bodies"): every
// boundary node of each tetrahedral mesh and, in a model with solids, every
// shell node (the second pass of solid-shell contact), with its body,
// material, penalty stiffness and offset of its contact surface. Set up once with the meshes; the detection lists their
// candidate facets and planes (solver/detection/node_detection.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/elements/shell_elements.hpp"
#include "solver/elements/tet/tet_elements.hpp"
#include "solver/facets.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"

namespace gfem {

struct Model;

// The default of the penalty factor f of lambda = f (2 / dt_e)^2 (below).
inline constexpr double kDefaultContactPenaltyFactor = 0.1;
// The largest f a scenario may give: the two-bar impact (tests/
// test_solid_contact.cpp) is right to 1.5 % in momentum up to f = 0.3 and
// gains energy at f = 0.5 (the target left at 1.33 v0): contacts that open
// and close at the elements' own frequencies pump energy in.
inline constexpr double kLargestContactPenaltyFactor = 0.3;

struct ContactNodes {
  // Sorted by the nodes' global ids, so that the lists laid out in this
  // order are sorted by key (node id, target).
  std::vector<std::uint32_t> node;      // NodeStore index
  // The body (solid mesh) it belongs to, whose own facets carry the same
  // index; kNoBody for a shell node, which so touches every solid's faces
  // and no shell's or rigid wall's facet (kNoBody too: shell-shell contact
  // is not node-to-surface).
  std::vector<std::uint32_t> body;
  std::vector<std::uint16_t> material;  // of the body
  // 1/s^2: lambda = f (2 / dt_e)^2, dt_e the smallest stable step of the
  // tetrahedra at the node. A contact's penalty is k = m* lambda (N/m), m*
  // the node against the target's mass at the contact point, so that the
  // contact's own frequency is sqrt(lambda) whatever the masses: f times
  // the highest eigenvalue the node's elements may have.
  std::vector<double> penalty_eigenvalue;
  // m: the node's contact surface lies this far off it on the side of the
  // surface it touches: 0 for a solid's node, half the thickness for a
  // shell's mid-surface node (the lever of its tangential force's moment).
  std::vector<double> half_thickness;

  std::size_t size() const { return node.size(); }
  bool empty() const { return node.empty(); }
};

// Adds the corners of the facets [first_facet, first_facet + facet_count)
// (one solid's boundary triangles) as contact nodes of `body`, each with
// f (2 / dt_e)^2 from the stable steps (tet_element_stable_step, on the
// positions now) of the tetrahedra [first_tet, first_tet + tet_count) at it.
// Why this and not f E A / h: a Freudenthal box's corner nodes hold one
// tetrahedron and a sixth of a middle node's mass, so a stiffness from the
// area and depth alone would put their contact frequency far above the
// mesh's; tied to the node's elements' frequency and to m* it never does
// (the idea of LS-DYNA's soft-constraint penalty k = s m / dt^2, with the
// element's step instead of the run's so that k does not follow dt).
void add_contact_nodes(ContactNodes& contact_nodes, const Facets& facets, std::size_t first_facet,
                       std::size_t facet_count, const TetElements& tets, std::size_t first_tet, std::size_t tet_count,
                       std::uint32_t body, std::uint16_t material, const std::vector<Material>& materials,
                       double penalty_factor, const NodeStore& nodes);

// Adds every node of the shell elements as a contact node (body kNoBody),
// each with f (2 / dt_e)^2 from the smallest stable step of its shell
// elements (shell_element_stable_step, the same rule as a solid node's) and
// half the largest thickness among them. Called once all meshes are read,
// and only for a model with solids: shell nodes touch solids' faces only.
void add_shell_contact_nodes(ContactNodes& contact_nodes, const ShellElements& shells,
                             const std::vector<Material>& materials, double penalty_factor, const NodeStore& nodes);

// A shell's node (the second pass of solid-shell contact), not a solid's.
inline bool is_shell_contact_node(const ContactNodes& c, std::size_t rank) { return c.body[rank] == kNoBody; }

// Whether the contact node `rank` may touch facet f: another body's (or a
// shell's, a rigid wall's). Self-contact is out of scope.
inline bool may_touch(const ContactNodes& c, std::size_t rank, const Facets& facets, std::size_t f) {
  return facets.body[f] != c.body[rank];
}

// The largest eigenvalue a contact spring adds to the mesh's (1/s^2): a
// contact of node i has k (1/m_i + sum_k w_k^2 / m_k) = k / m* = lambda_i;
// by Weyl's inequality the stiffness of the mesh plus the contacts has its
// largest eigenvalue below the mesh's plus max_i lambda_i (a node with
// contacts on several bodies counts each; this is the bound for one). 0
// without contact nodes.
double contact_penalty_eigenvalue(const ContactNodes& c);

// The Verlet skin a run without spheres takes by default (m): a tenth of
// the shortest edge of the solids' boundary triangles, so that the lists
// last some steps and a node moves far less than an element within them;
// 0 without contact nodes.
double default_node_contact_skin(const Model& model);

}  // namespace gfem
