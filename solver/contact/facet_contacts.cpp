#include "solver/contact/facet_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/contact/contact_response.hpp"
#include "solver/contact/facet_geometry.hpp"
#include "solver/core/csr.hpp"
#include "solver/core/merge_by_key.hpp"

namespace gfem {

void carry_facet_history(const FacetContactList& previous, FacetContactList& fresh) {
  const auto carry = [&](std::size_t f, const TangentialHistory& history, const Vec3& rolling, const FeatureId& feature,
                         const Vec3& point) {
    fresh.pairs.history[f] = history;
    fresh.pairs.rolling[f] = rolling;
    fresh.feature[f] = feature;
    fresh.point[f] = point;
    fresh.weight[f] = {};
  };
  merge_by_key(
      previous.pairs.key, fresh.pairs.key,
      [&](std::size_t p, std::size_t f) {
        carry(f, previous.pairs.history[p], previous.pairs.rolling[p], previous.feature[p], previous.point[p]);
      },
      [&](std::size_t f) { carry(f, TangentialHistory{}, Vec3::Zero(), FeatureId{}, Vec3::Zero()); });
}

namespace {

// Scratch of one kernel call, reused from sphere to sphere.
struct SphereScratch {
  std::vector<FacetCandidate> candidates;
  std::vector<std::uint32_t> selected;
  std::vector<FeatureId> previous_feature, current_feature;
  std::vector<Vec3> previous_point, current_point;
  std::vector<TangentialHistory> previous_history;
  std::vector<Vec3> previous_rolling;  // the epsd springs, handed over with the history
  std::vector<int> continues;
};

FacetCandidate candidate_of(const Model& model, std::uint32_t facet, const Vec3& centre, double radius_m) {
  const auto& corners = model.facets.nodes[facet];
  const auto& x = model.nodes.position;
  FacetCandidate c;
  c.nodes = corners;
  // Out of reach of the corners' box, out of reach of the facet (its points
  // lie in the corners' convex hull): most candidates of a Verlet list are,
  // and the exact closest point (edges, then Newton on the bilinear patch)
  // was most of the time of a run with shell walls.
  const double reach = radius_m + model.facets.half_thickness[facet];
  Vec3 lower = x[corners[0]], upper = x[corners[0]];
  for (std::size_t k = 1; k < model.facets.corner_count(facet); ++k) {
    lower = lower.cwiseMin(x[corners[k]]);
    upper = upper.cwiseMax(x[corners[k]]);
  }
  if ((lower - centre).cwiseMax(centre - upper).cwiseMax(Vec3::Zero()).squaredNorm() >= reach * reach) {
    c.distance = std::numeric_limits<double>::infinity();
    return c;
  }
  c.closest = model.facets.is_triangle(facet)
                  ? closest_point_on_triangle(centre, x[corners[0]], x[corners[1]], x[corners[2]])
                  : closest_point_on_quad(centre, {x[corners[0]], x[corners[1]], x[corners[2]], x[corners[3]]});
  // Measured to the contact surface, half a thickness off the mid-surface,
  // so that the selection's "closer than the radius" means touching.
  c.distance = (c.closest.point - centre).norm() - model.facets.half_thickness[facet];
  return c;
}

// m*: the sphere against the mass the facet has at the contact point, the
// inverse of sum w_k^2 / m_k over its corners (infinite where a corner is fixed
// in translation and carries weight).
double effective_mass(const Model& model, const FacetCandidate& c, double sphere_mass) {
  double inverse_wall_mass = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    if (c.nodes[k] == kNoNode || c.closest.weight[k] == 0.0) continue;
    if ((model.nodes.fixed[c.nodes[k]] & 0x7u) == 0x7u) return sphere_mass;
    inverse_wall_mass += c.closest.weight[k] * c.closest.weight[k] / model.nodes.mass[c.nodes[k]];
  }
  return inverse_wall_mass > 0.0 ? sphere_mass / (1.0 + sphere_mass * inverse_wall_mass) : sphere_mass;
}

// A contact past its limit: counted, and kept if it is the range's first
// (spheres go in ascending order, a sphere's contacts in selection order).
void note_failure(ContactTally& tally, const FailureRecord& failure) {
  ++tally.excessive_overlaps;
  keep_first(tally.first_failure, failure);
}

}  // namespace

