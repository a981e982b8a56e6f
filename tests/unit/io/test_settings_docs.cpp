// docs/input_format.md holds the settings table printed from the options
// tables (cases::settings_markdown(), `belt_sim --list-settings`): a field
// added, renamed or given another default or range must be reflected there.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "vbelt/io/settings.hpp"

TEST(SettingsDocs, InputFormatHoldsThePrintedSettingsTable) {
  std::ifstream in(std::string(VBELT_SOURCE_DIR) + "/docs/input_format.md");
  ASSERT_TRUE(in) << "docs/input_format.md not found";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string begin = "<!-- settings-table:begin -->\n", end = "<!-- settings-table:end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string table = doc.substr(a + begin.size(), b - a - begin.size());
  EXPECT_EQ(table, vbelt::cases::settings_markdown())
      << "regenerate the table with `belt_sim --list-settings` between the markers";
}
