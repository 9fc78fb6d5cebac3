#include "solver/contact/node_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/contact/contact_response.hpp"
#include "solver/contact/facet_geometry.hpp"
#include "solver/contact/restitution.hpp"
#include "solver/core/csr.hpp"
#include "solver/core/merge_by_key.hpp"

namespace gfem {

void carry_node_contact_history(const NodeContactList& previous, NodeContactList& fresh) {
  carry_history(previous.pairs, fresh.pairs);
  std::fill(fresh.weight.begin(), fresh.weight.end(), std::array<double, 4>{});
}

namespace {

// One candidate of a node: where the node is against the target's surface.
struct NodeTarget {
  bool penetrated = false;   // behind the surface, over it, not deeper than the depth limit
  bool over = false;         // the node's offset from the closest point is along the normal (see kOverTolerance)
  double longest_edge = std::numeric_limits<double>::infinity();  // m, of a facet: its depth limit
  double gap = 0.0;          // m, signed: < 0 behind the contact surface
  Vec3 normal = Vec3::Zero();  // unit, from the surface towards the node's side
  FacetPoint closest;        // on the facet (weights); a plane: the node's foot
  std::uint32_t group = 0;   // at most one contact per node and group (target body, or the plane)
  Vec3 velocity = Vec3::Zero();  // m/s, of the surface at the closest point (v(n-1/2))
};

// A node is "over" a facet when its offset from the closest point is along
// the facet's normal, to this fraction of the facet's longest edge: on a
// face, or over an edge or corner to within the margin. Aligned meshes put
// nodes exactly over edges and corners, and a constant-strain mesh moves
// them sideways by a little (1e-8 of the edge in the bar test, nu = 0): a
// node must not drop its contact for that.
constexpr double kOverTolerance = 0.05;

NodeTarget plane_target(const Model& model, std::uint32_t plane, const Vec3& x) {
  const Plane& p = model.planes[plane];
  NodeTarget t;
  t.gap = p.signed_distance(x);
  t.normal = p.normal;
  t.closest.point = x - t.gap * p.normal;
  if (p.moving) t.velocity = p.velocity_at(t.closest.point);  // a moving wall's, at the node's foot
  t.penetrated = t.gap < 0.0;
  t.over = true;
  t.group = kPlaneTarget | plane;
  return t;
}

// Facets: a solid's boundary triangle is one-sided (its outward normal); a
// shell's or rigid wall's facet is two-sided, its contact surface half a
// thickness off the mid-surface on the node's side. Deeper than the facet's
// longest edge a node is not taken as behind it: it is behind the far side
// of a body, or through it. A shell node's own contact surface lies
// node_half_thickness off it towards the facet (its mid-surface to its face).
NodeTarget facet_target(const Model& model, std::uint32_t f, const Vec3& x, double node_half_thickness) {
  const auto& corners = model.facets.nodes[f];
  const auto& pos = model.nodes.position;
  NodeTarget t;
  t.group = model.facets.body[f];
  const bool triangle = model.facets.is_triangle(f);
  const Vec3 &a = pos[corners[0]], &b = pos[corners[1]], &c = pos[corners[2]];
  Vec3 normal;
  double longest = std::max({(b - a).norm(), (c - b).norm()});
  if (triangle) {
    normal = (b - a).cross(c - a);
    t.closest = closest_point_on_triangle(x, a, b, c);
    longest = std::max(longest, (a - c).norm());
  } else {
    const Vec3& d = pos[corners[3]];
    normal = (c - a).cross(d - b);
    t.closest = closest_point_on_quad(x, {a, b, c, d});
    longest = std::max({longest, (d - c).norm(), (a - d).norm()});
  }
  const double area2 = normal.norm();
  if (!(area2 > 0.0)) return t;  // degenerate: no normal
  normal /= area2;
  const Vec3 offset = x - t.closest.point;
  double along = offset.dot(normal);
  const bool one_sided = model.facets.body[f] != kNoBody;
  if (!one_sided && along < 0.0) {
    normal = -normal;
    along = -along;
  }
  t.normal = normal;
  t.gap = along - model.facets.half_thickness[f] - node_half_thickness;
  t.over = (offset - along * normal).norm() <= kOverTolerance * longest;
  t.longest_edge = longest;
  t.penetrated = t.over && t.gap < 0.0 && -t.gap < longest;
  for (std::size_t k = 0; k < model.facets.corner_count(f); ++k)
    t.velocity += t.closest.weight[k] * model.nodes.velocity[corners[k]];
  return t;
}

bool shares_node(const Model& model, std::uint32_t f, std::uint32_t g) {
  for (const std::uint32_t u : model.facets.nodes[f])
    for (const std::uint32_t v : model.facets.nodes[g])
      if (u != kNoNode && u == v) return true;
  return false;
}

// m*: the node against the target's mass at the contact point (the inverse
// of sum w_k^2 / m_k; a corner fixed in translation with weight: rigid).
double effective_mass(const Model& model, std::uint32_t target, const NodeTarget& t, double node_mass) {
  if (is_plane_target(target)) return node_mass;
  double inverse = 0.0;
  for (std::size_t k = 0; k < model.facets.corner_count(target); ++k) {
    const std::uint32_t v = model.facets.nodes[target][k];
    if (t.closest.weight[k] == 0.0) continue;
    if ((model.nodes.fixed[v] & 0x7u) == 0x7u) return node_mass;
    inverse += t.closest.weight[k] * t.closest.weight[k] / model.nodes.mass[v];
  }
  return inverse > 0.0 ? node_mass / (1.0 + node_mass * inverse) : node_mass;
}

// Scratch of one kernel call, reused from node to node.
struct NodeScratch {
  std::vector<NodeTarget> targets;
  std::vector<TangentialHistory> history;  // each slot's at entry
  std::vector<std::uint8_t> engaged;       // each slot's at entry
};

// Whether the node crossed the target's surface during the last step: it
// was in front of it a step ago, g - dt (v_node - v_surface) . n >= 0.
bool crossed_last_step(const NodeTarget& t, const Vec3& node_velocity, double dt) {
  return t.gap - dt * (node_velocity - t.velocity).dot(t.normal) >= 0.0;
}

// The slot (offset from the node's first) that is the node's contact with
// `group` this step, or -1. In order: the last step's contact while the node
// is still behind it; else a penetrated facet of the group that shares a node
// with it and faces within 60 degrees of it (the node slid on to the next
// facet, and takes the history along); else the least penetrated of the
// facets the node crossed during the last step (gap - dt v_n >= 0, v_n the
// normal relative speed); else the least penetrated (a node that starts
// behind a surface).
int choose(const Model& model, const NodeContactList& list, std::size_t a, const NodeScratch& w, std::uint32_t group,
           const Vec3& node_velocity, double dt) {
  const std::size_t n = w.targets.size();
  int previous = -1;
  for (std::size_t s = 0; s < n; ++s)
    if (w.engaged[s] && w.targets[s].group == group) {
      previous = static_cast<int>(s);
      break;
    }
  if (previous >= 0 && w.targets[static_cast<std::size_t>(previous)].penetrated) return previous;
  const auto least = [&](auto&& admit) {
    int best = -1;
    for (std::size_t s = 0; s < n; ++s) {
      const NodeTarget& t = w.targets[s];
      if (!t.penetrated || t.group != group || !admit(s)) continue;
      if (best < 0 || t.gap > w.targets[static_cast<std::size_t>(best)].gap) best = static_cast<int>(s);
    }
    return best;
  };
  if (previous >= 0) {
    const std::size_t p = static_cast<std::size_t>(previous);
    const std::uint32_t old_target = list.pairs.second[a + p];
    const int next = least([&](std::size_t s) {
      const std::uint32_t target = list.pairs.second[a + s];
      return !is_plane_target(target) && !is_plane_target(old_target) && shares_node(model, target, old_target) &&
             w.targets[s].normal.dot(w.targets[p].normal) >= 0.5;
    });
    if (next >= 0) return next;
  }
  const int crossed = least([&](std::size_t s) { return crossed_last_step(w.targets[s], node_velocity, dt); });
  if (crossed >= 0) return crossed;
  return least([&](std::size_t s) { return list.deep[a + s] == 0; });
}

// A node deeper behind a solid's face than half the face's longest edge,
// which it touched last step or crossed during it, has gone through the face
// (or is about to): no penalty within the stable step can push it back, and
// beyond the longest edge the face no longer takes it at all. The run has
// gone wrong; the failure record names the node, the face and the depth.
// Deeper nodes that neither touched nor crossed the face are behind the far
// side of a thin body, not through it.
void check_through_face(const Model& model, const NodeContactList& list, std::size_t rank, std::size_t a,
                        const NodeScratch& w, double dt, ContactTally& tally) {
  const std::uint32_t node = model.contact_nodes.node[rank];
  for (std::size_t s = 0; s < w.targets.size(); ++s) {
    const std::uint32_t target = list.pairs.second[a + s];
    const NodeTarget& t = w.targets[s];
    if (is_plane_target(target) || model.facets.body[target] == kNoBody || !t.over) continue;
    const double limit = 0.5 * t.longest_edge;
    if (!(-t.gap > limit) || !(w.engaged[s] || crossed_last_step(t, model.nodes.velocity[node], dt))) continue;
    FailureRecord f;
    f.kind = FailureKind::node_through_face;
    f.order = rank;
    f.index = node;
    f.other = target;
    f.position = model.nodes.position[node];
    f.other_position = t.closest.point;
    f.value = -t.gap;
    f.limit = limit;
    ++tally.excessive_overlaps;
    keep_first(tally.first_failure, f);
    return;
  }
}

// The penalty law of one contact: the interaction's hooke spring-dashpot
// with k = the node's penalty (tangential k_t the same), its restitution
// and friction.
ContactLaw penalty_law(const ContactLaw& interaction, double stiffness) {
  ContactLaw law(NormalModel::hooke);
  law.stiffness = stiffness;
  law.tangential_stiffness = stiffness;
  law.restitution = interaction.restitution;
  law.friction = interaction.friction;
  law.clip_attraction = interaction.clip_attraction;
  law.damping_coefficient = 2.0 * linear_damping_ratio(interaction.restitution);
  return law;
}

}  // namespace

ContactTally compute_node_contacts(const Model& model, NodeContactList& list, double dt, std::size_t begin,
                                   std::size_t end) {
  const ContactNodes& cn = model.contact_nodes;
  const auto& nodes = model.nodes;
  PairList& pairs = list.pairs;
  ContactTally tally;
  NodeScratch w;
  for (std::size_t rank = begin; rank < end; ++rank) {
    const std::size_t a = list.node_start[rank], b = list.node_start[rank + 1];
    if (a == b) continue;
    const std::uint32_t node = cn.node[rank];
    const Vec3& x = nodes.position[node];
    const double h = cn.half_thickness[rank];
    w.targets.clear();
    w.history.clear();
    w.engaged.clear();
    for (std::size_t p = a; p < b; ++p) {
      const std::uint32_t target = pairs.second[p];
      w.targets.push_back(is_plane_target(target) ? plane_target(model, target & ~kPlaneTarget, x)
                                                  : facet_target(model, target, x, h));
      w.history.push_back(pairs.history[p]);
      w.engaged.push_back(pairs.engaged[p]);
      pairs.history[p] = TangentialHistory{};
      pairs.record[p] = ForceRecord{};
      pairs.engaged[p] = 0;
      list.weight[p] = {};
    }
    check_through_face(model, list, rank, a, w, dt, tally);
    for (std::size_t s = 0; s < w.targets.size(); ++s) {
      const NodeTarget& t = w.targets[s];
      if (!t.penetrated) continue;
      // Each group is decided at its first penetrated slot, once.
      bool seen = false;
      for (std::size_t r = 0; r < s && !seen; ++r) seen = w.targets[r].penetrated && w.targets[r].group == t.group;
      if (seen) continue;
      const int chosen = choose(model, list, a, w, t.group, nodes.velocity[node], dt);
      if (chosen < 0) continue;
      const std::size_t c = static_cast<std::size_t>(chosen), p = a + c;
      const NodeTarget& hit = w.targets[c];
      // The history of the group's last contact, wherever it was.
      TangentialHistory history;
      for (std::size_t r = 0; r < w.targets.size(); ++r)
        if (w.engaged[r] && w.targets[r].group == t.group) {
          history = w.history[r];
          break;
        }
      const std::uint32_t target = pairs.second[p];
      const std::uint16_t other = is_plane_target(target) ? model.planes[target & ~kPlaneTarget].material
                                                          : model.facets.material[target];
      ContactKinematics k;
      k.normal = -hit.normal;  // from the node towards the surface
      k.overlap = -hit.gap;
      // A shell node touches with its face, h off the mid-surface: the
      // tangential force has the lever h (the normal force none).
      k.lever_first = h;
      k.lever_second = 0.0;
      const Vec3 contact_velocity =
          h > 0.0 ? Vec3(nodes.velocity[node] + nodes.angular_velocity[node].cross(h * k.normal)) : nodes.velocity[node];
      k.relative_velocity = contact_velocity - hit.velocity;
      k.twist_rate = 0.0;
      k.r_eff = 0.0;
      k.m_eff = effective_mass(model, target, hit, nodes.mass[node]);
      k.r1 = 0.0;
      k.r2 = 0.0;
      const double stiffness = k.m_eff * cn.penalty_eigenvalue[rank];  // N/m (solver/contact/contact_nodes.hpp)
      respond(penalty_law(model.interactions.get(cn.material[rank], other), stiffness), k, dt, history,
              pairs.record[p]);
      pairs.history[p] = history;
      pairs.engaged[p] = 1;
      list.weight[p] = hit.closest.weight;
      ++tally.touching;
    }
  }
  return tally;
}

void build_node_contact_incidence(NodeContactIncidence& incidence, const NodeContactList& list, const Model& model) {
  const auto& pairs = list.pairs;
  build_csr(incidence.start, incidence.entry, model.nodes.size(), [&](auto&& emit) {
    for (std::uint32_t p = 0; p < pairs.size(); ++p) {
      emit(model.contact_nodes.node[pairs.first[p]], p * 8u);
      if (is_plane_target(pairs.second[p])) continue;
      const auto& corners = model.facets.nodes[pairs.second[p]];
      for (std::uint32_t k = 0; k < 4; ++k)
        if (corners[k] != kNoNode) emit(corners[k], p * 8u + 1u + k);
    }
  });
}

void add_node_contact_forces(NodeStore& nodes, const NodeContactIncidence& incidence, const NodeContactList& list,
                             std::size_t begin, std::size_t end) {
  if (incidence.start.empty()) return;
  for (std::size_t v = begin; v < end; ++v) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    bool any = false;
    for (std::uint32_t e = incidence.start[v]; e < incidence.start[v + 1]; ++e) {
      const std::uint32_t slot = incidence.entry[e] >> 3, role = incidence.entry[e] & 7u;
      if (!list.pairs.engaged[slot]) continue;
      const ForceRecord& r = list.pairs.record[slot];
      if (role == 0) {
        force += r.force;
        torque += r.torque_first;  // a shell node's: its face is off the mid-surface (0 for a solid's node)
      } else {
        force -= list.weight[slot][role - 1] * r.force;
      }
      any = true;
    }
    if (!any) continue;
    nodes.contact_force[v] += force;
    nodes.force[v] += force;
    nodes.torque[v] += torque;
  }
}

}  // namespace gfem
