#pragma once
// Stress of the one-node sphere element (Wang et al. 2006, section 2.5), from
// the contact force records of one step: the Love-Weber mean stress over the
// sphere's volume and the paper's eq. 22 mean stress on the three coordinate
// cross-sections through its centre. docs/particle_stress.md derives both and
// their sign conventions (tension positive, as for the shells).
#include <cstddef>
#include <span>
#include <vector>

#include "solver/contact/contact_state.hpp"
#include "solver/model.hpp"
#include "solver/vec3.hpp"

namespace gfem {

struct ParticleStress {
  // Pa. (i, j) = (1/V) sum_c b_i f_j with V = 4/3 pi r^3, b the branch vector
  // from the centre to the contact point and f the force on this sphere.
  // Symmetric when the contact forces' moments about the centre balance.
  Mat3 love_weber = Mat3::Zero();
  // Pa. (i, j) = (1/(2A)) (sum over the first half f_j - sum over the second
  // half f_j), A = pi r^2, on the section normal to x_i: the first half holds
  // the contacts with b_i > 0, the second those with b_i < 0. Not symmetric
  // in general and not a tensor (it does not rotate as one).
  Mat3 cross_section = Mat3::Zero();
};

// A contact with |b_i| <= kOnSectionFraction * r lies on section i: half of
// its force is counted on each half, so it adds nothing to row i. The band
// keeps round-off in b_i (a neighbour level with the centre) from choosing a
// half at random.
inline constexpr double kOnSectionFraction = 1e-9;

// Stresses of spheres [sphere_begin, sphere_end) into stress[i] (sized to the
// sphere count by the caller). The records must be those computed at
// `node_position` (the synchronised positions of the step they belong to,
// central_difference.hpp); the branch vectors are recomputed from it, of
// length r - overlap/2 along the contact normal (r - overlap/2 from the centre
// towards the facet's stored contact point for facets). Each sphere sums its
// touching records in a fixed order, its sphere pairs by key, then its planes,
// then its facets, along the incidence maps of `contacts`, so the bits do not
// depend on how the range is split.
// stress[k] is sphere sphere_begin + k's (stress.size() >= sphere_end - sphere_begin).
void compute_particle_stress(const Model& model, const ContactState& contacts, const std::vector<Vec3>& node_position,
                             std::size_t sphere_begin, std::size_t sphere_end, std::span<ParticleStress> stress);

}  // namespace gfem
