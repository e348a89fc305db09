// SPDX-License-Identifier: MIT
// The strict .msh reading of msh_check.hpp. The layouts are those of the gmsh reference manual, "MSH file format"
// (version 4.1 and the legacy 2.2): a line-based reader with one record per line, whose counts are checked against
// the lines that are there before anything is stored, so that no count can make it allocate more than the file.
#include "meniscus/mesh/msh_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "meniscus/core/error.hpp"

namespace meniscus {
namespace {

constexpr std::int64_t max_tag = (std::int64_t{1} << 31) - 1;
constexpr std::size_t max_name = 256;

/// Nodes and dimension of gmsh element types 1–19 (gmsh manual, "MSH file format"); 0 nodes: not a type.
struct ElementType {
  int nodes, dim;
};
constexpr std::array<ElementType, 20> element_types = {{{0, 0},  {2, 1},  {3, 2},  {4, 2},  {4, 3},
                                                         {8, 3},  {6, 3},  {5, 3},  {3, 1},  {6, 2},
                                                         {9, 2},  {10, 3}, {27, 3}, {18, 3}, {14, 3},
                                                         {1, 0},  {8, 2},  {20, 3}, {15, 3}, {13, 3}}};

class Reader {
 public:
  Reader(std::string_view text, std::string name) : name_(std::move(name)) {
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      start = end + 1;
    }
  }

  [[noreturn]] void fail(std::string_view what) const {
    throw InputError(fmt::format("{}:{}: {}{}{}", name_, line_no_, section_, section_.empty() ? "" : ": ", what));
  }
  bool at_end() {
    while (next_ < lines_.size() && blank(lines_[next_])) ++next_;
    return next_ >= lines_.size();
  }
  /// Lines left: a bound on how many records a count may announce.
  std::size_t lines_left() const { return lines_.size() - next_; }
  /// The next non-blank line, split on blanks.
  std::vector<std::string_view> record(const char* what) {
    if (at_end()) fail(fmt::format("the file ends where {} should follow", what));
    line_no_ = next_ + 1;
    const std::string_view line = lines_[next_++];
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_blank(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !is_blank(line[j])) ++j;
      if (j > i) tokens.push_back(line.substr(i, j - i));
      i = j;
    }
    return tokens;
  }
  /// A record of exactly n tokens.
  std::vector<std::string_view> record(std::size_t n, const char* what) {
    auto t = record(what);
    if (t.size() != n) fail(fmt::format("{}: expected {} values, got {}", what, n, t.size()));
    return t;
  }
  std::string_view line_text() const { return lines_[line_no_ - 1]; }
  void set_section(std::string s) { section_ = std::move(s); }

  std::int64_t integer(std::string_view t, const char* what, std::int64_t lo, std::int64_t hi) const {
    std::int64_t v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size()) fail(fmt::format("{}: '{}' is not an integer", what, t));
    if (v < lo || v > hi) fail(fmt::format("{}: {} is outside [{}, {}]", what, v, lo, hi));
    return v;
  }
  /// A count of records that must fit in the lines left (each takes at least `lines_each` lines).
  std::int64_t count(std::string_view t, const char* what, std::size_t lines_each = 1) const {
    const std::int64_t n = integer(t, what, 0, max_tag);
    if (static_cast<std::uint64_t>(n) * lines_each > lines_left())
      fail(fmt::format("{} {} is more than the {} lines left in the file", what, n, lines_left()));
    return n;
  }
  double real(std::string_view t, const char* what) const {
    double v = 0.0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v))
      fail(fmt::format("{}: '{}' is not a finite number", what, t));
    return v;
  }

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  static bool blank(std::string_view l) { return std::all_of(l.begin(), l.end(), is_blank); }

  std::string name_, section_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0, line_no_ = 0;
};

/// What the sections define, for the references of later ones.
struct Defined {
  bool entities = false;
  std::array<std::set<std::int64_t>, 4> entity;  ///< per dimension
  std::vector<std::int64_t> nodes;               ///< sorted
  bool has(std::int64_t node) const { return std::binary_search(nodes.begin(), nodes.end(), node); }
};

void expect_end(Reader& r, std::string_view section) {
  const auto t = r.record("the section's end");
  if (t.size() != 1 || t[0] != fmt::format("$End{}", section))
    r.fail(fmt::format("expected $End{}, got '{}'", section, r.line_text()));
}

