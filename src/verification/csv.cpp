// SPDX-License-Identifier: MIT
// CSV writer for reference solutions (see the header).
#include "meniscus/verification/csv.hpp"

#include <fmt/format.h>

#include <fstream>

#include "meniscus/core/error.hpp"

namespace meniscus {

void write_csv(std::ostream& out, std::span<const CsvColumn> columns) {
  if (columns.empty()) throw InputError("write_csv: no columns");
  const std::size_t rows = columns.front().values.size();
  for (const CsvColumn& c : columns) {
    if (c.name.find_first_of(",\n\r") != std::string_view::npos) {
      throw InputError(fmt::format("write_csv: column name '{}' contains a separator", c.name));
    }
    if (c.values.size() != rows) {
      throw InputError(fmt::format("write_csv: column '{}' has {} values, column '{}' has {}", c.name,
                                   c.values.size(), columns.front().name, rows));
    }
  }
  std::string line;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    line += (j ? "," : "");
    line += columns[j].name;
  }
  out << line << '\n';
  for (std::size_t i = 0; i < rows; ++i) {
    line.clear();
    for (std::size_t j = 0; j < columns.size(); ++j) {
      line += (j ? "," : "");
      line += fmt::format("{:.10g}", columns[j].values[i]);
    }
    out << line << '\n';
  }
}

void write_csv_file(const std::string& path, std::span<const CsvColumn> columns) {
  std::ofstream file(path);
  if (!file) throw InputError(fmt::format("{}: cannot open for writing", path));
  write_csv(file, columns);
  file.close();
  if (!file) throw InputError(fmt::format("{}: write failed", path));
}

}  // namespace meniscus
