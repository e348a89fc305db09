// SPDX-License-Identifier: MIT
// results.h5 / results.xdmf: a mesh and two steps written and read back bit for bit, the XDMF checked as XML
// (balanced tags, both steps, every HDF reference resolvable with the declared dimensions), and — run on 2
// ranks by ctest (the whole binary; rank 0 writes everything by default) — rows written as per-rank slabs give the same file as the serial run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "meniscus/io/h5_read.hpp"
#include "meniscus/io/results_writer.hpp"
#include "meniscus/mesh/gmsh_reader.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

/// An empty output folder per test and rank count (rank 0 clears it; the others wait).
fs::path fresh_dir(const std::string& name, const Communicator& comm) {
  const auto dir = fs::path(MENISCUS_BINARY_DIR) / "test_output" / "io" / (name + "_np" + std::to_string(comm.size()));
  if (comm.is_root()) fs::remove_all(dir);
  comm.barrier();
  return dir;
}

Mesh unit_mesh(const char* geo, int n) {
  MeshOptions opt;
  opt.parameters = {{"n", static_cast<double>(n)}};
  return read_mesh(fs::path(MENISCUS_SOURCE_DIR) / "meshes" / geo, opt);
}

/// Deterministic per-row values, distinct for every (field, row, component).
std::vector<double> field_values(int rows, int components, double seed) {
  std::vector<double> v(static_cast<std::size_t>(rows * components));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = seed + 0.001 * static_cast<double>(i) + std::sin(seed * i);
  return v;
}

struct StepData {
  std::vector<double> temperature, displacement, stress, eps, liquid;
};
StepData step_data(const Mesh& m, double seed) {
  return {field_values(m.num_nodes(), 1, seed), field_values(m.num_nodes(), 3, seed + 1),
          field_values(m.num_cells(), 6, seed + 2), field_values(m.num_cells(), 1, seed + 3),
          field_values(m.num_cells(), 1, seed + 4)};
}

void write(ResultsWriter& w, double time, const StepData& d) {
  const FieldView nodes[] = {{"temperature", 1, d.temperature}, {"displacement", 3, d.displacement}};
  const FieldView cells[] = {{"stress", 6, d.stress}, {"equivalent_plastic_strain", 1, d.eps},
                             {"liquid_fraction", 1, d.liquid}};
  w.write_step(time, nodes, cells);
}

std::vector<double> connectivity_of(const Mesh& m) {
  std::vector<double> c;
  for (const auto& b : m.blocks) c.insert(c.end(), b.cells_to_nodes.begin(), b.cells_to_nodes.end());
  return c;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Minimal XML well-formedness: declaration, balanced and properly nested tags, one root. Returns the error.
std::string xml_error(const std::string& text) {
  std::vector<std::string> stack;
  int roots = 0;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    const std::size_t end = text.find('>', i);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
      stack.pop_back();
      continue;
    }
    if (stack.empty()) ++roots;
    if (tag.back() == '/') continue;
    stack.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  return roots == 1 ? "" : "not exactly one root element";
}

