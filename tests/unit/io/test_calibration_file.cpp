// A case table's `calibration:` file: its overrides become settings (on top
// of the table's own), and bad keys or values name the calibration file's
// line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/io/calibration_file.hpp"
#include "vbelt/io/settings.hpp"
#include "vbelt/io/yaml_input.hpp"

using namespace vbelt;
namespace fs = std::filesystem;

namespace {

// A folder per test (the tests of this file run in parallel processes).
fs::path folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vbelt_calibration_file_" + name);
  fs::remove_all(d);
  fs::create_directories(d / "calibration");
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The table: the repository's drive, one case, the settings and a calibration reference.
std::string table_text(const std::string& settings) {
  return "drive: " + std::string(VBELT_SOURCE_DIR) + "/data/drive_4lz6a.yaml\n" + settings +
         "calibration: calibration/fit.yaml\n"
         "cases:\n  - id: a\n    speed: 600 rpm\n    tension: 120 N\n";
}

}  // namespace

// The InvalidInput message of loading the case table `table` (empty, and a
// test failure, when it loads).
static std::string load_error(const fs::path& table) {
  try {
    io::load_case_table(table.string());
  } catch (const InvalidInput& e) {
    return e.what();
  }
  ADD_FAILURE() << "loading " << table << " gave no error";
  return "";
}

TEST(CalibrationFile, OverridesApplyOnTopOfTheTableSettings) {
  const auto d = folder("apply");
  write(d / "calibration/fit.yaml",
        "command: x\noverrides:\n  dynamics.hysteresis_eta0: 0.25\n  contact_conductance: 750 W/(m^2 K)\n");
  write(d / "table.yaml", table_text("settings:\n  duration: 600 s\n  contact_conductance: 400 W/(m^2 K)\n"));
  const auto table = io::load_case_table((d / "table.yaml").string());
  ASSERT_TRUE(table.settings);
  EXPECT_DOUBLE_EQ(table.settings->dynamics.hysteresis.eta0, 0.25);
  EXPECT_DOUBLE_EQ(table.settings->contact_conductance, 750.0);  // the calibration wins over settings:
  EXPECT_DOUBLE_EQ(table.settings->duration, 600.0);             // the rest of settings: stays
  EXPECT_EQ(fs::path(table.calibration_file).filename(), "fit.yaml");
  // belt_sim reads the settings of the file itself: the same values.
  const auto o = cases::read_settings((d / "table.yaml").string());
  EXPECT_DOUBLE_EQ(o.dynamics.hysteresis.eta0, 0.25);
  EXPECT_DOUBLE_EQ(o.contact_conductance, 750.0);
}

TEST(CalibrationFile, UnknownKeyNamesTheCalibrationFileLine) {
  const auto d = folder("unknown");
  write(d / "calibration/fit.yaml", "overrides:\n  dynamics.hysteresis_eta0: 0.25\n  dynamics.no_such: 3\n");
  write(d / "table.yaml", table_text(""));
  const std::string m = load_error(d / "table.yaml");
  EXPECT_NE(m.find("fit.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("dynamics.no_such"), std::string::npos) << m;
}

TEST(CalibrationFile, BadUnitAndRangeNameTheCalibrationFileLine) {
  const auto d = folder("unit");
  write(d / "calibration/fit.yaml", "overrides:\n  contact_conductance: 750 W\n");
  write(d / "table.yaml", table_text(""));
  const std::string m = load_error(d / "table.yaml");
  EXPECT_NE(m.find("fit.yaml:2:"), std::string::npos) << m;
  write(d / "calibration/fit.yaml", "overrides:\n  dynamics.hysteresis_eta0: 5\n");
  EXPECT_THROW(io::load_case_table((d / "table.yaml").string()), InvalidInput);
}

TEST(CalibrationFile, MissingFileNamesTheTableLine) {
  const auto d = folder("missing");
  write(d / "table.yaml", table_text(""));
  const std::string m = load_error(d / "table.yaml");
  EXPECT_NE(m.find("table.yaml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("does not exist"), std::string::npos) << m;
}
