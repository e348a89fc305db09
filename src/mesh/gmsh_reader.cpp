// SPDX-License-Identifier: MIT
// gmsh → Mesh: physical groups to blocks / facet sets / node sets, compact node numbering, outward facets.
//
// Steps: (i) open the file in a silent gmsh session (parameters set first), (ii) mesh a .geo that has no
// cells yet, (iii) collect the cells of each top-dimension group, (iv) renumber the nodes they use 0..N−1,
// (v) match each facet of a dim−1 group to the boundary facet of its owning cell, taking the cell's outward
// order, (vi) node sets, (vii) check_cells.
#include "meniscus/mesh/gmsh_reader.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <unistd.h>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/facets.hpp"
#include "meniscus/mesh/mesh_checks.hpp"
#include "meniscus/mesh/msh_check.hpp"

namespace meniscus {
namespace {

constexpr int gmsh_line2 = 1;
constexpr int gmsh_quad4 = 3;
constexpr int gmsh_hex8 = 5;

/// A silent gmsh session; finalises on every exit path. gmsh keeps its own log, which we add to errors.
class GmshSession {
 public:
  explicit GmshSession(const std::vector<std::pair<std::string, double>>& parameters) {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::logger::start();
    // The ONELAB database outlives gmsh::finalize: without this, a DefineConstant would pick up the value the
    // previous script registered under the same name. (gmsh's `-setnumber` leaks the same way, so we do not
    // use it.)
    gmsh::onelab::clear();
    for (const auto& [name, value] : parameters) {
      gmsh::onelab::setNumber("Parameters/" + name, {value});
      gmsh::onelab::setNumber(name, {value});
    }
  }
  ~GmshSession() {
    gmsh::onelab::clear();
    gmsh::logger::stop();
    gmsh::finalize();
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  /// The error lines gmsh logged, for the exception message.
  static std::string errors() {
    std::vector<std::string> log;
    gmsh::logger::get(log);
    std::string out;
    for (const auto& line : log)
      if (line.rfind("Error", 0) == 0) out += "\n  gmsh: " + line;
    return out;
  }
};

/// For the `If (!Exists(h))` idiom the numbers must exist before the script runs: a temporary script defines
/// them and includes the real one (by absolute path, so its own relative Includes still resolve). Removed on
/// destruction.
class ParameterPrelude {
 public:
  ParameterPrelude(const std::filesystem::path& file, const std::vector<std::pair<std::string, double>>& parameters)
      : script_(file) {
    if (parameters.empty()) return;
    static int counter = 0;
    prelude_ = std::filesystem::temp_directory_path() /
               fmt::format("meniscus_mesh_{}_{}_{}.geo", ::getpid(), counter++, file.stem().string());
    std::ofstream out(prelude_);
    for (const auto& [name, value] : parameters) out << fmt::format("{} = {:.17g};\n", name, value);
    out << "Include \"" << std::filesystem::absolute(file).string() << "\";\n";
    if (!out) throw InputError(fmt::format("{}: cannot write the parameter prelude {}", file.string(), prelude_.string()));
  }
  ~ParameterPrelude() {
    std::error_code ignored;
    if (!prelude_.empty()) std::filesystem::remove(prelude_, ignored);
  }
  ParameterPrelude(const ParameterPrelude&) = delete;
  ParameterPrelude& operator=(const ParameterPrelude&) = delete;
  /// What to hand to gmsh::open.
  std::string path() const { return prelude_.empty() ? script_.string() : prelude_.string(); }

 private:
  std::filesystem::path script_, prelude_;
};

std::string element_type_name(int type) {
  std::string name;
  int dim = 0, order = 0, nodes = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, nodes, local, primary);
  return fmt::format("'{}' (gmsh type {})", name, type);
}

struct Group {
  int dim = 0;
  int tag = 0;
  std::string name;
};

std::vector<Group> physical_groups() {
  gmsh::vectorpair dim_tags;
  gmsh::model::getPhysicalGroups(dim_tags, -1);
  std::vector<Group> groups;
  for (const auto& [dim, tag] : dim_tags) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    groups.push_back({dim, tag, name.empty() ? std::to_string(tag) : name});
  }
  return groups;
}

/// Elements of one group: tags and flat node tags, all of `expected_type`.
struct GroupElements {
  std::vector<std::size_t> tags;
  std::vector<std::size_t> nodes;
};

GroupElements elements_of(const std::string& file, const Group& g, int expected_type, const char* role) {
  GroupElements out;
  std::vector<int> entities;
  gmsh::model::getEntitiesForPhysicalGroup(g.dim, g.tag, entities);
  for (int entity : entities) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, g.dim, entity);
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (tags[t].empty()) continue;
      if (types[t] != expected_type)
        throw InputError(fmt::format("{}: physical group '{}' ({}) holds {} elements of type {} (gmsh element {}); "
                                     "only {} are supported", file, g.name, role, tags[t].size(),
                                     element_type_name(types[t]), tags[t].front(), element_type_name(expected_type)));
      out.tags.insert(out.tags.end(), tags[t].begin(), tags[t].end());
      out.nodes.insert(out.nodes.end(), nodes[t].begin(), nodes[t].end());
    }
  }
  if (out.tags.empty())
    throw InputError(fmt::format("{}: physical group '{}' ({}, dimension {}) has no mesh elements", file, g.name,
                                 role, g.dim));
  return out;
}

