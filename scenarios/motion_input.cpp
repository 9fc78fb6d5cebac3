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
  if (kind == "history") keys.insert(keys.end(), {"times", "displacements"});
  return keys;
}

MotionKind motion_kind(const TableReader& probe) {
  const std::string kind = probe.string("kind");
  if (kind == "translate") return MotionKind::translate;
  if (kind == "rotate") return MotionKind::rotate;
  if (kind == "vibrate") return MotionKind::vibrate;
  if (kind == "history") return MotionKind::history;
  probe.fail("kind", fmt::format("unknown motion '{}': expected \"translate\", \"rotate\", \"vibrate\" or "
                                 "\"history\"", kind));
}

// A displacement history: times ascending from >= 0, one displacement each;
// a point at t = 0 must have none (the nodes start where they were given).
void read_history(const TableReader& t, WallMotion& m) {
  m.times = t.numbers("times");
  m.displacements = t.vectors("displacements");
  if (m.times.empty()) t.fail("times", "expected at least one time");
  if (m.displacements.size() != m.times.size())
    t.fail("displacements", fmt::format("expected one displacement per time: {} times, {} displacements",
                                        m.times.size(), m.displacements.size()));
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    const double before = k == 0 ? 0.0 : m.times[k - 1];
    if (m.times[k] < 0.0) t.fail_at("times", k, "expected a time >= 0 s");
    if (k > 0 && !(m.times[k] > before)) t.fail_at("times", k, "expected times in ascending order");
    if (m.times[k] == 0.0 && !m.displacements[k].isZero())
      t.fail_at("displacements", k, "must be [0, 0, 0] at t = 0: the nodes start where they were given");
  }
  if (m.times[0] == 0.0) {  // the point at 0 is the implied start: drop it
    m.times.erase(m.times.begin());
    m.displacements.erase(m.displacements.begin());
    if (m.times.empty()) t.fail("times", "a history at t = 0 alone never moves");
  }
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
                           "amplitude", "frequency", "phase", "times", "displacements"});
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
    case MotionKind::history: read_history(t, m); break;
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
