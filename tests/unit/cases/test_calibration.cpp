// Calibration engine (vbelt/cases/calibration.hpp): recovery of known
// parameters from synthetic loss tables, the covariance's standard errors,
// leave-one-out without the left-out case, the consistency flags, and the
// table predictor on the quasi-static loss source.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "vbelt/cases/calibration.hpp"
#include "vbelt/core/error.hpp"
#include "vbelt/io/yaml_input.hpp"

using namespace vbelt;
using namespace vbelt::cases;

namespace {

// Ten operating points like Table IV: belt speed V [m/s] and a tension
// difference ΔT [N] (five speeds at no load, five loads at one speed).
struct Point {
  double V, dT;
};
std::vector<Point> points() {
  std::vector<Point> p;
  for (double n : {300.0, 500.0, 700.0, 900.0, 1100.0}) p.push_back({3.1416 * 0.1335 * n / 60, 40.0});
  for (double M : {10.0, 30.0, 50.0, 70.0, 90.0}) p.push_back({4.19, M / 0.084});
  return p;
}

// Analytic model, θ = (a, b, c, d):
//   P_int = a V + b V²,   P_ext = [c V + d ΔT V / 1000, 0.2 c V]  (two pulleys).
CaseLosses analytic(const Point& p, const std::vector<double>& t) {
  return {{t[2] * p.V + t[3] * p.dT * p.V / 1000.0, 0.2 * t[2] * p.V}, t[0] * p.V + t[1] * p.V * p.V};
}

const std::vector<double> kTruth = {18.8, 3.83, 6.0, 27.0};

CalibrationOptions analytic_options() {
  CalibrationOptions o;
  o.parameters = {{"a", "W s/m", 10.0, 0.0, 100.0},
                  {"b", "W s^2/m^2", 2.0, 0.0, 50.0},
                  {"c", "N", 3.0, 0.0, 50.0},
                  {"d", "1", 10.0, 0.0, 200.0}};
  o.threads = 1;
  return o;
}

std::vector<CalibrationCase> synthetic_cases(double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  std::vector<CalibrationCase> cs;
  int k = 0;
  for (const auto& p : points()) {
    CalibrationCase c;
    c.id = std::to_string(++k);
    c.has_reference = true;
    c.reference = analytic(p, kTruth);
    // Independent relative noise of the internal and of the total external
    // loss (every pulley of a case scaled alike): the residuals' model.
    c.reference.internal *= 1.0 + g(rng);
    const double f = 1.0 + g(rng);
    for (auto& e : c.reference.external) e *= f;
    c.speed_rpm = p.V * 60 / (3.1416 * 0.1335);
    c.load_torque = k > 5 ? p.dT * 0.084 : 0.0;
    cs.push_back(c);
  }
  return cs;
}

FunctionPredictor analytic_model() {
  const auto pts = points();
  return FunctionPredictor(pts.size(), [pts](std::size_t i, const std::vector<double>& t) { return analytic(pts[i], t); });
}

}  // namespace

TEST(Calibration, RecoversKnownParametersExactly) {
  const auto model = analytic_model();
  auto o = analytic_options();
  o.weights.pulley = 1.0;  // per-pulley residuals separate c from d
  const auto r = calibrate(synthetic_cases(0.0, 1), model, o);
  ASSERT_TRUE(r.converged) << r.solver_report;
  for (std::size_t k = 0; k < kTruth.size(); ++k) EXPECT_NEAR(r.value[k], kTruth[k], 1e-6 * kTruth[k]) << k;
  EXPECT_LT(r.cost, 1e-14);
  for (const auto& c : r.cases) {
    EXPECT_NEAR(c.loo.internal, c.reference.internal, 1e-6 * c.reference.internal) << c.id;
    EXPECT_FALSE(c.flagged) << c.id << ": " << c.flag_reason;
  }
}

