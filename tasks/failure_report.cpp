#include "tasks/failure_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace gfem {

namespace {

std::string at(const Vec3& x) { return fmt::format("({:.6g}, {:.6g}, {:.6g}) m", x.x(), x.y(), x.z()); }

// A facet's corners (a triangle's fourth is kNoNode), or an element's.
template <std::size_t Corners>
std::string corners_of(const std::array<std::uint32_t, Corners>& nodes) {
  std::string text;
  for (std::size_t k = 0; k < Corners && nodes[k] != kNoNode; ++k) text += fmt::format("{}{}", k ? ", " : "", nodes[k]);
  return text;
}

template <class Kind>
std::string element_line(const Model& model, const FailureRecord& f) {
  const auto& nodes = model.elements.of<Kind>().nodes[f.index];
  const std::string element =
      fmt::format("{} {} (nodes {}) centred at {}", Kind::name, f.index, corners_of(nodes), at(f.position));
  if (f.kind == FailureKind::element_non_finite) return element + ": its internal forces came out not finite";
  const FailureWords& w = Kind::failure_words;
  return fmt::format("{} is inverted or degenerate: {} {:.3g} {}, corner {} (node {}) has a {} of {:.3g} {} {}",
                     element, w.size_name, f.value, w.size_unit, f.other, nodes[f.other], w.corner_measure, f.limit,
                     w.size_unit, w.corner_note);
}

std::string element_line(const Model& model, const FailureRecord& f) {
  std::string line = "an element of an unknown kind failed";
  for_each_element_kind([&]<class Kind>() {
    if (f.element_kind == kind_index<Kind>) line = element_line<Kind>(model, f);
  });
  return line;
}

std::string facet_line(const Model& model, const FailureRecord& f) {
  const std::string facet = fmt::format("facet {} (corner nodes {}; the wall's faces {:.3g} m off it)", f.other,
                                        corners_of(model.facets.nodes[f.other]), model.facets.half_thickness[f.other]);
  if (f.kind == FailureKind::facet_centre_on_wall)
    return fmt::format("sphere {} has its centre {} on the mid-surface of {}: no contact normal", f.index,
                       at(f.position), facet);
  return fmt::format("sphere {} at {} (radius {:.3g} m) has sunk {:.3g} m into {} at {}, more than half its radius "
                     "({:.3g} m)",
                     f.index, at(f.position), model.spheres.radius[f.index], f.value, facet, at(f.other_position),
                     f.limit);
}

// A solid's node or a shell's mid-surface node through a solid's face.
std::string node_line(const Model& model, const FailureRecord& f) {
  const auto& cn = model.contact_nodes;
  const auto rank = std::find(cn.node.begin(), cn.node.end(), f.index) - cn.node.begin();
  const std::string owner = rank < static_cast<std::ptrdiff_t>(cn.size()) && cn.body[rank] != kNoBody
                                ? fmt::format("of [[solid_mesh]] #{}", cn.body[rank] + 1)
                                : std::string("of a shell");
  return fmt::format("node {} (id {}, {}) at {} has gone {:.3g} m through face {} (corner nodes {}) of "
                     "[[solid_mesh]] #{} at {}, more than half the face's longest edge ({:.3g} m): the contact "
                     "penalty cannot stop it; lower dt or the impact speed, or refine the meshes",
                     f.index, model.nodes.id[f.index], owner, at(f.position), f.value, f.other,
                     corners_of(model.facets.nodes[f.other]), model.facets.body[f.other] + 1, at(f.other_position),
                     f.limit);
}

}  // namespace

