// The calibration file data/table4.yaml names is current: a fresh fit of
// the table (the documented command's, in process, without leave-one-out:
// the fitted values do not depend on it, and it is most of the time) gives
// the committed values within 1 % or 1e-3 of the bounds' span each, and the
// series check gives the committed findings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "vbelt/cases/calibration.hpp"
#include "vbelt/io/calibration_file.hpp"
#include "vbelt/io/settings.hpp"
#include "vbelt/io/yaml_input.hpp"

using namespace vbelt;

TEST(CalibrationFile, CommittedFileIsCurrent) {
  const std::string table_file = std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml";
  const auto table = io::load_case_table(table_file);
  ASSERT_FALSE(table.calibration_file.empty()) << "data/table4.yaml names no calibration file";
  const auto committed = io::read_calibration_summary(table.calibration_file);
  // As belt_sim calibrate runs it: the table's settings (the calibrated keys
  // are set by the fit itself), the default parameter set, leave-one-out.
  const auto base = cases::read_settings(table_file);
  cases::CalibrationOptions o;
  o.leave_one_out = false;
  const auto r = cases::calibrate_table(table, base, o, 2);
  ASSERT_EQ(r.parameters.size(), committed.keys.size());
  for (std::size_t k = 0; k < r.parameters.size(); ++k) {
    EXPECT_EQ(r.parameters[k].key, committed.keys[k]);
    const auto& p = r.parameters[k];
    const double tol = std::max(1e-2 * std::abs(committed.value[k]), 1e-3 * (p.upper - p.lower));
    EXPECT_NEAR(r.value[k], committed.value[k], tol)
        << r.parameters[k].key << ": regenerate data/calibration/table4.yaml (docs/model/calibration.md)";
  }
  EXPECT_EQ(r.consistency, committed.consistency);
}
