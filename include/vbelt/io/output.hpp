// vbeltcore — output files that are written completely or not at all.
//
// Every writer renders to memory, writes a temporary file next to the target
// and renames it into place (rename is atomic on POSIX file systems), so a
// crash or a failing case never leaves a half-written file.
#pragma once

#include <string>
#include <vector>

namespace vbelt::io {

/// Write `content` to `path` atomically; creates parent folders. IoError on failure.
void write_file_atomic(const std::string& path, const std::string& content);

/// A CSV table: header plus rows of numbers or text (numbers at full precision).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  void add_row(std::vector<std::string> row) { rows.push_back(std::move(row)); }
  std::string str() const;
};

/// Format a number for CSV output: 10 significant digits (%.10g), "nan" if not
/// finite. summary.json and Python carry the full double values.
std::string number(double v);

/// Write columns of equal length as CSV atomically.
void write_columns_csv(const std::string& path, const std::vector<std::string>& header,
                       const std::vector<std::vector<double>>& columns);

}  // namespace vbelt::io