std::string describe_failure_record(const Model& model, const FailureRecord& f) {
  switch (f.kind) {
    case FailureKind::sphere_overlap:
      return fmt::format("spheres {} and {} overlap by {:.3g} m, more than half the smaller radius ({:.3g} m): "
                         "sphere {} at {}, sphere {} at {}",
                         f.index, f.other, f.value, f.limit, f.index, at(f.position), f.other, at(f.other_position));
    case FailureKind::sphere_coincident:
      return fmt::format("spheres {} and {} have one centre, {}: no contact normal", f.index, f.other, at(f.position));
    case FailureKind::plane_overlap:
      return fmt::format("sphere {} overlaps plane {} by {:.3g} m, more than half its radius ({:.3g} m): sphere at "
                         "{}, its foot on the plane at {}",
                         f.index, f.other, f.value, f.limit, at(f.position), at(f.other_position));
    case FailureKind::facet_overlap:
    case FailureKind::facet_centre_on_wall: return facet_line(model, f);
    case FailureKind::element_inverted:
    case FailureKind::element_non_finite: return element_line(model, f);
    case FailureKind::node_through_face: return node_line(model, f);
    case FailureKind::none: break;
  }
  return "no failure recorded";
}

std::string describe_non_finite_node(const Model& model, std::size_t node) {
  const NodeStore& n = model.nodes;
  std::string owner = "a wall node";
  const auto& sphere_nodes = model.spheres.node;
  const auto sphere = std::find(sphere_nodes.begin(), sphere_nodes.end(), node);
  if (sphere != sphere_nodes.end()) owner = fmt::format("sphere {}", sphere - sphere_nodes.begin());
  bool found = sphere != sphere_nodes.end();
  for_each_element_kind([&]<class Kind>() {
    const auto& arrays = model.elements.of<Kind>();
    for (std::size_t e = 0; e < arrays.size() && !found; ++e) {
      const auto& c = arrays.nodes[e];
      const auto k = std::find(c.begin(), c.end(), node);
      if (k == c.end()) continue;
      owner = fmt::format("corner {} of {} {}", k - c.begin(), Kind::name, e);
      found = true;
    }
  });
  auto vector = [](const Vec3& v) { return fmt::format("({:.3g}, {:.3g}, {:.3g})", v.x(), v.y(), v.z()); };
  std::string why;
  if (!n.force[node].allFinite()) why = fmt::format("its force {} N is not finite", vector(n.force[node]));
  else if (!n.torque[node].allFinite()) why = fmt::format("its torque {} N m is not finite", vector(n.torque[node]));
  else if (!(n.mass[node] > 0.0) || !std::isfinite(n.mass[node])) why = fmt::format("its mass is {:.3g} kg", n.mass[node]);
  else
    why = fmt::format("its new velocity overflowed (velocity {} m/s, force {} N, mass {:.3g} kg)",
                      vector(n.velocity[node]), vector(n.force[node]), n.mass[node]);
  return fmt::format("node {} ({}) at {}: {}", node, owner, at(n.position[node]), why);
}

std::vector<std::string> failure_lines(const Model& model, const StepReport& report) {
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < kStageCount; ++k)
    if (!report.stage_errors[k].empty())
      lines.push_back(fmt::format("stage '{}' failed: {}", stage_name(static_cast<Stage>(k)), report.stage_errors[k]));
  if (!lines.empty()) return lines;
  auto add = [&](const FailureRecord& first, std::uint32_t count, const std::string& what) {
    if (!first.found()) return;
    std::string line = describe_failure_record(model, first);
    if (count > 1) line += fmt::format(" (the lowest of {} {} this step)", count, what);
    lines.push_back(std::move(line));
  };
  for_each_element_kind([&]<class Kind>() {
    const ElementTally& t = report.elements[kind_index<Kind>];
    add(t.first_failure, t.failed(), fmt::format("{} that failed", Kind::plural));
  });
  add(report.facet_contacts.first_failure, report.facet_contacts.excessive_overlaps, "spheres too deep in a wall");
  add(report.sphere_contacts.first_failure, report.sphere_contacts.excessive_overlaps, "sphere pairs too deep");
  add(report.plane_contacts.first_failure, report.plane_contacts.excessive_overlaps, "spheres too deep in a plane");
  add(report.node_contacts.first_failure, report.node_contacts.excessive_overlaps, "nodes through a face");
  if (!report.finite) lines.push_back(describe_non_finite_node(model, report.first_non_finite_node));
  return lines;
}

}  // namespace gfem