void check_parameters(const std::filesystem::path& file, const MeshOptions& options) {
  if (options.parameters.empty()) return;
  if (file.extension() != ".geo")
    throw InputError(fmt::format("{}: mesh parameters ({} = ...) apply only to .geo scripts", file.string(),
                                 options.parameters.front().first));
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string script = text.str();
  for (const auto& [name, value] : options.parameters) {
    if (!std::regex_match(name, std::regex("[A-Za-z_][A-Za-z0-9_]*")))
      throw InputError(fmt::format("{}: mesh parameter name '{}' is not a .geo identifier", file.string(), name));
    if (!std::regex_search(script, std::regex("\\b" + name + "\\b")))
      throw InputError(fmt::format("{}: mesh parameter '{}' does not occur in the script", file.string(), name));
    if (!std::isfinite(value))
      throw InputError(fmt::format("{}: mesh parameter '{}' is not finite", file.string(), name));
  }
}

/// Maps gmsh node tags to compact indices (only nodes used by cells).
struct NodeNumbering {
  std::unordered_map<std::size_t, std::int32_t> index;
  std::int32_t operator()(std::size_t tag) const {
    const auto it = index.find(tag);
    return it == index.end() ? -1 : it->second;
  }
};

}  // namespace

Mesh read_mesh(const std::filesystem::path& file, const MeshOptions& options) {
  const std::string fname = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(fmt::format("{}: mesh file not found", fname));
  const auto ext = file.extension();
  if (ext != ".msh" && ext != ".geo")
    throw InputError(fmt::format("{}: mesh must be a gmsh .msh or .geo file", fname));
  if (!(options.scale > 0.0) || !std::isfinite(options.scale))
    throw InputError(fmt::format("{}: mesh scale {} must be positive", fname, options.scale));
  check_parameters(file, options);
  if (ext == ".msh") check_msh_file(file);  // gmsh trusts what it reads: only a well-formed file goes to it

  GmshSession session(options.parameters);
  const ParameterPrelude prelude(file, options.parameters);
  // (i)–(ii) open, mesh if needed
  try {
    gmsh::open(prelude.path());
  } catch (...) {
    throw InputError(fmt::format("{}: gmsh could not read the file{}", fname, GmshSession::errors()));
  }
  const int dim = gmsh::model::getDimension();
  if (dim != 2 && dim != 3)
    throw InputError(fmt::format("{}: model dimension {} (need a 2D or 3D mesh)", fname, dim));
  {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, dim, -1);
    if (types.empty()) {
      if (ext == ".msh") throw InputError(fmt::format("{}: the file has no {}D elements", fname, dim));
      try {
        gmsh::model::mesh::generate(dim);
      } catch (...) {
        throw InputError(fmt::format("{}: gmsh failed to mesh the script{}", fname, GmshSession::errors()));
      }
    }
  }

  Mesh mesh;
  mesh.kind = dim == 2 ? CellKind::quad4 : CellKind::hex8;
  const int cell_type = dim == 2 ? gmsh_quad4 : gmsh_hex8;
  const int facet_type = dim == 2 ? gmsh_line2 : gmsh_quad4;
  const int npf = nodes_per_facet(mesh.kind);

  const auto groups = physical_groups();
  {  // every name the deck can use must be unambiguous
    std::unordered_set<std::string> seen;
    for (const auto& g : groups)
      if (!seen.insert(g.name).second)
        throw InputError(fmt::format("{}: two physical groups are named '{}'", fname, g.name));
  }

  // (iii) cells
  std::vector<GroupElements> cell_groups;
  std::unordered_set<std::size_t> cell_tags;
  for (const auto& g : groups) {
    if (g.dim != dim) continue;
    auto elements = elements_of(fname, g, cell_type, "cell block");
    for (std::size_t tag : elements.tags)
      if (!cell_tags.insert(tag).second)
        throw InputError(fmt::format("{}: gmsh element {} belongs to two cell blocks (the second is '{}')", fname,
                                     tag, g.name));
    CellBlock block;
    block.name = g.name;
    block.source_ids.assign(elements.tags.begin(), elements.tags.end());
    mesh.blocks.push_back(std::move(block));
    cell_groups.push_back(std::move(elements));
  }
  if (mesh.blocks.empty())
    throw InputError(fmt::format("{}: no physical group of dimension {} (cell blocks must be named by physical "
                                 "groups, e.g. Physical Surface(\"slab\") = {{1}};)", fname, dim));

  // (iv) compact nodes, in increasing gmsh tag order
  NodeNumbering numbering;
  {
    std::vector<std::size_t> used;
    for (const auto& cg : cell_groups) used.insert(used.end(), cg.nodes.begin(), cg.nodes.end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (std::size_t i = 0; i < used.size(); ++i) numbering.index.emplace(used[i], static_cast<std::int32_t>(i));

    std::vector<std::size_t> tags;
    std::vector<double> coord, parametric;
    gmsh::model::mesh::getNodes(tags, coord, parametric, -1, -1, false, false);
    mesh.coordinates.assign(3 * used.size(), 0.0);
    mesh.node_source_ids.assign(used.begin(), used.end());
    for (std::size_t k = 0; k < tags.size(); ++k) {
      const std::int32_t i = numbering(tags[k]);
      if (i < 0) continue;
      for (int d = 0; d < 3; ++d) mesh.coordinates[3 * i + d] = options.scale * coord[3 * k + d];
    }
  }
  if (dim == 2) {  // 2D meshes must lie in the x–y plane: the solver takes z = 0
    double extent = 0.0, zmax = 0.0;
    for (int i = 0; i < mesh.num_nodes(); ++i) {
      extent = std::max({extent, std::abs(mesh.coordinates[3 * i]), std::abs(mesh.coordinates[3 * i + 1])});
      zmax = std::max(zmax, std::abs(mesh.coordinates[3 * i + 2]));
    }
    if (zmax > 1e-12 * extent)
      throw InputError(fmt::format("{}: a 2D mesh must lie in the plane z = 0 (|z| up to {:.3g})", fname, zmax));
    for (int i = 0; i < mesh.num_nodes(); ++i) mesh.coordinates[3 * i + 2] = 0.0;
  }
  int first_cell = 0;
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    auto& block = mesh.blocks[b];
    block.first_cell = first_cell;
    block.cells_to_nodes.reserve(cell_groups[b].nodes.size());
    for (std::size_t tag : cell_groups[b].nodes) block.cells_to_nodes.push_back(numbering(tag));
    first_cell += block.num_cells(mesh.kind);
  }
  // Orientation before facets: the outward order of a facet comes from its cell, so cells must be valid.
  check_cells(mesh);

  // (v) facet sets, (vi) node sets
  const FacetIndex facets(mesh);
  for (const auto& g : groups) {
    if (g.dim != dim - 1) continue;
    const auto elements = elements_of(fname, g, facet_type, "facet set");
    FacetSet set;
    set.name = g.name;
    std::vector<std::int32_t> nodes(npf);
    for (std::size_t f = 0; f < elements.tags.size(); ++f) {
      for (int i = 0; i < npf; ++i) nodes[i] = numbering(elements.nodes[f * npf + i]);
      const bool on_cells = std::all_of(nodes.begin(), nodes.end(), [](std::int32_t n) { return n >= 0; });
      const auto owner = on_cells ? facets.find_boundary(nodes) : std::nullopt;
      if (!owner) {
        const char* why = !on_cells || facets.count(nodes) == 0 ? "is not a facet of any cell"
                                                                 : "lies between two cells (an interior facet)";
        throw InputError(fmt::format("{}: facet set '{}': gmsh element {} {}; facet sets must lie on the boundary "
                                     "of the cell blocks", fname, g.name, elements.tags[f], why));
      }
      const auto outward = facets.facet_nodes(*owner);
      set.facets_to_nodes.insert(set.facets_to_nodes.end(), outward.begin(), outward.begin() + npf);
      set.facets_to_cells.push_back(owner->cell);
    }
    NodeSet node_set{g.name, set.facets_to_nodes};
    std::sort(node_set.nodes.begin(), node_set.nodes.end());
    node_set.nodes.erase(std::unique(node_set.nodes.begin(), node_set.nodes.end()), node_set.nodes.end());
    mesh.facet_sets.push_back(std::move(set));
    mesh.node_sets.push_back(std::move(node_set));
  }
  for (const auto& g : groups) {
    if (g.dim >= dim - 1) continue;
    std::vector<std::size_t> tags;
    std::vector<double> coord;
    gmsh::model::mesh::getNodesForPhysicalGroup(g.dim, g.tag, tags, coord);
    if (tags.empty())
      throw InputError(fmt::format("{}: physical group '{}' (node set, dimension {}) has no mesh nodes", fname,
                                   g.name, g.dim));
    NodeSet set{g.name, {}};
    for (std::size_t tag : tags) {
      const std::int32_t i = numbering(tag);
      if (i < 0)
        throw InputError(fmt::format("{}: node set '{}': gmsh node {} belongs to no cell", fname, g.name, tag));
      set.nodes.push_back(i);
    }
    std::sort(set.nodes.begin(), set.nodes.end());
    set.nodes.erase(std::unique(set.nodes.begin(), set.nodes.end()), set.nodes.end());
    mesh.node_sets.push_back(std::move(set));
  }
  return mesh;
}

}  // namespace meniscus