void physical_names(Reader& r) {
  const std::int64_t n = r.count(r.record(1, "number of names")[0], "number of names");
  std::set<std::pair<std::int64_t, std::int64_t>> seen;
  for (std::int64_t k = 0; k < n; ++k) {
    const auto t = r.record("a physical name");
    if (t.size() < 3) r.fail("expected: dimension tag \"name\"");
    const std::int64_t dim = r.integer(t[0], "dimension", 0, 3), tag = r.integer(t[1], "physical tag", 1, max_tag);
    if (!seen.insert({dim, tag}).second) r.fail(fmt::format("physical group ({}, {}) named twice", dim, tag));
    // The name is the rest of the line between double quotes, without quotes inside.
    const std::string_view line = r.line_text();
    const std::size_t open = line.find('"'), close = line.rfind('"');
    if (open == std::string_view::npos || close == open || line.find('"', open + 1) != close ||
        line.substr(close + 1).find_first_not_of(" \t") != std::string_view::npos)
      r.fail("the name must be one double-quoted string at the end of the line");
    if (close - open - 1 > max_name) r.fail(fmt::format("a name longer than {} characters", max_name));
  }
}

void entities(Reader& r, Defined& d) {
  const auto head = r.record(4, "numbers of points, curves, surfaces, volumes");
  std::array<std::int64_t, 4> n{};
  for (int dim = 0; dim < 4; ++dim) n[dim] = r.count(head[dim], "number of entities");
  if (static_cast<std::uint64_t>(n[0] + n[1] + n[2] + n[3]) > r.lines_left()) r.fail("more entities than lines");
  for (int dim = 0; dim < 4; ++dim) {
    for (std::int64_t k = 0; k < n[dim]; ++k) {
      const auto t = r.record("an entity");
      const std::size_t coords = dim == 0 ? 3 : 6;  // a point's position, else its bounding box
      if (t.size() < 1 + coords + 1) r.fail("an entity record is too short");
      const std::int64_t tag = r.integer(t[0], "entity tag", 1, max_tag);
      if (!d.entity[dim].insert(tag).second) r.fail(fmt::format("entity ({}, {}) defined twice", dim, tag));
      for (std::size_t c = 1; c <= coords; ++c) r.real(t[c], "entity coordinate");
      std::size_t i = 1 + coords;
      const std::int64_t phys = r.integer(t[i++], "number of physical tags", 0, 1024);
      if (t.size() < i + static_cast<std::size_t>(phys)) r.fail("fewer physical tags than announced");
      for (std::int64_t p = 0; p < phys; ++p) r.integer(t[i++], "physical tag", -max_tag, max_tag);
      if (dim == 0) {
        if (i != t.size()) r.fail("a point record is too long");
        continue;
      }
      if (i >= t.size()) r.fail("the number of bounding entities is missing");
      const std::int64_t bounds = r.integer(t[i++], "number of bounding entities", 0, 1 << 20);
      if (t.size() != i + static_cast<std::size_t>(bounds)) r.fail("the bounding entities do not match their number");
      for (std::int64_t b = 0; b < bounds; ++b) {
        const std::int64_t bt = r.integer(t[i++], "bounding entity", -max_tag, max_tag);
        if (bt == 0 || !d.entity[dim - 1].count(bt < 0 ? -bt : bt))
          r.fail(fmt::format("entity ({}, {}) is bounded by ({}, {}), which is not defined", dim, tag, dim - 1, bt));
      }
    }
  }
  d.entities = true;
}

void check_entity(Reader& r, const Defined& d, std::int64_t dim, std::int64_t tag) {
  if (d.entities && !d.entity[dim].count(tag))
    r.fail(fmt::format("entity ({}, {}) is not defined in $Entities", dim, tag));
}

/// Tag bookkeeping shared by nodes and elements: unique, and the header's minimum and maximum.
struct Tags {
  std::vector<std::int64_t> all;
  void finish(Reader& r, const char* what, std::int64_t lo, std::int64_t hi) {
    std::sort(all.begin(), all.end());
    if (std::adjacent_find(all.begin(), all.end()) != all.end()) r.fail(fmt::format("a {} tag is used twice", what));
    if (!all.empty() && (all.front() != lo || all.back() != hi))
      r.fail(fmt::format("the {} tags run from {} to {}, the header says {} to {}", what, all.front(), all.back(), lo, hi));
  }
};

