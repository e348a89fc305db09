// SPDX-License-Identifier: MIT
// Checkpoint identity: mesh hash and the model part of the deck, and what differs between two (see the header).
#include "meniscus/solver/checkpoint_identity.hpp"

#include <fmt/format.h>

#include <cstring>
#include <map>
#include <sstream>

#include "meniscus/input/parse_deck.hpp"

namespace meniscus {
namespace {

/// Sections whose keys a restart may change (the step definition), not the model.
bool free_to_change(const std::string& section) {
  return section == "time" || section == "parallel" || section.rfind("output", 0) == 0;
}

/// "section.key" → the whole line, for every key of the model sections of a resolved deck. Arrays of tables
/// are numbered as in the deck: contact[0], block[1].
std::map<std::string, std::string> model_keys(const std::string& text) {
  std::map<std::string, std::string> keys;
  std::map<std::string, int> counts;
  std::string section;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("[[", 0) == 0) {
      const std::string name = line.substr(2, line.find("]]") - 2);
      section = fmt::format("{}[{}]", name, counts[name]++);
      continue;
    }
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq);
    if (section == "mesh" && key == "file") continue;  // the same mesh may have moved
    std::string value = line.substr(eq + 3);
    const auto unit = value.rfind(" # ");  // describe_deck's unit comment
    if (unit != std::string::npos && value.find('"', unit) == std::string::npos) value.erase(unit);
    value.erase(value.find_last_not_of(' ') + 1);
    keys[section.empty() ? key : section + "." + key] = value;
  }
  return keys;
}

std::string shorten(const std::string& s) { return s.size() > 60 ? s.substr(0, 57) + "..." : s; }

}  // namespace

std::string CheckpointIdentity::serialize() const {
  return fmt::format("run_id {}\nmesh {:016x} {} {}\n", run_id.empty() ? "-" : run_id, mesh_hash, nodes, cells) + model;
}

CheckpointIdentity CheckpointIdentity::parse(const std::string& text) {
  CheckpointIdentity id;
  std::istringstream in(text);
  std::string word, hash;
  in >> word >> id.run_id >> word >> hash >> id.nodes >> id.cells;
  if (id.run_id == "-") id.run_id.clear();
  id.mesh_hash = std::stoull(hash, nullptr, 16);
  std::getline(in, word);  // the end of the mesh line
  std::stringstream rest;
  rest << in.rdbuf();
  id.model = rest.str();
  return id;
}

std::uint64_t mesh_hash(const Mesh& mesh) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  auto add = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  add(mesh.coordinates.data(), mesh.coordinates.size() * sizeof(double));
  for (const CellBlock& b : mesh.blocks) {
    add(b.name.data(), b.name.size());
    add(b.cells_to_nodes.data(), b.cells_to_nodes.size() * sizeof(std::int32_t));
  }
  return h;
}

CheckpointIdentity checkpoint_identity(const Deck& deck, const Mesh& mesh, const std::string& run_id) {
  CheckpointIdentity id;
  id.run_id = run_id;
  id.mesh_hash = mesh_hash(mesh);
  id.nodes = mesh.num_nodes();
  id.cells = mesh.num_cells();
  // The resolved deck without the sections a restart may change.
  std::string model, section;
  std::istringstream in(describe_deck(deck));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') section = line.substr(line.rfind('[') + 1, line.find(']') - line.rfind('[') - 1);
    if (!free_to_change(section)) model += line + "\n";
  }
  id.model = model;
  return id;
}

std::string describe_mismatch(const CheckpointIdentity& saved, const CheckpointIdentity& now) {
  if (saved.mesh_hash != now.mesh_hash || saved.nodes != now.nodes || saved.cells != now.cells)
    return fmt::format("the mesh differs: the checkpoint's has {} nodes and {} cells (hash {:016x}), this run's {} "
                       "nodes and {} cells (hash {:016x})",
                       saved.nodes, saved.cells, saved.mesh_hash, now.nodes, now.cells, now.mesh_hash);
  const auto a = model_keys(saved.model), b = model_keys(now.model);
  std::vector<std::string> differ;
  std::string first;
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end() || it->second != v) {
      if (differ.empty())
        first = fmt::format("{}: checkpoint {}, now {}", k, shorten(v), it == b.end() ? "absent" : shorten(it->second));
      differ.push_back(k);
    }
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) {
      if (differ.empty()) first = fmt::format("{}: checkpoint absent, now {}", k, shorten(v));
      differ.push_back(k);
    }
  if (differ.empty()) return {};
  std::string list;
  for (std::size_t i = 0; i < differ.size() && i < 8; ++i) list += (i ? ", " : "") + differ[i];
  if (differ.size() > 8) list += fmt::format(" and {} more", differ.size() - 8);
  return fmt::format("the deck differs in {} key{}: {} ({}); a restart may change only [time], [output] and "
                     "[parallel]",
                     differ.size(), differ.size() == 1 ? "" : "s", list, first);
}

}  // namespace meniscus
