// Section meshes: exact areas and boundary lengths of the trapezoid and the
// hexagon, layer regions on grid lines, P2 promotion, sensor location, and
// option validation.
#include <gtest/gtest.h>

#include <cmath>

#include "vbelt/core/error.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/thermal/section.hpp"

#include "../../support/table2_belt.hpp"

using namespace vbelt;
using namespace vbelt::thermal;

namespace {
using test_support::b_section_belt;
Belt b_belt(SectionShape shape = SectionShape::V) { return b_section_belt(shape); }
}  // namespace

TEST(SectionMesh, VBeltAreaAndBoundaryLengthsAreExact) {
  const Belt b = b_belt();
  MeshOptions o;
  o.element_size = 1e-3;
  const Mesh m = make_section_mesh(b.section, b, o);
  const double bottom = 17e-3 - 2 * 13e-3 * std::tan(units::deg(20));
  EXPECT_NEAR(m.area(), 0.5 * (17e-3 + bottom) * 13e-3, 1e-15);
  EXPECT_NEAR(m.boundary_length(m.tag_id("top")), 17e-3, 1e-14);
  EXPECT_NEAR(m.boundary_length(m.tag_id("bottom")), bottom, 1e-14);
  EXPECT_NEAR(m.boundary_length(m.tag_id("flanks")), 2 * 13e-3 / std::cos(units::deg(20)), 1e-14);
  const auto g = section_geometry(b.section);
  EXPECT_NEAR(g.area, m.area(), 1e-15);
  EXPECT_NEAR(g.perimeter, m.boundary_length(), 1e-14);
  EXPECT_NEAR(g.area * 1e6, 159.5, 0.5);  // the ≈ 160 mm^2 of docs/model/loads.md
}

TEST(SectionMesh, HexagonalAreaAndFourFlanks) {
  const Belt b = b_belt(SectionShape::Hexagonal);
  MeshOptions o;
  o.element_size = 0.7e-3;
  const Mesh m = make_section_mesh(b.section, b, o);
  const double face = 17e-3 - 13e-3 * std::tan(units::deg(20));
  EXPECT_NEAR(m.area(), (face + 17e-3) * 13e-3 / 2, 1e-15);
  EXPECT_NEAR(m.boundary_length(m.tag_id("flanks")), 4 * 6.5e-3 / std::cos(units::deg(20)), 1e-14);
  EXPECT_NEAR(m.boundary_length(m.tag_id("top")), face, 1e-14);
  const auto bb = m.bounding_box();
  EXPECT_NEAR(bb[2] - bb[0], 17e-3, 1e-15);  // widest at mid-height
}

TEST(SectionMesh, Fig1LayersAreRegionsOnGridLines) {
  Belt b = b_belt();
  b.section.layers = fig1_layers(b);
  b.section.layers[2].conductivity = 1.5;  // tensile cords conduct better
  MeshOptions o;
  o.element_size = 0.5e-3;
  const Mesh m = make_section_mesh(b.section, b, o);
  ASSERT_EQ(m.materials.size(), 4u);
  EXPECT_EQ(m.materials[2].name, "tensile_cords");
  EXPECT_DOUBLE_EQ(m.materials[2].conductivity, 1.5);
  EXPECT_DOUBLE_EQ(m.materials[0].conductivity, 0.26);
  // every triangle of region k lies inside its layer's y-range
  const double H = 13e-3;
  const double bounds[5] = {H, H * (1 - 0.06), H * (1 - 0.23), H * (1 - 0.35), 0.0};
  std::vector<double> region_area(4, 0.0);
  for (std::size_t k = 0; k < m.num_triangles(); ++k) {
    const int r = m.triangle_material[k];
    for (int i = 0; i < 3; ++i) {
      const double y = m.nodes[m.triangles[k][i]].y;
      EXPECT_LE(y, bounds[r] + 1e-12);
      EXPECT_GE(y, bounds[r + 1] - 1e-12);
    }
  }
}

TEST(SectionMesh, LayerThicknessesMustAddUpToHeight) {
  Belt b = b_belt();
  b.section.layers = fig1_layers(b);
  b.section.layers[0].thickness *= 2;
  EXPECT_THROW(make_section_mesh(b.section, b), InvalidInput);
}

TEST(SectionMesh, QuadraticMeshSharesMidEdgeNodes) {
  const Material mat{"m", 1, 1, 1};
  MeshOptions o;
  o.element_size = 0.25;
  o.order = 1;
  const Mesh p1 = make_rectangle_mesh(1.0, 1.0, mat, o);  // 4 x 4 cells
  o.order = 2;
  const Mesh p2 = make_rectangle_mesh(1.0, 1.0, mat, o);
  EXPECT_EQ(p1.num_nodes(), 25u);
  EXPECT_EQ(p2.num_nodes(), 81u);  // (2·4 + 1)^2
  EXPECT_EQ(p2.boundary_edges.size(), 16u);
  for (const auto& e : p2.boundary_edges) {
    const Vec2 mid = 0.5 * (p2.nodes[e.nodes[0]] + p2.nodes[e.nodes[1]]);
    EXPECT_NEAR(norm(mid - p2.nodes[e.nodes[2]]), 0.0, 1e-15);
  }
}

TEST(SectionMesh, DefaultMeshHasAboutTenThousandNodesAndLocatesTheSensor) {
  const Belt b = b_belt();
  const Mesh m = make_section_mesh(b.section, b);
  EXPECT_GT(m.num_nodes(), 8000u);
  EXPECT_LT(m.num_nodes(), 12000u);
  const auto loc = locate(m, top_midpoint(b.section));
  ASSERT_GE(loc.triangle, 0);
  std::vector<double> y(m.num_nodes());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = m.nodes[i].y;
  EXPECT_NEAR(evaluate(m, y, loc), 13e-3, 1e-15);
  EXPECT_LT(locate(m, {0.0, 14e-3}).triangle, 0);
}

TEST(SectionMesh, OptionsAreValidated) {
  MeshOptions o;
  o.element_size = -1;
  EXPECT_THROW(o.validate(), InvalidInput);
  o.element_size = 1e-3;
  o.order = 3;
  try {
    o.validate();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("MeshOptions.order"), std::string::npos);
  }
  Belt b = b_belt();
  b.section.wedge_angle = units::deg(100);  // flanks cross above the bottom
  EXPECT_THROW(make_section_mesh(b.section, b), InvalidInput);
}
