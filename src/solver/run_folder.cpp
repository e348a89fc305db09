// SPDX-License-Identifier: MIT
// Resolved deck, run identity and probe-file bookkeeping of an output folder (see run_folder.hpp).
#include "meniscus/solver/run_folder.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <vector>

#include "meniscus/core/error.hpp"
#include "meniscus/input/parse_deck.hpp"

namespace meniscus {

std::string new_run_id() {
  std::random_device rd;
  const auto now = static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
  const std::uint64_t id = (static_cast<std::uint64_t>(rd()) << 32 ^ rd()) ^ now;
  return fmt::format("{:016x}", id);
}

std::string summary_run_id(const std::filesystem::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  if (std::regex_search(s, m, std::regex("\"run_id\": \"([0-9a-f]*)\""))) return m[1];
  return {};
}

void write_resolved_deck(const Deck& deck, const std::filesystem::path& dir) {
  std::ofstream(dir / "deck.resolved.toml") << describe_deck(deck, dir);
}

void write_running_summary(const std::filesystem::path& dir, const std::string& run_id) {
  std::ofstream(dir / "summary.json") << fmt::format("{{\n  \"status\": \"running\",\n  \"run_id\": \"{}\"\n}}\n", run_id);
}

void check_restart(const std::filesystem::path& dir, const std::string& checkpoint_run, double checkpoint_time,
                   const Deck& deck, double stop_time) {
  const std::filesystem::path checkpoint = dir / "checkpoint.bin";
  // A checkpoint older than the folder's last run (a reused folder) belongs to other results.
  const std::string folder_run = summary_run_id(dir);
  if (!folder_run.empty() && folder_run != checkpoint_run)
    throw InputError(fmt::format(
        "{}: is stale: it was written by run {}, but {} holds the results of a later run {} (summary.json) that "
        "wrote no checkpoint; rerun, or restart from a folder whose last run wrote its checkpoint",
        checkpoint.string(), checkpoint_run, dir.string(), folder_run));
  if (deck.time.end_time <= checkpoint_time * (1.0 + 1e-12))
    throw InputError(fmt::format("{}: time.end = {} s is not after the checkpoint time {} s of {}: nothing to run",
                                 deck.sources.at("time.end").str(), deck.time.end_time, checkpoint_time,
                                 checkpoint.string()));
  if (stop_time > 0.0 && stop_time <= checkpoint_time)
    throw InputError(fmt::format("--stop-time {} s is not after the checkpoint time {} s of {}", stop_time,
                                 checkpoint_time, dir.string()));
}

void trim_probe_files(const std::filesystem::path& dir, int first_index, double time) {
  namespace fs = std::filesystem;
  const fs::path probes = dir / "probes";
  std::error_code ec;
  if (!fs::is_directory(probes, ec)) return;
  const std::regex frame(R"((.+)_([0-9]{6})\.csv)");
  std::vector<fs::path> series;
  for (const auto& e : fs::directory_iterator(probes, ec)) {
    const std::string name = e.path().filename().string();
    std::smatch m;
    if (std::regex_match(name, m, frame) && std::stoi(m[2]) >= first_index) {
      fs::remove(e.path(), ec);
    } else if (name == "times.csv" || name.ends_with("_fronts.csv")) {
      series.push_back(e.path());
    }
  }
  // The time series keep their header and the rows up to `time` (column 1 of times.csv, 0 of the fronts).
  for (const fs::path& f : series) {
    if (first_index == 0) {
      fs::remove(f, ec);
      continue;
    }
    std::ifstream in(f);
    std::string header, line, kept;
    std::getline(in, header);
    const bool times_csv = f.filename() == "times.csv";
    while (std::getline(in, line)) {
      const auto comma = line.find(',');
      const double t = std::stod(times_csv ? line.substr(comma + 1) : line.substr(0, comma));
      const int index = times_csv ? std::stoi(line.substr(0, comma)) : 0;
      if (times_csv ? index < first_index : t <= time * (1.0 + 1e-12)) kept += line + "\n";
    }
    in.close();
    std::ofstream(f) << header << "\n" << kept;
  }
}

}  // namespace meniscus
