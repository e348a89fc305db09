// SPDX-License-Identifier: MIT
// gmsh reading: counts, groups, total area/volume and outward facet normals of the verification meshes, and
// the named errors for bad meshes written here as .msh 4.1 text.
//
// Independent expectations: areas/volumes from the geometry (L², L³, L·h), facet normals from the facet
// nodes by the right-hand rule compared with the known face normal AND with the direction from the owning
// cell's centroid to the facet centroid (a second criterion that does not depend on the facet tables).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "meniscus/core/error.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"
#include "meniscus/mesh/mesh_groups.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;
using Vec = std::array<double, 3>;

fs::path mesh_dir() { return fs::path(MENISCUS_SOURCE_DIR) / "meshes"; }
fs::path scratch_dir() {
  const auto dir = fs::path(MENISCUS_BINARY_DIR) / "test_output" / "mesh";
  fs::create_directories(dir);
  return dir;
}

Vec node(const Mesh& m, int i) { return {m.coordinates[3 * i], m.coordinates[3 * i + 1], m.coordinates[3 * i + 2]}; }
Vec sub(Vec a, Vec b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(Vec a, Vec b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(Vec a, Vec b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(Vec a) { return std::sqrt(dot(a, a)); }

const std::int32_t* cell_nodes(const Mesh& m, int global_cell) {
  for (const auto& b : m.blocks)
    if (global_cell < b.first_cell + b.num_cells(m.kind))
      return b.cells_to_nodes.data() + (global_cell - b.first_cell) * nodes_per_cell(m.kind);
  return nullptr;
}

Vec centroid(const Mesh& m, const std::int32_t* nodes, int n) {
  Vec c{};
  for (int a = 0; a < n; ++a)
    for (int d = 0; d < 3; ++d) c[d] += node(m, nodes[a])[d] / n;
  return c;
}

/// Area-weighted normal of facet f (2D: length × (dy, −dx)/|d|; 3D: quad area vector from the diagonals).
Vec facet_area_vector(const Mesh& m, const FacetSet& s, int f) {
  const int npf = nodes_per_facet(m.kind);
  const auto* n = s.facets_to_nodes.data() + f * npf;
  if (npf == 2) {
    const Vec d = sub(node(m, n[1]), node(m, n[0]));
    return {d[1], -d[0], 0.0};
  }
  const Vec c = cross(sub(node(m, n[2]), node(m, n[0])), sub(node(m, n[3]), node(m, n[1])));
  return {0.5 * c[0], 0.5 * c[1], 0.5 * c[2]};
}

/// Cell measure by the divergence theorem over its own facets is circular; use the shoelace formula (2D)
/// and the split into 6 tetrahedra around the main diagonal (3D, exact for planar-faced hexes).
double cell_measure(const Mesh& m, const std::int32_t* n) {
  if (m.kind == CellKind::quad4) {
    double a = 0.0;
    for (int i = 0; i < 4; ++i) {
      const Vec p = node(m, n[i]), q = node(m, n[(i + 1) % 4]);
      a += 0.5 * (p[0] * q[1] - q[0] * p[1]);
    }
    return a;
  }
  static constexpr int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double v = 0.0;
  for (const auto& t : tets) {
    const Vec o = node(m, n[t[0]]);
    v += dot(sub(node(m, n[t[1]]), o), cross(sub(node(m, n[t[2]]), o), sub(node(m, n[t[3]]), o))) / 6.0;
  }
  return v;
}

double total_measure(const Mesh& m) {
  double sum = 0.0;
  for (int c = 0; c < m.num_cells(); ++c) sum += cell_measure(m, cell_nodes(m, c));
  return sum;
}

/// Every facet of the set points along `expected` (unit) and away from its owning cell; returns the set's area.
double check_facet_set(const Mesh& m, const std::string& name, Vec expected) {
  const FacetSet& s = require_facet_set(m, name, "test");
  const int npf = nodes_per_facet(m.kind);
  double area = 0.0;
  for (std::size_t f = 0; f < s.facets_to_cells.size(); ++f) {
    const Vec a = facet_area_vector(m, s, static_cast<int>(f));
    const double len = norm(a);
    EXPECT_NEAR(dot(a, expected) / len, 1.0, 1e-12) << name << " facet " << f;
    const Vec out = sub(centroid(m, s.facets_to_nodes.data() + f * npf, npf),
                        centroid(m, cell_nodes(m, s.facets_to_cells[f]), nodes_per_cell(m.kind)));
    EXPECT_GT(dot(out, a), 0.0) << name << " facet " << f << " points into its cell";
    area += len;
  }
  // The node set of the same name holds exactly the facet nodes.
  const NodeSet& ns = require_node_set(m, name, "test");
  std::vector<std::int32_t> nodes = s.facets_to_nodes;
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  EXPECT_EQ(ns.nodes, nodes) << name;
  return area;
}

TEST(GmshReader, UnitSquareCountsAreaAndNormals) {
  const Mesh m = read_mesh(mesh_dir() / "unit_square.geo");
  EXPECT_EQ(m.kind, CellKind::quad4);
  EXPECT_EQ(m.num_nodes(), 25);
  EXPECT_EQ(m.num_cells(), 16);
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].name, "body");
  EXPECT_EQ(m.blocks[0].source_ids.size(), 16u);
  EXPECT_EQ(m.facet_sets.size(), 4u);
  EXPECT_EQ(m.node_sets.size(), 4u);
  EXPECT_NEAR(total_measure(m), 1.0, 1e-14);
  EXPECT_NEAR(check_facet_set(m, "xmin", {-1, 0, 0}), 1.0, 1e-14);
  EXPECT_NEAR(check_facet_set(m, "xmax", {1, 0, 0}), 1.0, 1e-14);
  EXPECT_NEAR(check_facet_set(m, "ymin", {0, -1, 0}), 1.0, 1e-14);
  EXPECT_NEAR(check_facet_set(m, "ymax", {0, 1, 0}), 1.0, 1e-14);
  for (const auto& s : m.facet_sets) EXPECT_EQ(s.facets_to_cells.size(), 4u) << s.name;
  for (const auto& s : m.node_sets) EXPECT_EQ(s.nodes.size(), 5u) << s.name;
  for (int i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(m.coordinates[3 * i + 2], 0.0);
}

TEST(GmshReader, GeoParametersAndScale) {
  MeshOptions opt;
  opt.parameters = {{"n", 3}, {"L", 2.0}};
  opt.scale = 1e-3;
  const Mesh m = read_mesh(mesh_dir() / "unit_square.geo", opt);
  EXPECT_EQ(m.num_cells(), 9);
  EXPECT_EQ(m.num_nodes(), 16);
  EXPECT_NEAR(total_measure(m), 4e-6, 1e-18);
  EXPECT_NEAR(check_facet_set(m, "xmax", {1, 0, 0}), 2e-3, 1e-15);
}

// The three documented ways a .geo can declare a parameter; each run must also forget the previous one's value.
TEST(GmshReader, ParameterIdioms) {
  std::ifstream in(mesh_dir() / "unit_square.geo");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string define_constant = text.substr(text.find("DefineConstant"));
  const std::string body = define_constant.substr(define_constant.find('\n'));
  const std::string idioms[] = {
      "DefineConstant[ L = {1.0, Name \"Parameters/L\"}, n = {4, Name \"Parameters/n\"} ];",
      "L = DefineNumber[1.0, Name \"Parameters/L\"]; n = DefineNumber[4, Name \"n\"];",
      "L = 1.0; If (!Exists(n)) n = 4; EndIf"};
  int k = 0;
  for (const auto& idiom : idioms) {
    const fs::path geo = scratch_dir() / ("meniscus_idiom_" + std::to_string(k++) + ".geo");
    std::ofstream(geo) << idiom << body;
    MeshOptions three;
    three.parameters = {{"n", 3}};
    EXPECT_EQ(read_mesh(geo, three).num_cells(), 9) << idiom;
    EXPECT_EQ(read_mesh(geo).num_cells(), 16) << idiom;
  }
}

TEST(GmshReader, UnitCubeCountsVolumeAndNormals) {
  MeshOptions opt;
  opt.parameters = {{"n", 2}};
  const Mesh m = read_mesh(mesh_dir() / "unit_cube.geo", opt);
  EXPECT_EQ(m.kind, CellKind::hex8);
  EXPECT_EQ(m.num_nodes(), 27);
  EXPECT_EQ(m.num_cells(), 8);
  EXPECT_EQ(m.facet_sets.size(), 6u);
  EXPECT_NEAR(total_measure(m), 1.0, 1e-14);
  const std::pair<const char*, Vec> faces[] = {{"xmin", {-1, 0, 0}}, {"xmax", {1, 0, 0}}, {"ymin", {0, -1, 0}},
                                               {"ymax", {0, 1, 0}},  {"zmin", {0, 0, -1}}, {"zmax", {0, 0, 1}}};
  for (const auto& [name, normal] : faces) {
    EXPECT_NEAR(check_facet_set(m, name, normal), 1.0, 1e-14) << name;
    EXPECT_EQ(require_facet_set(m, name, "test").facets_to_cells.size(), 4u);
    EXPECT_EQ(require_node_set(m, name, "test").nodes.size(), 9u);
  }
}

TEST(GmshReader, WeinerBoley2d) {
  const Mesh m = read_mesh(mesh_dir() / "weiner_boley_2d.geo");
  const double L = 0.03, h = 1e-4;
  EXPECT_EQ(m.num_cells(), 300);
  EXPECT_EQ(m.num_nodes(), 602);
  EXPECT_EQ(m.blocks.at(0).name, "slab");
  EXPECT_NEAR(total_measure(m), L * h, 1e-12 * L * h);
  EXPECT_NEAR(check_facet_set(m, "chill", {-1, 0, 0}), h, 1e-15);
  EXPECT_NEAR(check_facet_set(m, "liquid_side", {1, 0, 0}), h, 1e-15);
  EXPECT_NEAR(check_facet_set(m, "bottom", {0, -1, 0}), L, 1e-14);
  EXPECT_NEAR(check_facet_set(m, "top", {0, 1, 0}), L, 1e-14);
  for (int i : require_node_set(m, "chill", "test").nodes) EXPECT_EQ(m.coordinates[3 * i], 0.0);
  // every cell is a square of side h
  for (int c = 0; c < m.num_cells(); ++c) EXPECT_NEAR(cell_measure(m, cell_nodes(m, c)), h * h, 1e-9 * h * h);
}

TEST(GmshReader, WeinerBoley3dShortStrip) {
  MeshOptions opt;
  opt.parameters = {{"L", 0.003}};
  const Mesh m = read_mesh(mesh_dir() / "weiner_boley_3d.geo", opt);
  const double L = 0.003, h = 1e-4;
  EXPECT_EQ(m.num_cells(), 30);
  EXPECT_EQ(m.num_nodes(), 124);
  EXPECT_NEAR(total_measure(m), L * h * h, 1e-12 * L * h * h);
  EXPECT_NEAR(check_facet_set(m, "chill", {-1, 0, 0}), h * h, 1e-18);
  EXPECT_NEAR(check_facet_set(m, "liquid_side", {1, 0, 0}), h * h, 1e-18);
  EXPECT_NEAR(check_facet_set(m, "bottom", {0, -1, 0}), L * h, 1e-17);
  EXPECT_NEAR(check_facet_set(m, "top", {0, 1, 0}), L * h, 1e-17);
  EXPECT_NEAR(check_facet_set(m, "back", {0, 0, -1}), L * h, 1e-17);
  EXPECT_NEAR(check_facet_set(m, "front", {0, 0, 1}), L * h, 1e-17);
}

TEST(GmshReader, PointGroupBecomesNodeSet) {
  const fs::path geo = scratch_dir() / "meniscus_point_group.geo";
  std::ofstream(geo) << "Include \"" << (mesh_dir() / "unit_square.geo").string() << "\";\n"
                     << "Physical Point(\"origin\") = {1};\n";
  const Mesh m = read_mesh(geo);
  const NodeSet& origin = require_node_set(m, "origin", "test");
  ASSERT_EQ(origin.nodes.size(), 1u);
  EXPECT_EQ(node(m, origin.nodes[0]), (Vec{0, 0, 0}));
  EXPECT_EQ(m.facet_sets.size(), 4u);  // a point group is no facet set
}

// ---------------------------------------------------------------- bad meshes, .msh 4.1 written here
// Two unit quads side by side: nodes (tags 10..60) (0,0) (1,0) (2,0) (0,1) (1,1) (2,1), plus node 70 that no
// cell uses. Surface 1 = group "plate" (tag 1), curve 1 = group "edge" (tag 2).
std::string two_cell_msh(const std::string& surface_block, const std::string& curve_block) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
         "$PhysicalNames\n2\n1 2 \"edge\"\n2 1 \"plate\"\n$EndPhysicalNames\n"
         "$Entities\n0 1 1 0\n"
         "1 0 0 0 2 1 0 1 2 0\n"
         "1 0 0 0 2 1 0 1 1 0\n"
         "$EndEntities\n"
         "$Nodes\n1 7 10 70\n2 1 0 7\n10\n20\n30\n40\n50\n60\n70\n"
         "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n5 5 0\n$EndNodes\n"
         "$Elements\n2 " + std::to_string(2 + 1) + " 1 3\n" + surface_block + curve_block + "$EndElements\n";
}
const std::string good_quads = "2 1 3 2\n1 10 20 50 40\n2 20 30 60 50\n";
const std::string chill_edge = "1 1 1 1\n3 40 10\n";

fs::path write_msh(const std::string& name, const std::string& text) {
  const fs::path p = scratch_dir() / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const fs::path& file, const MeshOptions& opt = {}) {
  try {
    read_mesh(file, opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GmshReader, CompactNumberingDropsUnusedNodes) {
  const Mesh m = read_mesh(write_msh("meniscus_good.msh", two_cell_msh(good_quads, chill_edge)));
  EXPECT_EQ(m.num_nodes(), 6);  // node 70 is used by no cell
  EXPECT_EQ(m.node_source_ids, (std::vector<std::int64_t>{10, 20, 30, 40, 50, 60}));
  EXPECT_EQ(m.blocks[0].cells_to_nodes, (std::vector<std::int32_t>{0, 1, 4, 3, 1, 2, 5, 4}));
  EXPECT_EQ(m.blocks[0].source_ids, (std::vector<std::int64_t>{1, 2}));
  EXPECT_NEAR(check_facet_set(m, "edge", {-1, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(total_measure(m), 2.0, 1e-15);
}

TEST(GmshReader, InvertedQuadNamesBlockAndElement) {
  const std::string quads = "2 1 3 2\n1 10 20 50 40\n2 20 50 60 30\n";  // element 2 clockwise
  const std::string e = error_of(write_msh("meniscus_inverted.msh", two_cell_msh(quads, chill_edge)));
  EXPECT_NE(e.find("inverted"), std::string::npos) << e;
  EXPECT_NE(e.find("'plate'"), std::string::npos) << e;
  EXPECT_NE(e.find("gmsh element 2"), std::string::npos) << e;
}

TEST(GmshReader, DegenerateQuadNamesElement) {
  const std::string quads = "2 1 3 2\n1 10 20 50 40\n2 20 30 30 50\n";  // element 2 has a collapsed edge
  const std::string e = error_of(write_msh("meniscus_degenerate.msh", two_cell_msh(quads, chill_edge)));
  EXPECT_NE(e.find("degenerate"), std::string::npos) << e;
  EXPECT_NE(e.find("gmsh element 2"), std::string::npos) << e;
}

TEST(GmshReader, TriangleBlockNamesGroupAndType) {
  const std::string tris = "2 1 2 2\n1 10 20 50\n2 10 50 40\n";
  const std::string e = error_of(write_msh("meniscus_triangles.msh", two_cell_msh(tris, chill_edge)));
  EXPECT_NE(e.find("'plate'"), std::string::npos) << e;
  EXPECT_NE(e.find("Triangle 3"), std::string::npos) << e;
  EXPECT_NE(e.find("gmsh type 2"), std::string::npos) << e;
}

TEST(GmshReader, InteriorFacetIsRefused) {
  const std::string interior = "1 1 1 1\n3 20 50\n";
  const std::string e = error_of(write_msh("meniscus_interior.msh", two_cell_msh(good_quads, interior)));
  EXPECT_NE(e.find("'edge'"), std::string::npos) << e;
  EXPECT_NE(e.find("interior"), std::string::npos) << e;
  EXPECT_NE(e.find("gmsh element 3"), std::string::npos) << e;
}

TEST(GmshReader, InputErrorsNameTheProblem) {
  EXPECT_NE(error_of(mesh_dir() / "no_such_mesh.msh").find("not found"), std::string::npos);
  MeshOptions typo;
  typo.parameters = {{"hh", 1e-3}};
  const std::string e = error_of(mesh_dir() / "weiner_boley_2d.geo", typo);
  EXPECT_NE(e.find("'hh'"), std::string::npos) << e;
  const fs::path bad = write_msh("meniscus_syntax.geo", "Point(1) = {0, 0, 0\n");
  EXPECT_NE(error_of(bad).find("syntax error"), std::string::npos) << error_of(bad);

  const Mesh m = read_mesh(mesh_dir() / "unit_square.geo");
  try {
    require_block(m, "slab", "deck.toml:3:1: block[0].group");
    FAIL() << "no error";
  } catch (const InputError& err) {
    const std::string msg = err.what();
    EXPECT_NE(msg.find("deck.toml:3:1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'slab'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("body"), std::string::npos) << msg;  // lists what there is
  }
  EXPECT_THROW(require_facet_set(m, "chill", "x"), InputError);
  EXPECT_THROW(require_node_set(m, "chill", "x"), InputError);
}

}  // namespace
}  // namespace meniscus
