// A minimal reader of VTK XML UnstructuredGrid files with raw appended data
// (header_type UInt64), written from the VTK file-format description and
// independent of the library's writer, for the output tests. It checks the
// framing as it reads: every DataArray is format="appended"; the appended
// section starts with '_' right after <AppendedData encoding="raw"> and
// whitespace; every block is [UInt64 byte count][bytes], its byte count equal
// to the array's tuple count × components × type size; the blocks tile the
// section without gaps or overlaps and </AppendedData> follows the last one.
// Failures are reported as std::runtime_error with the reason.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtu_test {

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Attributes of one XML start tag's text, e.g. `DataArray type="Int64" Name="x"`.
inline std::map<std::string, std::string> attributes(const std::string& tag) {
  std::map<std::string, std::string> a;
  static const std::regex attr(R"re(([A-Za-z_]+)="([^"]*)")re");
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attr); it != std::sregex_iterator(); ++it)
    a[(*it)[1]] = (*it)[2];
  return a;
}

// The start tags (without '<' and '>') of elements named `name` in `xml`, in order.
inline std::vector<std::string> tags(const std::string& xml, const std::string& name) {
  std::vector<std::string> out;
  const std::string open = "<" + name;
  for (std::size_t p = xml.find(open); p != std::string::npos; p = xml.find(open, p + 1)) {
    const char next = xml[p + open.size()];
    if (next != ' ' && next != '>' && next != '/') continue;
    const std::size_t e = xml.find('>', p);
    if (e == std::string::npos) throw std::runtime_error("unterminated <" + name);
    out.push_back(xml.substr(p + 1, e - p - 1));
  }
  return out;
}

struct Array {
  std::string section;  // PointData, CellData, Points, Cells
  std::string type, name;
  int components = 1;
  std::string bytes;    // the block's payload
};

struct Vtu {
  std::map<std::string, std::string> file_attributes;  // of <VTKFile>
  std::size_t num_points = 0, num_cells = 0;
  std::map<std::string, Array> arrays;                  // by Name ("Points" for the points)
  std::string appended_encoding;
};

inline std::size_t type_size(const std::string& t) {
  if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
  if (t == "Float32" || t == "Int32" || t == "UInt32") return 4;
  if (t == "Int16" || t == "UInt16") return 2;
  if (t == "Int8" || t == "UInt8") return 1;
  throw std::runtime_error("unknown DataArray type " + t);
}

template <class T>
std::vector<T> values(const Array& a) {
  if (a.bytes.size() % sizeof(T) != 0) throw std::runtime_error(a.name + ": byte count not a multiple of the type");
  std::vector<T> v(a.bytes.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), a.bytes.data(), a.bytes.size());
  return v;
}

