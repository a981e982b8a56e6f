// Life model: the halving rule and Arrhenius against their closed forms,
// Miner accumulation against hand-integrated histories.
#include <gtest/gtest.h>

#include <cmath>

#include "vbelt/core/error.hpp"
#include "vbelt/life/life.hpp"

using namespace vbelt::life;

TEST(Life, HalvingRule) {
  LifeOptions o;
  o.reference_temperature = 313.15;
  EXPECT_DOUBLE_EQ(life_factor(313.15, o), 1.0);
  EXPECT_NEAR(life_factor(323.15, o), 0.5, 1e-12);
  EXPECT_NEAR(life_factor(303.15, o), 2.0, 1e-12);
  EXPECT_NEAR(life_factor(313.15 + 18.0 * 5.0 / 9.0 * 1.8, o), std::exp2(-1.8), 1e-12);
}

TEST(Life, ArrheniusClosedForm) {
  LifeOptions o;
  o.model = LifeModel::Arrhenius;
  o.reference_temperature = 300.0;
  o.activation_energy = 100e3;
  EXPECT_DOUBLE_EQ(life_factor(300.0, o), 1.0);
  // ln(L1/L2) = Ea/R (1/T1 − 1/T2)
  EXPECT_NEAR(std::log(life_factor(310.0, o)), 100e3 / 8.314462618 * (1 / 310.0 - 1 / 300.0), 1e-12);
  EXPECT_LT(life_factor(310.0, o), 1.0);
}

TEST(Life, MinerHistoryAndDutyCycle) {
  LifeOptions o;
  o.reference_temperature = 300.0;
  o.reference_life = 1000.0;
  // Constant temperature: D = t / L.
  EXPECT_NEAR(miner_damage({0, 100, 250}, {310, 310, 310}, o), 250.0 / 500.0, 1e-12);
  // Duty cycle: 60 s at 300 K and 40 s at 320 K → D = 60/1000 + 40/250.
  auto r = duty_cycle_life({{"a", 300.0, 60.0}, {"b", 320.0, 40.0}}, o);
  EXPECT_NEAR(r.damage_per_cycle, 0.06 + 0.16, 1e-12);
  EXPECT_NEAR(r.life, 100.0 / 0.22, 1e-9);
  EXPECT_NEAR(life(r.equivalent_temperature, o), r.life, 1e-6);
  EXPECT_THROW(duty_cycle_life({}, o), vbelt::InvalidInput);
  EXPECT_THROW(duty_cycle_life({{"z", 300.0, 0.0}}, o), vbelt::InvalidInput);
  EXPECT_THROW(life_factor(std::nan(""), o), vbelt::InvalidInput);
}
