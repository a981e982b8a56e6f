// The slow transient of the time stepping on the 4LZ-6A (docs/dynamics.md,
// "Slow transients and revolution-to-revolution changes"): started from the
// loaded running state, the revolution averages of the span tensions fall
// by 11–17 N from the first revolution to the second and by at most a few
// tenths of a newton from the second to the third, and then change by
// <= 0.07 N per revolution without a trend. The decay is the tensioner
// arm's: its pivot friction M_c, regularized below the rate ω_s
// (arm_stiction_rate) as the viscous damper M_c/ω_s (200 N m s/rad), against
// the stiffness of the belt about the pivot, a first-order transient of
// τ ≈ 0.15 s: a belt revolution (0.84 s) leaves e^(−T/τ) < 1 % of it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "two_pulley.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/io/yaml_input.hpp"

using namespace vbelt;

namespace {

// mean of x over the samples with a < t <= b
double window_mean(const std::vector<double>& t, const std::vector<double>& x, double a, double b) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > a && t[i] <= b) {
      s += x[i];
      ++n;
    }
  return n > 0 ? s / n : std::nan("");
}

}  // namespace

// Table IV case 7 (600 rpm, 30 N m on driven2, 120 N slack span) from the
// loaded running state, 100 nodes, three belt revolutions (the averaging
// starts at t = 0 with the loaded start; the windows are three equal parts
// of the time simulated). The arm angle's distance from its mean over the
// third revolution decays as e^(−t/τ) with τ = 0.146 s (fit over 0.1–0.5 s;
// 0.1 rad/s, 200 N m s/rad); the slack-span tension's change from the second
// revolution to the third is below 5 % of the one from the first to the
// second and below 0.6 N (the revolution means at 100 nodes carry ~0.1 N
// of node-passing noise).
TEST(TensionerTransient, ArmTransientDecaysWithinTwoRevolutions) {
  const Drive d = io::load_drive(std::string(VBELT_SOURCE_DIR) + "/data/drive_4lz6a.yaml");
  const dynamics::OperatingPoint op = vbelt::testing::table4_case7_point();
  dynamics::DynamicsOptions o;
  o.num_nodes = 100;
  o.contact.wraps_only = true;
  o.integrator.initial_spin = true;
  o.integrator.initial_loaded = true;
  o.integrator.max_revolutions = 3;
  o.integrator.min_revolutions = 2;
  o.integrator.steady_tolerance = 1e-9;  // run all three revolutions
  const auto r = dynamics::simulate(d, op, o);
  const auto& H = r.history;
  ASSERT_EQ(r.report.revolutions, 3) << r.report.message;
  ASSERT_EQ(H.tensioner_angle.size(), H.time.size());
  const double rev = H.time.back() / 3.0;
  ASSERT_NEAR(rev, r.revolution_period, 0.03 * r.revolution_period);

  // the arm: least-squares slope of ln|θ − θ_∞| over 50 ms windows, 0.1–0.5 s
  const double theta_end = window_mean(H.time, H.tensioner_angle, 2 * rev, 3 * rev);
  double st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0;
  int n = 0;
  for (double a = 0.1; a < 0.5 - 1e-9; a += 0.05) {
    const double dev = window_mean(H.time, H.tensioner_angle, a, a + 0.05) - theta_end;
    ASSERT_GT(std::abs(dev), units::deg(5e-3)) << "at " << a << " s the arm is already within 5 mdeg";
    const double tm = a + 0.025, y = std::log(std::abs(dev));
    st += tm;
    sy += y;
    stt += tm * tm;
    sty += tm * y;
    ++n;
  }
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  const double tau = -1.0 / slope;
  EXPECT_NEAR(tau, 0.146, 0.04) << "arm time constant [s]";


  // the slack span (driving -> tensioner), revolution means
  const auto& T0 = H.span_tension[0];
  const double m1 = window_mean(H.time, T0, 0.0, rev), m2 = window_mean(H.time, T0, rev, 2 * rev),
               m3 = window_mean(H.time, T0, 2 * rev, 3 * rev);
  EXPECT_GT(std::abs(m2 - m1), 5.0) << m1 << " -> " << m2 << " N";
  EXPECT_LT(std::abs(m3 - m2), 0.05 * std::abs(m2 - m1)) << m1 << " -> " << m2 << " -> " << m3 << " N";
  EXPECT_LT(std::abs(m3 - m2), 0.6) << m2 << " -> " << m3 << " N";
}