void nodes_41(Reader& r, Defined& d) {
  const auto head = r.record(4, "numEntityBlocks numNodes minNodeTag maxNodeTag");
  const std::int64_t blocks = r.count(head[0], "number of node blocks");
  const std::int64_t total = r.count(head[1], "number of nodes", 2);
  const std::int64_t lo = r.integer(head[2], "minimum node tag", 0, max_tag), hi = r.integer(head[3], "maximum node tag", 0, max_tag);
  Tags tags;
  std::int64_t seen = 0;
  for (std::int64_t b = 0; b < blocks; ++b) {
    const auto t = r.record(4, "entityDim entityTag parametric numNodesInBlock");
    const std::int64_t dim = r.integer(t[0], "entity dimension", 0, 3);
    check_entity(r, d, dim, r.integer(t[1], "entity tag", 1, max_tag));
    const std::int64_t parametric = r.integer(t[2], "parametric", 0, 1);
    if (parametric == 1 && (dim == 0 || dim == 3)) r.fail("parametric coordinates on a point or a volume");
    const std::int64_t n = r.count(t[3], "number of nodes in the block", 2);
    if (seen + n > total) r.fail("the blocks hold more nodes than the header says");
    seen += n;
    for (std::int64_t k = 0; k < n; ++k) tags.all.push_back(r.integer(r.record(1, "a node tag")[0], "node tag", 1, max_tag));
    const std::size_t width = 3 + static_cast<std::size_t>(parametric * dim);
    for (std::int64_t k = 0; k < n; ++k)
      for (const auto& c : r.record(width, "node coordinates")) r.real(c, "node coordinate");
  }
  if (seen != total) r.fail(fmt::format("the blocks hold {} nodes, the header says {}", seen, total));
  tags.finish(r, "node", lo, hi);
  d.nodes = std::move(tags.all);
}

void elements_41(Reader& r, const Defined& d) {
  const auto head = r.record(4, "numEntityBlocks numElements minElementTag maxElementTag");
  const std::int64_t blocks = r.count(head[0], "number of element blocks");
  const std::int64_t total = r.count(head[1], "number of elements");
  const std::int64_t lo = r.integer(head[2], "minimum element tag", 0, max_tag);
  const std::int64_t hi = r.integer(head[3], "maximum element tag", 0, max_tag);
  Tags tags;
  std::int64_t seen = 0;
  for (std::int64_t b = 0; b < blocks; ++b) {
    const auto t = r.record(4, "entityDim entityTag elementType numElementsInBlock");
    const std::int64_t dim = r.integer(t[0], "entity dimension", 0, 3);
    check_entity(r, d, dim, r.integer(t[1], "entity tag", 1, max_tag));
    const std::int64_t type = r.integer(t[2], "element type", 1, static_cast<std::int64_t>(element_types.size()) - 1);
    if (element_types[type].dim != dim)
      r.fail(fmt::format("element type {} is {}-dimensional, in a block of dimension {}", type, element_types[type].dim, dim));
    const std::int64_t n = r.count(t[3], "number of elements in the block");
    if (seen + n > total) r.fail("the blocks hold more elements than the header says");
    seen += n;
    const std::size_t width = 1 + static_cast<std::size_t>(element_types[type].nodes);
    for (std::int64_t k = 0; k < n; ++k) {
      const auto e = r.record(width, "an element: tag and nodes");
      tags.all.push_back(r.integer(e[0], "element tag", 1, max_tag));
      for (std::size_t a = 1; a < width; ++a) {
        const std::int64_t node = r.integer(e[a], "node tag", 1, max_tag);
        if (!d.has(node)) r.fail(fmt::format("element {} refers to node {}, which $Nodes does not define", e[0], node));
      }
    }
  }
  if (seen != total) r.fail(fmt::format("the blocks hold {} elements, the header says {}", seen, total));
  tags.finish(r, "element", lo, hi);
}

void nodes_22(Reader& r, Defined& d) {
  const std::int64_t n = r.count(r.record(1, "number of nodes")[0], "number of nodes");
  Tags tags;
  for (std::int64_t k = 0; k < n; ++k) {
    const auto t = r.record(4, "node: tag x y z");
    tags.all.push_back(r.integer(t[0], "node tag", 1, max_tag));
    for (int c = 1; c < 4; ++c) r.real(t[c], "node coordinate");
  }
  std::sort(tags.all.begin(), tags.all.end());
  if (std::adjacent_find(tags.all.begin(), tags.all.end()) != tags.all.end()) r.fail("a node tag is used twice");
  d.nodes = std::move(tags.all);
}

