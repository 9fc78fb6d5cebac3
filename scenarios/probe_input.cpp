#include "scenarios/probe_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "scenarios/parse_helpers.hpp"
#include "scenarios/toml_reader.hpp"

namespace gfem {

namespace {

// The meshes' names, for the message that refuses an unknown one.
std::string mesh_names(const std::vector<WallSource>& walls) {
  std::string names;
  for (const WallSource& w : walls) names += (names.empty() ? "'" : ", '") + w.name + "'";
  return names.empty() ? "none" : names;
}

const WallSource& mesh_named(const TableReader& t, const std::vector<WallSource>& walls) {
  const std::string name = t.string("mesh");
  const auto it = std::find_if(walls.begin(), walls.end(), [&](const WallSource& w) { return w.name == name; });
  if (it == walls.end())
    t.fail("mesh", fmt::format("no [[shell_mesh]] or [[solid_mesh]] is named '{}' (the meshes: {})", name,
                               mesh_names(walls)));
  // The name becomes part of a file name: probe_node_<mesh>_<n>.csv.
  if (!std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; }))
    t.fail("mesh", fmt::format("'{}' names a file of the probe: probe a mesh whose name has only letters, digits, _ and -", name));
  return *it;
}

// The mesh's node nearest `point` (the lower index of equally near ones).
std::uint32_t nearest_mesh_node(const Model& model, const WallSource& mesh, const Vec3& point) {
  std::uint32_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < mesh.node_count; ++i) {
    const double distance = (model.nodes.position[mesh.first_node + i] - point).squaredNorm();
    if (distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

// The node the probe names: `node`, an index among the mesh's nodes (0 ..
// count - 1, in the mesh's order), or the node nearest `position`.
std::uint32_t probed_mesh_node(const TableReader& t, const WallSource& mesh, Scenario& out) {
  if (t.has("node") == t.has("position")) t.fail("node", "give either a node (an index) or a position, one of them");
  if (t.has("position")) {
    const Vec3 point = t.vector("position");
    const std::uint32_t nearest = nearest_mesh_node(out.model, mesh, point);
    const double off = (out.model.nodes.position[mesh.first_node + nearest] - point).norm();
    if (off > 1e-9)
      out.warnings.push_back(located_message(
          t.where("position"), "warning",
          fmt::format("the probe takes the nearest node of '{}', node {}, {:.3g} m from the position given",
                      mesh.name, nearest, off)));
    return nearest;
  }
  const double index = t.number("node");
  if (index != std::floor(index) || index < 0.0 || index >= static_cast<double>(mesh.node_count))
    t.fail("node", fmt::format("expected a node index of '{}', a whole number from 0 to {}", mesh.name,
                               mesh.node_count - 1));
  return static_cast<std::uint32_t>(index);
}

// A probe of a named node set of the mesh (node_set; neither node nor position).
NodeProbe probed_node_set(const TableReader& t, const WallSource& mesh, const Scenario& out) {
  if (t.has("node") || t.has("position"))
    t.fail("node_set", "probes a set of nodes: give node_set, or a node or a position, one of them");
  const std::string name = t.string("node_set");
  const auto it = mesh.node_sets.find(name);
  if (it == mesh.node_sets.end() || it->second.empty()) {
    std::string known;
    for (const auto& [n, nodes] : mesh.node_sets) known += (known.empty() ? "'" : ", '") + n + "'";
    t.fail("node_set", fmt::format("'{}' has no node set '{}'; it has {}", mesh.name, name,
                                   known.empty() ? "none (an imported or triangulated mesh has none)" : known));
  }
  NodeProbe probe;
  probe.mesh = mesh.name;
  probe.node_set = name;
  for (const std::uint32_t i : it->second) {
    probe.set_nodes.push_back(mesh.first_node + i);
    probe.set_starts.push_back(out.model.nodes.position[mesh.first_node + i]);
  }
  for (const NodeProbe& earlier : out.probed_nodes)
    if (earlier.mesh == probe.mesh && earlier.node_set == name)
      t.fail("node_set", fmt::format("node set '{}' of '{}' is probed already", name, mesh.name));
  return probe;
}

}  // namespace

void read_node_probes(const toml::table& root, const std::string& file, Scenario& out) {
  const toml::array* array = array_of_tables(root, "probe", file);
  if (!array) return;
  int number = 0;
  for (const auto& entry : *array) {
    const TableReader t(*entry.as_table(), fmt::format("[[probe]] #{}", ++number), file,
                        {"mesh", "node", "position", "node_set"});
    const WallSource& mesh = mesh_named(t, out.walls);
    if (t.has("node_set")) {
      out.probed_nodes.push_back(probed_node_set(t, mesh, out));
      continue;
    }
    NodeProbe probe;
    probe.mesh = mesh.name;
    probe.mesh_node = probed_mesh_node(t, mesh, out);
    probe.node = mesh.first_node + probe.mesh_node;
    probe.start = out.model.nodes.position[probe.node];
    for (const NodeProbe& earlier : out.probed_nodes)
      if (!earlier.is_set() && earlier.node == probe.node)
        t.fail(t.has("node") ? "node" : "position",
               fmt::format("node {} of '{}' is probed already", probe.mesh_node, mesh.name));
    out.probed_nodes.push_back(std::move(probe));
  }
}

}  // namespace gfem
