#include "vbelt/io/output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "vbelt/core/error.hpp"

namespace vbelt::io {

void write_file_atomic(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw IoError("cannot create folder '" + target.parent_path().string() + "': " + ec.message());
  }
  std::random_device rd;
  const fs::path tmp = target.string() + ".tmp" + std::to_string(rd());
  // The one write-to-temporary-then-rename in the library: the temporary is
  // removed on every failure path, so a failed write leaves no file behind.
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      fs::remove(tmp, ec);
      throw IoError("cannot open '" + tmp.string() + "' for writing");
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();  // a failed flush or close counts as a failed write
    if (!out) {
      fs::remove(tmp, ec);
      throw IoError("writing '" + path + "' failed (disk full?)");
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("cannot move the finished file into place at '" + path + "'");
  }
}

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

static std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string CsvTable::str() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << csv_field(header[i]);
  out << "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << csv_field(r[i]);
    out << "\n";
  }
  return out.str();
}

void write_columns_csv(const std::string& path, const std::vector<std::string>& header,
                       const std::vector<std::vector<double>>& columns) {
  if (header.size() != columns.size()) throw IoError("CSV '" + path + "': header and columns differ");
  CsvTable t;
  t.header = header;
  const std::size_t n = columns.empty() ? 0 : columns[0].size();
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::string> row;
    for (const auto& c : columns) row.push_back(i < c.size() ? number(c[i]) : "");
    t.add_row(std::move(row));
  }
  write_file_atomic(path, t.str());
}

}  // namespace vbelt::io
