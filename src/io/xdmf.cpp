// SPDX-License-Identifier: MIT
// XDMF 3 text for a temporal collection over results.h5 (see xdmf.hpp).
#include "meniscus/io/xdmf.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace meniscus {
namespace {

std::string hdf_item(const XdmfMesh& m, std::int64_t rows, int components, const char* type, int precision,
                     const std::string& path) {
  const std::string dims = components == 1 ? fmt::format("{}", rows) : fmt::format("{} {}", rows, components);
  return fmt::format(R"(<DataItem Dimensions="{}" NumberType="{}" Precision="{}" Format="HDF">{}:{}</DataItem>)",
                     dims, type, precision, m.h5_name, path);
}

void write_attribute(std::ostream& out, const XdmfMesh& m, const std::string& group,
                     const ResultsWriter::FieldInfo& f) {
  const char* center = f.on_cells ? "Cell" : "Node";
  const std::int64_t rows = f.on_cells ? m.cells : m.nodes;
  const std::string path = group + "/" + f.name;
  constexpr const char* indent = "        ";
  if (f.components == 6) {  // one Scalar per Voigt component, each its own 1-D dataset (results_writer.cpp)
    for (const std::string& name : component_names(f.name, 6))
      out << indent << fmt::format(R"(<Attribute Name="{}" AttributeType="Scalar" Center="{}">)", name, center)
          << "\n" << indent << "  " << hdf_item(m, rows, 1, "Float", 8, group + "/" + name) << "\n"
          << indent << "</Attribute>\n";
    return;
  }
  const char* type = f.components == 1 ? "Scalar" : f.components == 3 ? "Vector" : "Matrix";
  out << indent << fmt::format(R"(<Attribute Name="{}" AttributeType="{}" Center="{}">)", f.name, type, center)
      << "\n" << indent << "  " << hdf_item(m, rows, f.components, "Float", 8, path) << "\n"
      << indent << "</Attribute>\n";
}

}  // namespace

void write_xdmf_file(const std::filesystem::path& file, const XdmfMesh& m,
                     const std::vector<ResultsWriter::StepInfo>& steps) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    const int npc = nodes_per_cell(m.kind);
    const char* topology = m.kind == CellKind::quad4 ? "Quadrilateral" : "Hexahedron";
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
        << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
        << "  <Domain>\n"
        << "    <Grid Name=\"meniscus\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& s : steps) {
      out << fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", s.group.substr(s.group.rfind('/') + 1))
          << fmt::format("        <Time Value=\"{:.17g}\"/>\n", s.time)
          << fmt::format("        <Topology TopologyType=\"{}\" NumberOfElements=\"{}\" NodesPerElement=\"{}\">\n",
                         topology, m.cells, npc)
          << "          " << hdf_item(m, m.cells, npc, "Int", 8, "/mesh/connectivity") << "\n"
          << "        </Topology>\n"
          << "        <Geometry GeometryType=\"XYZ\">\n"
          << "          " << hdf_item(m, m.nodes, 3, "Float", 8, "/mesh/coordinates") << "\n"
          << "        </Geometry>\n"
          << "        <Attribute Name=\"block_id\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
          << "          " << hdf_item(m, m.cells, 1, "Int", 4, "/mesh/block_id") << "\n"
          << "        </Attribute>\n";
      for (const auto& f : s.fields) write_attribute(out, m, s.group, f);
      out << "      </Grid>\n";
    }
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace meniscus
