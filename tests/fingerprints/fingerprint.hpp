// SPDX-License-Identifier: MIT
// Fingerprints of the shipped cases, as Laghos publishes them: a short run of each deck in cases/, and at each
// output time the step count, the last step, the energies of the audit and norms of the fields. A change that
// moves any of them beyond round-off shows up in test_fingerprints; a change that should move them regenerates
// the gold files with one command:
//   build/tests/fingerprints/update_fingerprints tests/fingerprints/gold
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace meniscus::fingerprint {

/// One shipped case cut short: its deck, the overrides that shorten it, and the output times.
struct ShortRun {
  std::string name;            ///< gold file tests/fingerprints/gold/<name>.csv
  std::filesystem::path deck;  ///< relative to the source tree
  std::vector<std::string> overrides;
  std::vector<double> times;   ///< s
};

/// Every case of cases/ (a case added there needs an entry here; test_fingerprints checks that).
std::vector<ShortRun> shipped_cases();

/// The quantities at one output time, by name, in a fixed order.
struct Row {
  std::vector<std::string> names;
  std::vector<double> values;
};

/// Runs `run` in this process (one rank) and returns one row per output time.
std::vector<Row> fingerprint(const ShortRun& run, const std::filesystem::path& source_dir);

/// CSV text: a header line of names, then one line per row with 17 significant digits.
std::string to_csv(const std::vector<Row>& rows);
std::vector<Row> from_csv(const std::string& text);

}  // namespace meniscus::fingerprint
