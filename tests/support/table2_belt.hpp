// The belt of the seed drive (the 4LZ-6A, data/drive_4lz6a.yaml) as C++
// values, for tests and benchmarks that build their inputs in code: ISO B
// section 17 mm x 13 mm with a 40 deg wedge, the thermal properties of
// Table I and the mechanics of Table II (SI units).
#pragma once

#include "vbelt/core/units.hpp"
#include "vbelt/layout/drive.hpp"

namespace vbelt::test_support {

/// B section and thermal properties: k 0.26 W/(m K), rho 1300 kg/m^3,
/// c 1900 J/(kg K).
inline Belt b_section_belt(SectionShape shape = SectionShape::V) {
  Belt b;
  b.section.shape = shape;
  b.section.top_width = 17e-3;
  b.section.height = 13e-3;
  b.section.wedge_angle = units::deg(40);
  b.conductivity = 0.26;
  b.density = 1300;
  b.specific_heat = 1900;
  return b;
}

/// Table II mechanics on `b`: EA 8.4e5 N, EI 0.08 N m^2, 0.6 kg/m.
inline void set_table2_mechanics(Belt& b) {
  b.axial_stiffness = 8.4e5;
  b.bending_stiffness = 0.08;
  b.linear_density = 0.6;
}

}  // namespace vbelt::test_support