ContactTally compute_facet_contacts(const Model& model, FacetContactList& list, double dt,
                                    std::size_t sphere_begin, std::size_t sphere_end) {
  const auto& s = model.spheres;
  const auto& n = model.nodes;
  auto& pairs = list.pairs;
  ContactTally tally;
  SphereScratch w;
  for (std::size_t rank = sphere_begin; rank < sphere_end; ++rank) {
    const std::size_t a = list.sphere_start[rank], b = list.sphere_start[rank + 1];
    if (a == b) continue;
    const std::size_t i = pairs.first[a];
    const std::uint32_t node = s.node[i];
    const Vec3& centre = n.position[node];
    const double r = s.radius[i];

    w.candidates.clear();
    for (std::size_t p = a; p < b; ++p) w.candidates.push_back(candidate_of(model, pairs.second[p], centre, r));
    select_facet_contacts(w.candidates, r, w.selected);

    w.previous_feature.clear();
    w.previous_point.clear();
    w.previous_history.clear();
    w.previous_rolling.clear();
    for (std::size_t p = a; p < b; ++p) {
      if (pairs.history[p].normal.isZero()) continue;
      w.previous_feature.push_back(list.feature[p]);
      w.previous_point.push_back(list.point[p]);
      w.previous_history.push_back(pairs.history[p]);
      w.previous_rolling.push_back(pairs.rolling[p]);
    }
    w.current_feature.clear();
    w.current_point.clear();
    for (const std::uint32_t k : w.selected) {
      w.current_feature.push_back(feature_of(w.candidates[k]));
      w.current_point.push_back(w.candidates[k].closest.point);
    }
    match_facet_history(w.previous_feature, w.previous_point, w.current_feature, w.current_point, w.continues);

    for (std::size_t p = a; p < b; ++p) {
      pairs.history[p] = TangentialHistory{};
      pairs.rolling[p] = Vec3::Zero();
      pairs.record[p] = ForceRecord{};
      list.weight[p] = {};
    }
    for (std::size_t c = 0; c < w.selected.size(); ++c) {
      const FacetCandidate& cand = w.candidates[w.selected[c]];
      const std::size_t p = a + w.selected[c];
      const std::uint32_t facet = pairs.second[p];
      const Vec3 to_wall = cand.closest.point - centre;
      const double centre_distance = to_wall.norm();
      if (centre_distance == 0.0) {  // the centre on the mid-surface: no normal exists
        note_failure(tally, {FailureKind::facet_centre_on_wall, i, static_cast<std::uint32_t>(i), facet, centre,
                             cand.closest.point, r - cand.distance, 0.5 * r});
        continue;
      }
      TangentialHistory& history = pairs.history[p];
      if (w.continues[c] >= 0) {
        history = w.previous_history[static_cast<std::size_t>(w.continues[c])];
        pairs.rolling[p] = w.previous_rolling[static_cast<std::size_t>(w.continues[c])];
      }
      list.feature[p] = w.current_feature[c];
      list.point[p] = cand.closest.point;
      list.weight[p] = cand.closest.weight;

      // The wall's mid-surface point moves with its corners' velocities and
      // spins with their rotations (shell nodes; a solid's and a rigid
      // wall's are fixed at zero), both interpolated by the weights.
      Vec3 wall_velocity = Vec3::Zero(), wall_spin = Vec3::Zero();
      for (std::size_t k = 0; k < 4; ++k)
        if (cand.nodes[k] != kNoNode) {
          wall_velocity += cand.closest.weight[k] * n.velocity[cand.nodes[k]];
          wall_spin += cand.closest.weight[k] * n.angular_velocity[cand.nodes[k]];
        }
      ContactKinematics k;
      k.normal = to_wall / centre_distance;
      k.overlap = r - cand.distance;
      k.lever_first = r - 0.5 * k.overlap;
      // The contact point (mid-overlap) lies off the wall's mid-surface by
      // the rest of the centre distance, half a thickness less half the
      // overlap: the lever of the wall's moment about its mid-surface, so
      // that the pair's moments balance exactly about any point.
      k.lever_second = centre_distance - k.lever_first;
      k.relative_velocity = n.velocity[node] + n.angular_velocity[node].cross(k.lever_first * k.normal) -
                            wall_velocity - wall_spin.cross(-k.lever_second * k.normal);
      k.twist_rate = 0.5 * n.angular_velocity[node].dot(k.normal);  // shell nodes' spin is not the surface's
      k.r_eff = r;
      k.m_eff = effective_mass(model, cand, n.mass[node]);
      k.r1 = r;
      k.r2 = 0.0;
      const ContactLaw& law = model.interactions.get(s.material[i], model.facets.material[facet]);
      if (law.rolling.model != RollingModel::none) {
        // Relative to the wall's mid-surface spin; the wall taken as infinitely heavy.
        k.relative_spin = n.angular_velocity[node] - wall_spin;
        k.spin_inertia = n.rotary_inertia[node];
        k.rolling_inertia = n.rotary_inertia[node] + n.mass[node] * r * r;
      }
      respond_rolling(law, k, dt, history, pairs.rolling[p], pairs.record[p]);
      ++tally.touching;
      if (k.overlap > 0.5 * r)
        note_failure(tally, {FailureKind::facet_overlap, i, static_cast<std::uint32_t>(i), facet, centre,
                             cand.closest.point, k.overlap, 0.5 * r});
    }
  }
  return tally;
}

void build_facet_incidence(FacetIncidence& incidence, const FacetContactList& list, const Model& model) {
  const auto& pairs = list.pairs;
  build_csr(incidence.start, incidence.entry, model.nodes.size(), [&](auto&& emit) {
    for (std::uint32_t p = 0; p < pairs.size(); ++p) {
      emit(model.spheres.node[pairs.first[p]], p * 8u);
      const auto& corners = model.facets.nodes[pairs.second[p]];
      for (std::uint32_t k = 0; k < 4; ++k)
        if (corners[k] != kNoNode) emit(corners[k], p * 8u + 1u + k);
    }
  });
}

void add_facet_records(const FacetIncidence& incidence, const FacetContactList& list, std::size_t node,
                       Vec3& force, Vec3& torque) {
  for (std::uint32_t e = incidence.start[node]; e < incidence.start[node + 1]; ++e) {
    const std::uint32_t slot = incidence.entry[e] >> 3, role = incidence.entry[e] & 7u;
    const ForceRecord& r = list.pairs.record[slot];
    if (!r.touching) continue;
    if (role == 0) {
      force += r.force;
      torque += r.torque_first;
    } else {
      // The corner's share of the force and of its moment about the
      // mid-surface (the shell's rotations; solids' and rigid walls' are fixed).
      force -= list.weight[slot][role - 1] * r.force;
      torque += list.weight[slot][role - 1] * r.torque_second;
    }
  }
}

}  // namespace gfem
