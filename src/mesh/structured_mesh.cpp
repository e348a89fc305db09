// SPDX-License-Identifier: MIT
#include "meniscus/mesh/structured_mesh.hpp"

#include <algorithm>
#include <string>

namespace meniscus {

Mesh make_box_mesh(const BoxSpec& s) {
  Mesh m;
  const int nx = s.cells[0], ny = s.cells[1], nz = s.dim == 3 ? s.cells[2] : 0;
  m.kind = s.dim == 2 ? CellKind::quad4 : CellKind::hex8;
  const int px = nx + 1, py = ny + 1, pz = nz + 1;
  auto id = [&](int i, int j, int k) { return (k * py + j) * px + i; };
  for (int k = 0; k < pz; ++k)
    for (int j = 0; j < py; ++j)
      for (int i = 0; i < px; ++i) {
        m.coordinates.push_back(s.origin[0] + s.length[0] * i / nx);
        m.coordinates.push_back(s.origin[1] + s.length[1] * j / ny);
        m.coordinates.push_back(s.dim == 3 ? s.origin[2] + s.length[2] * k / nz : 0.0);
        m.node_source_ids.push_back(static_cast<std::int64_t>(m.node_source_ids.size()) + 1);
      }
  CellBlock body;
  body.name = "body";
  const int kz = s.dim == 3 ? nz : 1;
  for (int k = 0; k < kz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int base[4] = {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k)};
        for (int a : base) body.cells_to_nodes.push_back(a);
        if (s.dim == 3)
          for (int a = 0; a < 4; ++a) body.cells_to_nodes.push_back(base[a] + px * py);
        body.source_ids.push_back(static_cast<std::int64_t>(body.source_ids.size()) + 1);
      }
  m.blocks.push_back(std::move(body));
  auto cell = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };

  // Facets with outward orientation. 2D edge (a,b): outward normal (dy, −dx). 3D face: counter-clockwise seen
  // from outside.
  auto add_set = [&](const std::string& name) -> FacetSet& {
    m.facet_sets.push_back(FacetSet{name, {}, {}});
    return m.facet_sets.back();
  };
  if (s.dim == 2) {
    FacetSet& ymin = add_set("ymin");
    for (int i = 0; i < nx; ++i) { ymin.facets_to_nodes.insert(ymin.facets_to_nodes.end(), {id(i, 0, 0), id(i + 1, 0, 0)}); ymin.facets_to_cells.push_back(cell(i, 0, 0)); }
    FacetSet& ymax = add_set("ymax");
    for (int i = 0; i < nx; ++i) { ymax.facets_to_nodes.insert(ymax.facets_to_nodes.end(), {id(i + 1, ny, 0), id(i, ny, 0)}); ymax.facets_to_cells.push_back(cell(i, ny - 1, 0)); }
    FacetSet& xmin = add_set("xmin");
    for (int j = 0; j < ny; ++j) { xmin.facets_to_nodes.insert(xmin.facets_to_nodes.end(), {id(0, j + 1, 0), id(0, j, 0)}); xmin.facets_to_cells.push_back(cell(0, j, 0)); }
    FacetSet& xmax = add_set("xmax");
    for (int j = 0; j < ny; ++j) { xmax.facets_to_nodes.insert(xmax.facets_to_nodes.end(), {id(nx, j, 0), id(nx, j + 1, 0)}); xmax.facets_to_cells.push_back(cell(nx - 1, j, 0)); }
  } else {
    FacetSet& xmin = add_set("xmin");
    for (int k = 0; k < nz; ++k) for (int j = 0; j < ny; ++j) { xmin.facets_to_nodes.insert(xmin.facets_to_nodes.end(), {id(0, j, k), id(0, j, k + 1), id(0, j + 1, k + 1), id(0, j + 1, k)}); xmin.facets_to_cells.push_back(cell(0, j, k)); }
    FacetSet& xmax = add_set("xmax");
    for (int k = 0; k < nz; ++k) for (int j = 0; j < ny; ++j) { xmax.facets_to_nodes.insert(xmax.facets_to_nodes.end(), {id(nx, j, k), id(nx, j + 1, k), id(nx, j + 1, k + 1), id(nx, j, k + 1)}); xmax.facets_to_cells.push_back(cell(nx - 1, j, k)); }
    FacetSet& ymin = add_set("ymin");
    for (int k = 0; k < nz; ++k) for (int i = 0; i < nx; ++i) { ymin.facets_to_nodes.insert(ymin.facets_to_nodes.end(), {id(i, 0, k), id(i + 1, 0, k), id(i + 1, 0, k + 1), id(i, 0, k + 1)}); ymin.facets_to_cells.push_back(cell(i, 0, k)); }
    FacetSet& ymax = add_set("ymax");
    for (int k = 0; k < nz; ++k) for (int i = 0; i < nx; ++i) { ymax.facets_to_nodes.insert(ymax.facets_to_nodes.end(), {id(i, ny, k), id(i, ny, k + 1), id(i + 1, ny, k + 1), id(i + 1, ny, k)}); ymax.facets_to_cells.push_back(cell(i, ny - 1, k)); }
    FacetSet& zmin = add_set("zmin");
    for (int j = 0; j < ny; ++j) for (int i = 0; i < nx; ++i) { zmin.facets_to_nodes.insert(zmin.facets_to_nodes.end(), {id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0)}); zmin.facets_to_cells.push_back(cell(i, j, 0)); }
    FacetSet& zmax = add_set("zmax");
    for (int j = 0; j < ny; ++j) for (int i = 0; i < nx; ++i) { zmax.facets_to_nodes.insert(zmax.facets_to_nodes.end(), {id(i, j, nz), id(i + 1, j, nz), id(i + 1, j + 1, nz), id(i, j + 1, nz)}); zmax.facets_to_cells.push_back(cell(i, j, nz - 1)); }
  }
  for (const auto& fs : m.facet_sets) {
    NodeSet ns{fs.name, fs.facets_to_nodes};
    std::sort(ns.nodes.begin(), ns.nodes.end());
    ns.nodes.erase(std::unique(ns.nodes.begin(), ns.nodes.end()), ns.nodes.end());
    m.node_sets.push_back(std::move(ns));
  }
  m.node_sets.push_back(NodeSet{"origin", {0}});
  return m;
}

}  // namespace meniscus
