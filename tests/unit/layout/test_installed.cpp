// The installed state of a drive (layout::installed_state): the rest
// tension and layout by the case's tension meaning and the uniform tension
// the belt chain is installed at, on the 4LZ-6A drive (tensioner arm) and a
// fixed-centre two-pulley drive.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "../../verification/dynamics/two_pulley.hpp"
#include "vbelt/io/yaml_input.hpp"
#include "vbelt/layout/installed.hpp"

using namespace vbelt;
using cases::TensionMeaning;

namespace {
Drive drive_4lz6a() { return io::load_drive(std::string(VBELT_SOURCE_DIR) + "/data/drive_4lz6a.yaml"); }
const std::map<std::string, double> loaded = {{"driven1", 30.0}, {"driven2", 60.0}};  // [N m]
}  // namespace

// Span tensions step by M_j/r_j across each driven pulley, from the slack span on.
TEST(InstalledState, LoadedSpanTensionsStepAcrossDrivenPulleys) {
  const Drive d = drive_4lz6a();
  const auto span = layout::loaded_span_tensions(d, loaded, 120.0);
  // route: driving -> tensioner -> driven2 -> idler -> driven1 -> driving
  const double r1 = d.pulleys[d.pulley_index("driven1")].radius, r2 = d.pulleys[d.pulley_index("driven2")].radius;
  EXPECT_DOUBLE_EQ(span[d.pulley_index("driving")], 120.0);
  EXPECT_DOUBLE_EQ(span[d.pulley_index("tensioner")], 120.0);
  EXPECT_NEAR(span[d.pulley_index("driven2")], 120.0 + 60.0 / r2, 1e-12);
  EXPECT_NEAR(span[d.pulley_index("idler")], 120.0 + 60.0 / r2, 1e-12);
  EXPECT_NEAR(span[d.pulley_index("driven1")], 120.0 + 60.0 / r2 + 30.0 / r1, 1e-12);
}

// slack_span under load: the rest layout at the case's tension, the belt
// chain at the length-weighted loaded mean, on the layout it closes.
TEST(InstalledState, SlackSpanInstallsAtTheLoadedWeightedMean) {
  const Drive d = drive_4lz6a();
  const auto st = layout::installed_state(d, 120.0, TensionMeaning::SlackSpan, loaded);
  EXPECT_EQ(st.rest_tension, 120.0);
  EXPECT_NEAR(st.rest_layout.length(), layout::stretched_length(d.belt, 120.0), 1e-9);
  EXPECT_EQ(st.rest_length, layout::stretched_length(d.belt, 120.0));
  const auto span = layout::loaded_span_tensions(d, loaded, 120.0);
  EXPECT_GT(st.installed_tension, 120.0 + 100.0);
  // The fixed point is converged: the mean over its own layout reproduces it.
  EXPECT_NEAR(layout::weighted_tension(st.installed_layout, span), st.installed_tension, 1e-6 * st.installed_tension);
  EXPECT_NEAR(st.installed_layout.length(), layout::stretched_length(d.belt, st.installed_tension), 1e-9);
  ASSERT_TRUE(st.rest_layout.tensioner_angle && st.installed_layout.tensioner_angle);
  EXPECT_NE(*st.rest_layout.tensioner_angle, *st.installed_layout.tensioner_angle);  // the longer belt moves the arm
  // Without load both coincide.
  const auto idle = layout::installed_state(d, 120.0, TensionMeaning::SlackSpan, {});
  EXPECT_NEAR(idle.installed_tension, 120.0, 1e-12);
  EXPECT_NEAR(*idle.installed_layout.tensioner_angle, *idle.rest_layout.tensioner_angle, 1e-9);
}

TEST(InstalledState, InstalledMeansTheUniformTensionAtRest) {
  const Drive d = drive_4lz6a();
  const auto st = layout::installed_state(d, 300.0, TensionMeaning::Installed, loaded);
  EXPECT_EQ(st.rest_tension, 300.0);
  EXPECT_EQ(st.installed_tension, 300.0);
  EXPECT_EQ(*st.installed_layout.tensioner_angle, *st.rest_layout.tensioner_angle);
}

// hub_force: the belt force on the tensioner pulley at rest is the value given.
TEST(InstalledState, HubForceSolvesTheRestTension) {
  const Drive d = drive_4lz6a();
  const auto st = layout::installed_state(d, 150.0, TensionMeaning::HubForce, loaded);
  const std::size_t ja = d.pulley_index(d.tensioner->pulley);
  EXPECT_NEAR(norm(layout::hub_force(st.rest_layout, ja, st.rest_tension)), 150.0, 1e-7);
  EXPECT_EQ(st.installed_tension, st.rest_tension);
  EXPECT_THROW(layout::installed_state(vbelt::testing::two_pulley_drive(), 150.0, TensionMeaning::HubForce, {}),
               InvalidInput);
}

// Fixed centres: one layout for every tension; the installed tension is
// still the loaded mean (slack span + M/r over the tight side's share).
TEST(InstalledState, FixedCentreDriveKeepsItsLayout) {
  const Drive d = vbelt::testing::two_pulley_drive();
  const std::map<std::string, double> torque = {{"driven", 5.0}};
  const auto st = layout::installed_state(d, 300.0, TensionMeaning::SlackSpan, torque);
  const auto& p = st.installed_layout.path;
  const double tight = p.spans[1].length + 0.5 * (p.wraps[0].arc_length + p.wraps[1].arc_length);
  EXPECT_NEAR(st.installed_tension, 300.0 + 5.0 / 0.05 * tight / p.length, 1e-9);
  EXPECT_EQ(st.installed_layout.length(), st.rest_layout.length());
}
