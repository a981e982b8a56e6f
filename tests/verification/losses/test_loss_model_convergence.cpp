// The loss model's mechanisms converge with the resolution of the
// mechanics they are fed by (docs/model/losses.md). Two V-grooved pulleys,
// r = 100 mm, 300 rpm, 10 N m, 300 N installed, steady solver at node
// spacings 4, 2 and 1 mm, per pulley: seating and flank micro-slip (fed
// by the span tensions), the section distortion (fed by the belt speed
// alone) and the internal loss stay within 1 % over the
// three spacings (measured 0.6 %); creep (the chain's friction + the
// radial term) converges at first order, the change shrinking more than 2×
// per halving and below 5 % from 2 to 1 mm (measured 3.1×, 3.8 %: the
// chain friction's own convergence, SteadyPhysics.LossesConvergeUnderRefinement).
#include <gtest/gtest.h>

#include <cmath>

#include "../dynamics/two_pulley.hpp"
#include "vbelt/cases/pipeline.hpp"
#include "vbelt/layout/layout.hpp"
#include "vbelt/losses/loss_model.hpp"

using namespace vbelt;
using namespace vbelt::testing;

namespace {

losses::LossEvaluation evaluate_at(const Drive& d, double spacing) {
  dynamics::DynamicsOptions o;
  o.num_nodes = 20;
  o.steady.node_spacing = spacing;
  const auto r = dynamics::solve_steady(d, loaded_point(300, 10.0, 300.0), o);
  EXPECT_EQ(r.report.status, dynamics::SteadyStatus::Settled) << r.report.message;
  std::vector<double> friction, damping;
  for (const auto& p : r.average.pulleys) {
    friction.push_back(p.friction_loss);
    damping.push_back(p.contact_damping_loss);
  }
  const auto state = cases::loss_state(d, layout::compute_layout(d), r.average.span_tension, friction, damping,
                                       r.belt_speed);
  losses::LossModelOptions m;
  return losses::evaluate_losses(state, m, 330.0);
}

}  // namespace

TEST(LossModelConvergence, EveryMechanismConvergesWithNodeSpacing) {
  const Drive d = two_pulley_drive(0.1);
  const auto h4 = evaluate_at(d, 4e-3), h2 = evaluate_at(d, 2e-3), h1 = evaluate_at(d, 1e-3);
  using Get = double (*)(const losses::WrapLosses&);
  const std::pair<const char*, Get> mechanisms[] = {
      {"creep", [](const losses::WrapLosses& w) { return w.creep; }},
      {"seating", [](const losses::WrapLosses& w) { return w.seating; }},
      {"flank", [](const losses::WrapLosses& w) { return w.flank; }},
      {"distortion", [](const losses::WrapLosses& w) { return w.distortion; }},
  };
  for (std::size_t j = 0; j < 2; ++j)
    for (const auto& [name, get] : mechanisms) {
      const double a = get(h4.wraps[j]), b = get(h2.wraps[j]), c = get(h1.wraps[j]);
      SCOPED_TRACE(std::string(name) + " pulley " + std::to_string(j) + ": " + std::to_string(a) + " / " +
                   std::to_string(b) + " / " + std::to_string(c) + " W");
      EXPECT_GT(c, 0.0);
      if (std::string(name) == "creep") {
        // The chain's friction: first-order convergence (ratio ≈ 3 per halving).
        EXPECT_LT(std::abs(b - c), 0.05 * c);
        EXPECT_LT(std::abs(b - c), std::abs(a - b) / 2.0);
      } else {
        // Fed by the span tensions alone: flat within 1 % over 4–1 mm.
        EXPECT_LT(std::abs(b - c), 0.01 * c);
        EXPECT_LT(std::abs(a - c), 0.01 * c);
      }
    }
  EXPECT_NEAR(h2.internal(), h1.internal(), 0.01 * h1.internal());
}