// With 2 % noise (the relative residuals independent, of equal variance, as
// the covariance assumes) the standard errors from the covariance must describe the
// scatter of the estimates: over 40 noise realisations at least 85 % of the
// estimates lie within two standard errors of the truth (95 % expected), and
// the mean squared standardised error is near 1.
TEST(Calibration, StandardErrorsDescribeTheScatterOfNoisyFits) {
  const auto model = analytic_model();
  auto o = analytic_options();
  o.leave_one_out = false;
  int within = 0, total = 0;
  double z2 = 0.0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const auto r = calibrate(synthetic_cases(0.02, seed), model, o);
    for (std::size_t k = 0; k < kTruth.size(); ++k) {
      ASSERT_TRUE(std::isfinite(r.standard_error[k]));
      const double z = (r.value[k] - kTruth[k]) / r.standard_error[k];
      within += std::abs(z) <= 2.0;
      z2 += z * z;
      ++total;
    }
    for (std::size_t k = 0; k < kTruth.size(); ++k) EXPECT_NEAR(r.correlation[k][k], 1.0, 1e-9);
  }
  EXPECT_GE(within, static_cast<int>(0.85 * total)) << within << " of " << total;
  EXPECT_GT(z2 / total, 0.5);
  EXPECT_LT(z2 / total, 1.8);
}

// The robust (Cauchy) loss: one case whose external reference contradicts
// the others by +60 % (as a second series that disagrees) drags the plain
// least-squares fit off the truth; the robust fit stays close to it.
TEST(Calibration, RobustLossResistsOneContradictingCase) {
  const auto model = analytic_model();
  auto cases = synthetic_cases(0.01, 3);
  for (auto& e : cases[6].reference.external) e *= 1.6;
  auto worst = [&](double robust_scale) {
    auto o = analytic_options();
    o.leave_one_out = false;
    o.robust_scale = robust_scale;
    const auto r = calibrate(cases, model, o);
    EXPECT_TRUE(r.converged) << r.solver_report;
    EXPECT_EQ(r.robust_scale, robust_scale);
    double w = 0.0;
    for (std::size_t k = 2; k < kTruth.size(); ++k) w = std::max(w, std::abs(r.value[k] / kTruth[k] - 1.0));
    return w;  // worst relative error of the external parameters
  };
  const double plain = worst(0.0), robust = worst(0.1);
  EXPECT_GT(plain, 0.05);
  EXPECT_LT(robust, 0.5 * plain);
  EXPECT_LT(robust, 0.05);
  auto o = analytic_options();
  o.robust_scale = -0.1;
  EXPECT_THROW(calibrate(cases, model, o), InvalidInput);
}

// A parameter the fit leaves on a bound is held fixed there: standard error
// 0, no correlation with the others, and the degrees of freedom count only
// the free parameters.
TEST(Calibration, ParameterOnABoundIsHeldFixedInTheCovariance) {
  const auto model = analytic_model();
  auto o = analytic_options();
  o.leave_one_out = false;
  o.parameters[1].upper = 3.0;  // the truth 3.83 lies beyond: b ends on its bound
  const auto r = calibrate(synthetic_cases(0.01, 5), model, o);
  ASSERT_TRUE(r.converged) << r.solver_report;
  ASSERT_TRUE(r.at_bound[1]);
  EXPECT_DOUBLE_EQ(r.value[1], 3.0);
  EXPECT_EQ(r.standard_error[1], 0.0);
  EXPECT_EQ(r.dof, r.residuals - 3);
  for (std::size_t k : {0u, 2u, 3u}) {
    EXPECT_FALSE(r.at_bound[k]);
    EXPECT_TRUE(std::isfinite(r.standard_error[k]) && r.standard_error[k] > 0.0) << k;
    EXPECT_EQ(r.correlation[1][k], 0.0);
    EXPECT_EQ(r.covariance[k][1], 0.0);
  }
  EXPECT_EQ(r.correlation[1][1], 1.0);
}