TEST(ResultsWriter, MeshAndTwoStepsReadBack) {
  const auto comm = Communicator::world();
  const Mesh m = unit_mesh("unit_square.geo", 2);
  const auto dir = fresh_dir("two_steps", comm);
  const StepData s0 = step_data(m, 0.5), s1 = step_data(m, 7.25);
  {
    ResultsWriter w(dir, m, comm);
    write(w, 0.0, s0);
    write(w, 1.5, s1);
    EXPECT_EQ(w.num_steps(), 2);
    w.close();
  }
  comm.barrier();
  const auto h5 = dir / "results.h5";
  const auto coords = read_dataset(h5, "/mesh/coordinates");
  EXPECT_EQ(coords.dims, (std::vector<std::size_t>{9, 3}));
  EXPECT_EQ(coords.values, m.coordinates);
  const auto conn = read_dataset(h5, "/mesh/connectivity");
  EXPECT_EQ(conn.dims, (std::vector<std::size_t>{4, 4}));
  EXPECT_EQ(conn.values, connectivity_of(m));
  EXPECT_EQ(read_dataset(h5, "/mesh/block_id").values, std::vector<double>(4, 0.0));
  EXPECT_EQ(read_string_attribute(h5, "/mesh", "block_names"), std::vector<std::string>{"body"});
  EXPECT_EQ(read_string_attribute(h5, "/mesh", "cell_kind"), std::vector<std::string>{"quad4"});
  EXPECT_EQ(read_dataset(h5, "/mesh/cell_source_id").values.size(), 4u);

  EXPECT_EQ(list_group(h5, "/steps"), (std::vector<std::string>{"000000", "000001"}));
  EXPECT_EQ(read_attribute(h5, "/steps/000000", "time"), 0.0);
  EXPECT_EQ(read_attribute(h5, "/steps/000001", "time"), 1.5);
  const auto stress = read_dataset(h5, "/steps/000001/stress");
  EXPECT_EQ(stress.dims, (std::vector<std::size_t>{4, 6}));
  EXPECT_EQ(stress.values, s1.stress);
  const auto u = read_dataset(h5, "/steps/000000/displacement");
  EXPECT_EQ(u.dims, (std::vector<std::size_t>{9, 3}));
  EXPECT_EQ(u.values, s0.displacement);
  const auto t = read_dataset(h5, "/steps/000001/temperature");
  EXPECT_EQ(t.dims, (std::vector<std::size_t>{9}));
  EXPECT_EQ(t.values, s1.temperature);
  EXPECT_EQ(read_dataset(h5, "/steps/000000/equivalent_plastic_strain").values, s0.eps);
  EXPECT_EQ(read_dataset(h5, "/steps/000001/liquid_fraction").values, s1.liquid);
}

TEST(ResultsWriter, XdmfIsWellFormedAndResolves) {
  const auto comm = Communicator::world();
  for (const char* geo : {"unit_square.geo", "unit_cube.geo"}) {
    const Mesh m = unit_mesh(geo, 2);
    const auto dir = fresh_dir(std::string("xdmf_") + geo, comm);
    {
      ResultsWriter w(dir, m, comm);
      write(w, 0.25, step_data(m, 1.0));
      write(w, 0.75, step_data(m, 2.0));
    }  // the destructor closes and writes the final XDMF
    comm.barrier();  // rank 0 wrote it
    const std::string xml = slurp(dir / "results.xdmf");
    EXPECT_EQ(xml_error(xml), "") << geo;
    EXPECT_FALSE(fs::exists(dir / "results.xdmf.tmp"));
    EXPECT_NE(xml.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_NE(xml.find(m.dim() == 2 ? "TopologyType=\"Quadrilateral\"" : "TopologyType=\"Hexahedron\""),
              std::string::npos);
    EXPECT_NE(xml.find("<Time Value=\"0.25\"/>"), std::string::npos);
    EXPECT_NE(xml.find("<Time Value=\"0.75\"/>"), std::string::npos);
    EXPECT_NE(xml.find("Name=\"stress_yz\""), std::string::npos);
    EXPECT_NE(xml.find("AttributeType=\"Vector\""), std::string::npos);
    // every HDF reference exists with the dimensions the XDMF declares
    const std::regex item(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">results\.h5:([^<]+)</DataItem>)re");
    int items = 0;
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), item); it != std::sregex_iterator(); ++it, ++items) {
      const auto data = read_dataset(dir / "results.h5", (*it)[2].str());
      std::string dims;
      for (std::size_t d : data.dims) {
        if (!dims.empty()) dims += ' ';
        dims += std::to_string(d);
      }
      EXPECT_EQ(dims, (*it)[1].str()) << (*it)[2].str();
    }
    // per step: connectivity, coordinates, block_id, temperature, displacement, 6 stress slabs, 2 scalars
    EXPECT_EQ(items, 2 * 13) << geo;
  }
}

