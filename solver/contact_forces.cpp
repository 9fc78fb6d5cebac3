#include "solver/contact_forces.hpp"

#include "solver/contact_response.hpp"

#include <algorithm>
#include <cmath>

namespace gfem {

namespace {

// A pair in range but apart: its history and record are cleared, written
// only if they are not clear already (most pairs of a Verlet list).
void separate(PairList& pairs, std::size_t p) {
  if (!pairs.engaged[p]) return;
  pairs.history[p] = TangentialHistory{};
  pairs.record[p] = ForceRecord{};
  pairs.engaged[p] = 0;
}

}  // namespace

ContactTally compute_sphere_contacts(const Model& model, PairList& pairs, double dt,
                                     std::size_t begin, std::size_t end) {
  const auto& s = model.spheres;
  const auto& n = model.nodes;
  ContactTally tally;
  for (std::size_t p = begin; p < end; ++p) {
    const std::uint32_t i = pairs.first[p], j = pairs.second[p];
    const std::uint32_t ni = s.node[i], nj = s.node[j];
    const Vec3 d = n.position[nj] - n.position[ni];
    const double ri = s.radius[i], rj = s.radius[j];
    const double distance_sq = d.squaredNorm(), reach = ri + rj;
    // Apart (the square root only for pairs that may touch), or coincident.
    const double distance = distance_sq < reach * reach ? std::sqrt(distance_sq) : reach;
    const double overlap = reach - distance;
    if (overlap <= 0.0 || distance == 0.0) {
      separate(pairs, p);
      if (distance == 0.0) ++tally.excessive_overlaps;  // coincident centres: no normal exists
      continue;
    }
    ContactKinematics k;
    k.normal = d / distance;
    k.overlap = overlap;
    k.lever_first = ri - 0.5 * overlap;
    k.lever_second = rj - 0.5 * overlap;
    k.relative_velocity = n.velocity[ni] + n.angular_velocity[ni].cross(k.lever_first * k.normal) -
                          n.velocity[nj] - n.angular_velocity[nj].cross(-k.lever_second * k.normal);
    k.twist_rate = 0.5 * (n.angular_velocity[ni] + n.angular_velocity[nj]).dot(k.normal);
    k.r_eff = ri * rj / (ri + rj);
    k.m_eff = n.mass[ni] * n.mass[nj] / (n.mass[ni] + n.mass[nj]);
    k.r1 = ri;
    k.r2 = rj;
    respond(model.interactions.get(s.material[i], s.material[j]), k, dt, pairs.history[p],
            pairs.record[p]);
    pairs.engaged[p] = 1;
    ++tally.touching;
    if (overlap > 0.5 * std::min(ri, rj)) ++tally.excessive_overlaps;
  }
  return tally;
}

ContactTally compute_plane_contacts(const Model& model, PairList& pairs, double dt,
                                    std::size_t begin, std::size_t end) {
  const auto& s = model.spheres;
  const auto& n = model.nodes;
  ContactTally tally;
  for (std::size_t p = begin; p < end; ++p) {
    const std::uint32_t i = pairs.first[p];
    const Plane& plane = model.planes[pairs.second[p]];
    const std::uint32_t ni = s.node[i];
    const double ri = s.radius[i];
    const double overlap = ri - plane.signed_distance(n.position[ni]);
    if (overlap <= 0.0) {
      separate(pairs, p);
      continue;
    }
    ContactKinematics k;
    k.normal = -plane.normal;
    k.overlap = overlap;
    k.lever_first = ri - 0.5 * overlap;
    k.lever_second = 0.0;
    k.relative_velocity = n.velocity[ni] + n.angular_velocity[ni].cross(k.lever_first * k.normal);
    k.twist_rate = 0.5 * n.angular_velocity[ni].dot(k.normal);  // mean with the wall at rest
    k.r_eff = ri;
    k.m_eff = n.mass[ni];
    k.r1 = ri;
    k.r2 = 0.0;
    respond(model.interactions.get(s.material[i], plane.material), k, dt, pairs.history[p],
            pairs.record[p]);
    pairs.engaged[p] = 1;
    ++tally.touching;
    if (overlap > 0.5 * ri) ++tally.excessive_overlaps;
  }
  return tally;
}

}  // namespace gfem
