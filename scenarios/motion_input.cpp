#include "scenarios/motion_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <string_view>

namespace gfem {

namespace {

// The keys a motion of this kind may have (another kind's are refused as unknown).
std::vector<std::string_view> motion_keys(std::string_view kind) {
  std::vector<std::string_view> keys = {"kind", "start", "stop"};
  if (kind == "translate") keys.push_back("velocity");
  if (kind == "rotate") keys.insert(keys.end(), {"axis_point", "axis", "angular_velocity"});
  if (kind == "vibrate") keys.insert(keys.end(), {"direction", "amplitude", "frequency", "phase"});
  return keys;
}

MotionKind motion_kind(const TableReader& probe) {
  const std::string kind = probe.string("kind");
  if (kind == "translate") return MotionKind::translate;
  if (kind == "rotate") return MotionKind::rotate;
  if (kind == "vibrate") return MotionKind::vibrate;
  probe.fail("kind", fmt::format("unknown motion '{}': expected \"translate\", \"rotate\" or \"vibrate\"", kind));
}

Vec3 unit_vector(const TableReader& t, std::string_view key) {
  const Vec3 v = t.vector(key);
  if (v.cwiseAbs().maxCoeff() == 0.0) t.fail(key, "expected a non-zero vector");
  return v.stableNormalized();
}

}  // namespace

std::optional<WallMotion> read_motion(const toml::table& owner_table, const TableReader& owner,
                                      const std::string& file) {
  const toml::node* node = owner_table.get("motion");
  if (!node) return std::nullopt;
  const toml::table* table = node->as_table();
  if (!table) owner.fail("motion", "expected a table, e.g. motion = { kind = \"translate\", velocity = [1, 0, 0] }");
  const std::string name = owner.name() + ".motion";
  const TableReader probe(*table, name, file,
                          {"kind", "start", "stop", "velocity", "axis_point", "axis", "angular_velocity", "direction",
                           "amplitude", "frequency", "phase"});
  WallMotion m;
  m.kind = motion_kind(probe);
  const std::vector<std::string_view> keys = motion_keys(probe.string("kind"));
  const TableReader t(*table, name, file, keys);
  switch (m.kind) {
    case MotionKind::translate: m.velocity = t.vector("velocity"); break;
    case MotionKind::rotate:
      m.axis_point = t.vector("axis_point");
      m.axis = unit_vector(t, "axis");
      m.angular_velocity = t.number("angular_velocity");
      break;
    case MotionKind::vibrate:
      m.direction = unit_vector(t, "direction");
      m.amplitude = t.positive("amplitude");
      m.frequency = t.positive("frequency");
      m.phase = t.optional_number("phase").value_or(0.0);
      break;
  }
  constexpr double kForever = std::numeric_limits<double>::infinity();
  m.start = t.optional_number_in("start", 0.0, std::numeric_limits<double>::max()).value_or(0.0);
  if (t.has("stop")) {
    m.stop = t.number("stop");
    if (!(m.stop > m.start)) t.fail("stop", fmt::format("must be later than start = {} s", m.start));
  } else {
    m.stop = kForever;
  }
  return m;
}

void add_moving_nodes(Model& model, const WallMotion& motion, DofMask dofs, std::vector<std::uint32_t> nodes) {
  std::sort(nodes.begin(), nodes.end());
  MovingNodes set;
  set.motion = motion;
  set.dofs = dofs;
  set.reference.reserve(nodes.size());
  for (const std::uint32_t v : nodes) set.reference.push_back(model.nodes.position[v]);
  set.nodes = std::move(nodes);
  model.motions.node_sets.push_back(std::move(set));
}

}  // namespace gfem