TEST(ResultsWriter, NoStepsNoIndexAndSixComponentFieldsAlsoAsColumns) {
  const auto comm = Communicator::world();
  const Mesh m = unit_mesh("unit_square.geo", 2);
  const auto dir = fresh_dir("no_steps", comm);
  {
    ResultsWriter w(dir, m, comm);
  }  // closed without a step: an empty temporal collection crashes ParaView's legacy reader
  comm.barrier();
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  EXPECT_FALSE(fs::exists(dir / "results.xdmf"));
  const auto dir2 = fresh_dir("columns", comm);
  {
    ResultsWriter w(dir2, m, comm);
    write(w, 0.5, step_data(m, 1.0));
  }
  comm.barrier();
  // The 1-D component datasets hold the columns of the E × 6 one, and the index points at them.
  const auto whole = read_dataset(dir2 / "results.h5", "/steps/000000/stress");
  const char* names[] = {"xx", "yy", "zz", "yz", "xz", "xy"};
  for (int c = 0; c < 6; ++c) {
    const auto col = read_dataset(dir2 / "results.h5", std::string("/steps/000000/stress_") + names[c]);
    ASSERT_EQ(col.values.size() * 6, whole.values.size());
    for (std::size_t r = 0; r < col.values.size(); ++r) EXPECT_EQ(col.values[r], whole.values[r * 6 + c]);
  }
  const std::string xml = slurp(dir2 / "results.xdmf");
  EXPECT_EQ(xml.find("HyperSlab"), std::string::npos);
  EXPECT_NE(xml.find("results.h5:/steps/000000/stress_xy"), std::string::npos);
}

TEST(ResultsWriter, RejectsMisSizedFields) {
  const auto comm = Communicator::world();
  const Mesh m = unit_mesh("unit_square.geo", 2);
  ResultsWriter w(fresh_dir("bad_field", comm), m, comm);
  const std::vector<double> short_field(5, 0.0);
  const FieldView bad[] = {{"temperature", 1, short_field}};
  EXPECT_THROW(w.write_step(0.0, bad, {}), std::invalid_argument);
  const std::vector<double> ok(9, 0.0);
  const FieldView twice[] = {{"temperature", 1, ok}, {"temperature", 1, ok}};
  EXPECT_THROW(w.write_step(0.0, twice, {}), std::invalid_argument);
  EXPECT_EQ(w.num_steps(), 0);
}

// Each rank owns a contiguous slab of cells and of nodes, builds its local mesh (owned nodes first, then the
// ghosts its cells touch) and writes its slabs; the file must equal the serial one. On 1 rank this is the
// serial path through an explicit partition.
TEST(ResultsWriter, PartitionedSlabsMatchSerial) {
  const auto comm = Communicator::world();
  const int r = comm.rank(), size = comm.size();
  const Mesh g = unit_mesh("unit_square.geo", 4);
  const int N = g.num_nodes(), E = g.num_cells(), npc = 4;
  const int n0 = r * N / size, n1 = (r + 1) * N / size, e0 = r * E / size, e1 = (r + 1) * E / size;

  Mesh local;
  local.kind = g.kind;
  std::vector<std::int64_t> global_ids;
  std::vector<int> local_of(static_cast<std::size_t>(N), -1);
  auto add_node = [&](int gi) {
    if (local_of[gi] >= 0) return;
    local_of[gi] = static_cast<int>(global_ids.size());
    global_ids.push_back(gi);
    for (int d = 0; d < 3; ++d) local.coordinates.push_back(g.coordinates[3 * gi + d]);
    local.node_source_ids.push_back(g.node_source_ids[gi]);
  };
  for (int i = n0; i < n1; ++i) add_node(i);  // owned first
  CellBlock block{"body", 0, {}, {}};
  for (int c = e0; c < e1; ++c) {
    for (int a = 0; a < npc; ++a) {
      add_node(g.blocks[0].cells_to_nodes[c * npc + a]);
      block.cells_to_nodes.push_back(local_of[g.blocks[0].cells_to_nodes[c * npc + a]]);
    }
    block.source_ids.push_back(g.blocks[0].source_ids[c]);
  }
  local.blocks.push_back(block);

  // temperature = x + 10 y on all local nodes (owned + ghosts); a cell field = global cell index
  std::vector<double> temperature, cell_index;
  for (int i = 0; i < local.num_nodes(); ++i)
    temperature.push_back(local.coordinates[3 * i] + 10 * local.coordinates[3 * i + 1]);
  for (int c = e0; c < e1; ++c) cell_index.push_back(c);

  const auto dir = fresh_dir("partitioned", comm);
  OutputPartition part{{n0, n1 - n0}, {e0, e1 - e0}, global_ids};
  {
    ResultsWriter w(dir, local, comm, part);
    const FieldView nodes[] = {{"temperature", 1, temperature}};
    const FieldView cells[] = {{"cell_index", 1, cell_index}};
    w.write_step(2.0, nodes, cells);
    w.close();
  }
  comm.barrier();
  if (!comm.is_root()) return;
  const auto h5 = dir / "results.h5";
  EXPECT_EQ(read_dataset(h5, "/mesh/coordinates").values, g.coordinates);
  EXPECT_EQ(read_dataset(h5, "/mesh/connectivity").values, connectivity_of(g));
  std::vector<double> expected_t, expected_c;
  for (int i = 0; i < N; ++i) expected_t.push_back(g.coordinates[3 * i] + 10 * g.coordinates[3 * i + 1]);
  for (int c = 0; c < E; ++c) expected_c.push_back(c);
  EXPECT_EQ(read_dataset(h5, "/steps/000000/temperature").values, expected_t);
  EXPECT_EQ(read_dataset(h5, "/steps/000000/cell_index").values, expected_c);
  const auto ids = read_dataset(h5, "/mesh/node_source_id").values;
  for (int i = 0; i < N; ++i) EXPECT_EQ(ids[i], static_cast<double>(g.node_source_ids[i]));
}

