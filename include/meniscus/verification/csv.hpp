// SPDX-License-Identifier: MIT
// Minimal CSV writer for reference solutions: one header line of column names, then one row per sample, numbers
// with 10 significant digits (well below any FE error the references are compared against).
#pragma once
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace meniscus {

struct CsvColumn {
  std::string_view name;         ///< header entry, with its unit (e.g. "x_mm")
  std::span<const double> values;
};

/// Writes the columns side by side. Throws InputError if they differ in length or a name holds ',' or a newline.
void write_csv(std::ostream& out, std::span<const CsvColumn> columns);

/// Same, to a file; throws InputError naming the file if it cannot be written.
void write_csv_file(const std::string& path, std::span<const CsvColumn> columns);

}  // namespace meniscus
