// SPDX-License-Identifier: MIT
// XDMF 3 text for a temporal collection over results.h5 (see xdmf.hpp).
#include "meniscus/io/xdmf.hpp"

#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

#include "meniscus/io/durable_file.hpp"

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
  if (f.components == 6) {  // one Scalar per Voigt component, cut out of the rows × 6 dataset
    const char* names[] = {"xx", "yy", "zz", "yz", "xz", "xy"};
    for (int c = 0; c < 6; ++c) {
      out << indent
          << fmt::format(R"(<Attribute Name="{}_{}" AttributeType="Scalar" Center="{}">)", f.name, names[c], center)
          << "\n" << indent << fmt::format(R"(  <DataItem ItemType="HyperSlab" Dimensions="{} 1" Type="HyperSlab">)", rows)
          << "\n" << indent << fmt::format(R"(    <DataItem Dimensions="3 2" Format="XML">0 {} 1 1 {} 1</DataItem>)", c, rows)
          << "\n" << indent << "    " << hdf_item(m, rows, 6, "Float", 8, path) << "\n"
          << indent << "  </DataItem>\n" << indent << "</Attribute>\n";
    }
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
  std::ostringstream out;
  {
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
  }
  write_file_atomically(file, out.str());
}

}  // namespace meniscus