inline Vtu read_vtu(const std::string& path) {
  const std::string file = read_bytes(path);
  const std::string marker = "<AppendedData encoding=\"raw\">";
  const std::size_t ad = file.find(marker);
  if (ad == std::string::npos) throw std::runtime_error(path + ": no <AppendedData encoding=\"raw\">");
  const std::string xml = file.substr(0, ad);
  std::size_t p = ad + marker.size();
  while (p < file.size() && std::isspace(static_cast<unsigned char>(file[p]))) ++p;
  if (p >= file.size() || file[p] != '_') throw std::runtime_error(path + ": appended data does not start with '_'");
  const std::size_t base = p + 1;

  Vtu v;
  v.appended_encoding = "raw";
  const auto vtk = tags(xml, "VTKFile");
  if (vtk.size() != 1) throw std::runtime_error(path + ": expected one <VTKFile>");
  v.file_attributes = attributes(vtk[0]);
  const auto pieces = tags(xml, "Piece");
  if (pieces.size() != 1) throw std::runtime_error(path + ": expected one <Piece>");
  const auto pa = attributes(pieces[0]);
  v.num_points = std::stoul(pa.at("NumberOfPoints"));
  v.num_cells = std::stoul(pa.at("NumberOfCells"));

  // Section of each DataArray: the nearest preceding section start tag.
  struct Block {
    std::uint64_t offset, count;
    std::string name;
  };
  std::vector<Block> blocks;
  const std::string sections[] = {"PointData", "CellData", "Points", "Cells"};
  for (std::size_t q = xml.find("<DataArray"); q != std::string::npos; q = xml.find("<DataArray", q + 1)) {
    const std::string tag = xml.substr(q + 1, xml.find('>', q) - q - 1);
    const auto a = attributes(tag);
    Array arr;
    std::size_t best = 0;
    for (const auto& s : sections) {
      const std::size_t at = xml.rfind("<" + s + (s == "Points" || s == "Cells" ? ">" : ""), q);
      if (at != std::string::npos && at >= best) {
        best = at;
        arr.section = s;
      }
    }
    if (!a.count("format") || a.at("format") != "appended")
      throw std::runtime_error(path + ": DataArray not format=\"appended\"");
    arr.type = a.at("type");
    arr.name = a.count("Name") ? a.at("Name") : arr.section;
    arr.components = a.count("NumberOfComponents") ? std::stoi(a.at("NumberOfComponents")) : 1;
    const std::uint64_t offset = std::stoull(a.at("offset"));
    if (base + offset + 8 > file.size()) throw std::runtime_error(path + ": offset of " + arr.name + " past the end");
    std::uint64_t count = 0;
    std::memcpy(&count, file.data() + base + offset, 8);
    if (base + offset + 8 + count > file.size()) throw std::runtime_error(path + ": block " + arr.name + " past the end");
    arr.bytes = file.substr(base + offset + 8, count);
    blocks.push_back({offset, count, arr.name});
    v.arrays[arr.name] = arr;
  }
  // Expected byte counts.
  for (const auto& [name, a] : v.arrays) {
    std::size_t tuples = 0;
    if (a.section == "PointData" || a.section == "Points")
      tuples = v.num_points;
    else if (a.section == "CellData" || name == "offsets" || name == "types")
      tuples = v.num_cells;
    else if (name == "connectivity") {
      const auto off = values<std::int64_t>(v.arrays.at("offsets"));
      tuples = off.empty() ? 0 : static_cast<std::size_t>(off.back());
    }
    const std::size_t expected = tuples * static_cast<std::size_t>(a.components) * type_size(a.type);
    if (a.bytes.size() != expected)
      throw std::runtime_error(path + ": block " + name + " has " + std::to_string(a.bytes.size()) + " bytes, expected " +
                               std::to_string(expected));
  }
  // The blocks tile the appended section, then </AppendedData>.
  std::sort(blocks.begin(), blocks.end(), [](const Block& x, const Block& y) { return x.offset < y.offset; });
  std::uint64_t end = 0;
  for (const auto& b : blocks) {
    if (b.offset != end) throw std::runtime_error(path + ": block " + b.name + " does not follow the previous one");
    end = b.offset + 8 + b.count;
  }
  std::size_t tail = base + end;
  while (tail < file.size() && std::isspace(static_cast<unsigned char>(file[tail]))) ++tail;
  if (file.compare(tail, 15, "</AppendedData>") != 0)
    throw std::runtime_error(path + ": no </AppendedData> right after the last block");
  return v;
}

// <DataSet> entries of a .pvd collection.
struct PvdEntry {
  double timestep = 0.0;
  std::string timestep_text, part, name, file;
};

inline std::vector<PvdEntry> read_pvd(const std::string& path) {
  const std::string xml = read_bytes(path);
  const auto vtk = tags(xml, "VTKFile");
  if (vtk.size() != 1 || attributes(vtk[0])["type"] != "Collection")
    throw std::runtime_error(path + ": not a <VTKFile type=\"Collection\">");
  std::vector<PvdEntry> out;
  for (const auto& t : tags(xml, "DataSet")) {
    auto a = attributes(t);
    PvdEntry e;
    e.timestep_text = a["timestep"];
    e.timestep = std::stod(e.timestep_text);
    e.part = a["part"];
    e.name = a["name"];
    e.file = a["file"];
    out.push_back(e);
  }
  return out;
}

}  // namespace vtu_test