// The leave-one-out prediction of case k comes from a fit without case k: it
// does not change when case k's reference is corrupted, and it equals the
// prediction from a separate fit on the other cases.
TEST(Calibration, LeaveOneOutDoesNotUseTheLeftOutCase) {
  const auto model = analytic_model();
  const auto o = analytic_options();
  auto cases = synthetic_cases(0.03, 7);
  const auto r = calibrate(cases, model, o);
  const std::size_t k = 3;
  auto corrupted = cases;
  corrupted[k].reference.internal *= 3.0;
  for (auto& e : corrupted[k].reference.external) e *= 0.2;
  const auto rc = calibrate(corrupted, model, o);
  EXPECT_NEAR(rc.cases[k].loo.internal, r.cases[k].loo.internal, 1e-6 * r.cases[k].loo.internal);
  EXPECT_NEAR(rc.cases[k].loo.external_total(), r.cases[k].loo.external_total(), 1e-6 * r.cases[k].loo.external_total());
  // The full fit did see it (little: the robust loss weighs a contradicting case less).
  EXPECT_GT(std::abs(rc.cases[k].fit.internal / r.cases[k].fit.internal - 1.0), 0.002);
  // A separate fit with case k marked as having no reference predicts the same.
  auto without = cases;
  without[k].has_reference = false;
  auto o2 = o;
  o2.leave_one_out = false;
  const auto rw = calibrate(without, model, o2);
  EXPECT_NEAR(rw.cases[k].fit.internal, r.cases[k].loo.internal, 1e-5 * r.cases[k].loo.internal);
  EXPECT_NEAR(rw.cases[k].fit.external_total(), r.cases[k].loo.external_total(), 1e-5 * r.cases[k].loo.external_total());
  for (std::size_t j = 0; j < o.parameters.size(); ++j)
    EXPECT_NEAR(rw.value[j], r.cases[k].loo_parameters[j], 1e-5 * std::abs(rw.value[j]) + 1e-9) << j;
}

// A case whose external reference is twice what the others imply is flagged
// (its leave-one-out error stands out), the others are not.
TEST(Calibration, FlagsTheCaseNoParameterSetReconciles) {
  const auto model = analytic_model();
  const auto o = analytic_options();
  auto cases = synthetic_cases(0.005, 3);
  const std::size_t bad = 7;
  for (auto& e : cases[bad].reference.external) e *= 2.0;
  const auto r = calibrate(cases, model, o);
  for (std::size_t i = 0; i < cases.size(); ++i)
    EXPECT_EQ(r.cases[i].flagged, i == bad) << cases[i].id << ": " << r.cases[i].flag_reason;
  EXPECT_NE(r.cases[bad].flag_reason.find("total external"), std::string::npos) << r.cases[bad].flag_reason;
}

TEST(Calibration, RejectsBadBoundsAndTooFewCases) {
  const auto model = analytic_model();
  auto o = analytic_options();
  o.parameters[0].lower = 20.0;  // initial 10 below the lower bound
  EXPECT_THROW(calibrate(synthetic_cases(0.0, 1), model, o), InvalidInput);
  auto cases = synthetic_cases(0.0, 1);
  for (std::size_t i = 1; i < cases.size(); ++i) cases[i].has_reference = false;  // 2 residuals, 4 parameters
  EXPECT_THROW(calibrate(cases, model, analytic_options()), InvalidInput);
}