// A parallel run's layout: every rank holds the global mesh and writes its block of rows of it
// (mesh_is_global); a field is either the rank's block or the whole field (the writer takes the block's rows).
TEST(ResultsWriter, GlobalMeshBlocksMatchSerial) {
  const auto comm = Communicator::world();
  const int r = comm.rank(), size = comm.size();
  const Mesh g = unit_mesh("unit_square.geo", 4);
  const int N = g.num_nodes(), E = g.num_cells();
  const int n0 = r * N / size, n1 = (r + 1) * N / size, e0 = r * E / size, e1 = (r + 1) * E / size;
  const StepData whole = step_data(g, 3.5);
  const std::vector<double> t_block(whole.temperature.begin() + n0, whole.temperature.begin() + n1);
  const std::vector<double> s_block(whole.stress.begin() + 6 * e0, whole.stress.begin() + 6 * e1);

  const auto dir = fresh_dir("global_mesh", comm);
  OutputPartition part{{n0, n1 - n0}, {e0, e1 - e0}, {}, true};
  {
    ResultsWriter w(dir, g, comm, part);
    const FieldView nodes[] = {{"temperature", 1, t_block}, {"displacement", 3, whole.displacement}};
    const FieldView cells[] = {{"stress", 6, s_block}, {"liquid_fraction", 1, whole.liquid}};
    w.write_step(1.0, nodes, cells);
    w.close();
  }
  comm.barrier();
  const std::vector<std::int64_t> ids(static_cast<std::size_t>(N), 0);
  EXPECT_THROW(ResultsWriter(fresh_dir("global_mesh_ids", comm), g, comm,
                             OutputPartition{part.nodes, part.cells, ids, true}),
               std::invalid_argument);
  if (!comm.is_root()) return;
  const auto h5 = dir / "results.h5";
  EXPECT_EQ(read_dataset(h5, "/mesh/coordinates").values, g.coordinates);
  EXPECT_EQ(read_dataset(h5, "/mesh/connectivity").values, connectivity_of(g));
  const auto node_ids = read_dataset(h5, "/mesh/node_source_id").values;
  for (int i = 0; i < N; ++i) EXPECT_EQ(node_ids[i], static_cast<double>(g.node_source_ids[i]));
  const auto cell_ids = read_dataset(h5, "/mesh/cell_source_id").values;
  for (int c = 0; c < E; ++c) EXPECT_EQ(cell_ids[c], static_cast<double>(g.blocks[0].source_ids[c]));
  EXPECT_EQ(read_dataset(h5, "/steps/000000/temperature").values, whole.temperature);
  EXPECT_EQ(read_dataset(h5, "/steps/000000/displacement").values, whole.displacement);
  EXPECT_EQ(read_dataset(h5, "/steps/000000/stress").values, whole.stress);
  EXPECT_EQ(read_dataset(h5, "/steps/000000/liquid_fraction").values, whole.liquid);
}

}  // namespace
}  // namespace meniscus