void elements_22(Reader& r, const Defined& d) {
  const std::int64_t n = r.count(r.record(1, "number of elements")[0], "number of elements");
  std::vector<std::int64_t> tags;
  for (std::int64_t k = 0; k < n; ++k) {
    const auto t = r.record("an element: tag type ntags tags... nodes...");
    if (t.size() < 3) r.fail("an element record is too short");
    tags.push_back(r.integer(t[0], "element tag", 1, max_tag));
    const std::int64_t type = r.integer(t[1], "element type", 1, static_cast<std::int64_t>(element_types.size()) - 1);
    const std::int64_t ntags = r.integer(t[2], "number of tags", 0, 64);
    const std::size_t width = 3 + static_cast<std::size_t>(ntags + element_types[type].nodes);
    if (t.size() != width) r.fail(fmt::format("element {}: expected {} values, got {}", t[0], width, t.size()));
    for (std::size_t i = 3; i < 3 + static_cast<std::size_t>(ntags); ++i) r.integer(t[i], "element tag value", -max_tag, max_tag);
    for (std::size_t i = 3 + static_cast<std::size_t>(ntags); i < width; ++i) {
      const std::int64_t node = r.integer(t[i], "node tag", 1, max_tag);
      if (!d.has(node)) r.fail(fmt::format("element {} refers to node {}, which $Nodes does not define", t[0], node));
    }
  }
  std::sort(tags.begin(), tags.end());
  if (std::adjacent_find(tags.begin(), tags.end()) != tags.end()) r.fail("an element tag is used twice");
}

}  // namespace

void check_msh_text(std::string_view text, const std::string& name) {
  Reader r(text, name);
  r.set_section("$MeshFormat");
  const auto first = r.record("$MeshFormat");
  if (first.size() != 1 || first[0] != "$MeshFormat") r.fail("a .msh file starts with $MeshFormat");
  const auto format = r.record(3, "version file-type data-size");
  if (format[0] != "4.1" && format[0] != "2.2")
    r.fail(fmt::format("MSH version {}: only 4.1 and 2.2 are read (gmsh -format msh41)", format[0]));
  const bool v4 = format[0] == "4.1";
  if (r.integer(format[1], "file type", 0, 1) == 1)
    r.fail("a binary .msh file: write the mesh as ASCII (gmsh's default, without -bin or Mesh.Binary)");
  r.integer(format[2], "data size", 8, 8);
  expect_end(r, "MeshFormat");

  Defined d;
  std::set<std::string> done;
  while (!r.at_end()) {
    r.set_section("");
    const auto t = r.record("a section");
    if (t.size() != 1 || t[0].size() < 2 || t[0][0] != '$') r.fail(fmt::format("expected a $Section, got '{}'", r.line_text()));
    const std::string section(t[0].substr(1));
    r.set_section("$" + section);
    if (section.starts_with("End")) r.fail("an end without its section");
    if (!done.insert(section).second) r.fail("the section appears twice");
    if (section == "PhysicalNames") {
      physical_names(r);
    } else if (section == "Entities" && v4) {
      if (done.count("Nodes")) r.fail("$Entities must come before $Nodes");
      entities(r, d);
    } else if (section == "Nodes") {
      if (v4 && !d.entities) r.fail("a 4.1 file needs $Entities before $Nodes");
      v4 ? nodes_41(r, d) : nodes_22(r, d);
    } else if (section == "Elements") {
      if (!done.count("Nodes")) r.fail("$Elements must come after $Nodes");
      v4 ? elements_41(r, d) : elements_22(r, d);
    } else if (section == "MeshFormat" || section == "Entities" || section == "PartitionedEntities" ||
               section == "Periodic" || section == "GhostElements" || section == "Parametrizations" ||
               section == "NodeData" || section == "ElementData" || section == "ElementNodeData" ||
               section == "InterpolationScheme") {
      r.fail("this section is not read by Meniscus (a mesh needs $MeshFormat, $PhysicalNames, $Entities, $Nodes, "
             "$Elements)");
    } else {  // unknown to gmsh as well: skipped up to its end, as gmsh does
      while (true) {
        const auto line = r.record("the end of the section");
        if (line.size() == 1 && line[0] == "$End" + section) break;
      }
      continue;
    }
    expect_end(r, section);
  }
  r.set_section("");
  if (!done.count("Nodes") || !done.count("Elements")) r.fail("the file has no $Nodes or no $Elements section");
}

void check_msh_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the mesh file", file.string()));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  check_msh_text(text, file.string());
}

}  // namespace meniscus
