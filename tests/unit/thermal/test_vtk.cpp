// Output writers: .vtu structure (counts, cell types for P1 and P2), CSV
// rows, atomic writes (no temporary file left behind).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "vbelt/thermal/section.hpp"
#include "vbelt/thermal/vtk.hpp"

using namespace vbelt;
using namespace vbelt::thermal;

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST(VtkOutput, WritesP1AndP2FieldsAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / "vbelt_test_vtk";
  std::filesystem::remove_all(dir);
  for (int order : {1, 2}) {
    MeshOptions o;
    o.element_size = 0.5;
    o.order = order;
    const Mesh m = make_rectangle_mesh(1.0, 1.0, Material{"m", 1, 1, 1}, o);
    std::vector<double> T(m.num_nodes(), 300.0);
    const std::string p = (dir / ("f" + std::to_string(order) + ".vtu")).string();
    write_vtu(p, m, T);
    const std::string s = slurp(p);
    EXPECT_NE(s.find("NumberOfPoints=\"" + std::to_string(m.num_nodes()) + "\""), std::string::npos);
    EXPECT_NE(s.find("NumberOfCells=\"" + std::to_string(m.num_triangles()) + "\""), std::string::npos);
    EXPECT_NE(s.find(order == 1 ? "\n5\n" : "\n22\n"), std::string::npos);  // VTK cell type
    EXPECT_EQ(count(s, "26.85"), m.num_nodes());                           // 300 K in degC
    EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
    const std::string c = (dir / "f.csv").string();
    write_field_csv(c, m, T);
    EXPECT_EQ(count(slurp(c), "\n"), m.num_nodes() + 1);
  }
  const Mesh m = make_rectangle_mesh(1.0, 1.0, Material{"m", 1, 1, 1}, MeshOptions{0.5, 1});
  EXPECT_THROW(write_vtu((dir / "bad.vtu").string(), m, {1.0}), InvalidInput);
}