// The series check on the main table: at 600 rpm the zero-load speed series
// (Table V) interpolated and the torque series (Table VI) extrapolated to
// zero load agree on the internal loss and disagree on the external one
// (45 W against 22 W extrapolated linearly in the load torque).
TEST(Calibration, SeriesCheckFindsTheTableVVIInconsistency) {
  const auto table = io::load_case_table(std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml");
  const auto model = analytic_model();
  auto cases = calibration_cases(table);
  cases.resize(10);  // the ten reference cases
  auto o = analytic_options();
  o.leave_one_out = false;
  o.parameters.resize(2);  // internal only: the analytic model's external is then constant
  FunctionPredictor m(10, [&](std::size_t i, const std::vector<double>& t) {
    auto l = analytic(points()[i], {t[0], t[1], 6.0, 27.0});
    l.external.resize(5, 0.0);
    return l;
  });
  const auto r = calibrate(cases, m, o);
  bool internal_ok = false, external_bad = false;
  for (const auto& n : r.consistency) {
    if (n.rfind("internal loss at 600 rpm", 0) == 0) internal_ok = n.find(": consistent") != std::string::npos;
    if (n.rfind("total external loss at 600 rpm", 0) == 0) {
      external_bad = n.find("INCONSISTENT") != std::string::npos;
      EXPECT_NE(n.find("45.12 W interpolated"), std::string::npos) << n;
      EXPECT_NE(n.find("ratio 2.0"), std::string::npos) << n;
    }
  }
  EXPECT_TRUE(internal_ok);
  EXPECT_TRUE(external_bad);
}

// The table predictor on the quasi-static loss source (the loss model on the
// quasi-static running state, milliseconds per case): reference losses
// generated at known loss-model parameters (at their own loss-temperature
// fixed points, as the pipeline runs them) are fitted back from the default
// start. The calibration's second pass evaluates the belt temperatures at
// the first pass's values, so the recovery is within 2 %, not exact.
TEST(Calibration, QuasiStaticPredictorRecoversLossModelParameters) {
  auto table = io::load_case_table(std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml");
  table.cases.resize(10);
  PipelineOptions base = table.settings ? *table.settings : PipelineOptions{};
  base.loss_source = LossSource::QuasiStatic;
  const auto params = default_calibration_parameters(LossSource::QuasiStatic);
  std::vector<std::string> keys;
  for (const auto& p : params) keys.push_back(p.key);
  const std::vector<double> truth = {0.6, 0.45, 0.8, 2e7};  // as default_calibration_parameters orders them
  ASSERT_EQ(truth.size(), keys.size());
  PipelineOptions at_truth = base;
  for (std::size_t k = 0; k < keys.size(); ++k) set_setting_value(at_truth, keys[k], truth[k]);
  const auto model = make_table_predictor(table, at_truth, keys, 1, {}, LossTemperature::FixedPoint);
  for (std::size_t i = 0; i < table.cases.size(); ++i) {
    const auto l = model->predict(i, truth);
    auto& g = *table.cases[i].given_losses;
    g.internal = l.internal;
    for (std::size_t j = 0; j < l.external.size(); ++j) g.external[table.cases[i].drive.pulleys[j].name] = l.external[j];
  }
  CalibrationOptions o;
  o.parameters = params;
  o.loss_temperature = LossTemperature::FixedPoint;
  for (auto& p : o.parameters) p.unit.clear();  // filled from the settings table
  const auto r = calibrate_table(table, base, o);
  ASSERT_TRUE(r.converged) << r.solver_report;
  for (std::size_t k = 0; k < truth.size(); ++k)
    EXPECT_NEAR(r.value[k], truth[k], 0.02 * truth[k]) << keys[k] << " ± " << r.standard_error[k] << "; cost " << r.cost
                                                       << "; " << r.solver_report;
  EXPECT_EQ(r.parameters[0].unit, "1");
  EXPECT_EQ(r.parameters[3].unit, "N/m^2");
}

TEST(Calibration, SettingsKeysAreSetByName) {
  PipelineOptions o;
  set_setting_value(o, "dynamics.hysteresis_eta0", 0.3);
  EXPECT_DOUBLE_EQ(o.dynamics.hysteresis.eta0, 0.3);
  set_setting_value(o, "loss_model.flank_slip_coefficient", 0.4);
  EXPECT_DOUBLE_EQ(o.loss_model.flank_slip_coefficient, 0.4);
  set_setting_value(o, "contact_conductance", 750.0);
  EXPECT_DOUBLE_EQ(setting_value(o, "contact_conductance"), 750.0);
  EXPECT_THROW(set_setting_value(o, "dynamics.no_such_key", 1.0), InvalidInput);
  EXPECT_THROW(set_setting_value(o, "losses", 1.0), InvalidInput);  // a choice, not a number
}
