// The paper-reference reader (data/paper_reference.yaml) refuses a file of
// the wrong shape with one InvalidInput naming file:line, the key and what
// it found, instead of a parser exception.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/losses/paper_reference.hpp"

using namespace vbelt;

namespace {

std::string message_for(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "paper_reference_" + name + ".yaml";
  std::ofstream(path) << text;
  try {
    losses::load_paper_reference(path);
  } catch (const InvalidInput& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "no error";
}

}  // namespace

TEST(PaperReference, WrongShapesAreNamedErrors) {
  const std::string scalar = message_for("scalar", "5\n");
  EXPECT_NE(scalar.find("paper_reference_scalar.yaml:1"), std::string::npos) << scalar;
  EXPECT_NE(scalar.find("expected a mapping holding 'driving_pulley', got the value '5'"), std::string::npos) << scalar;
  const std::string belt = message_for("belt", "driving_pulley: 7\n");
  EXPECT_NE(belt.find("pitch_diameter_mm"), std::string::npos) << belt;
  EXPECT_NE(belt.find("got the value '7'"), std::string::npos) << belt;
  const std::string missing = message_for("missing", "driving_pulley: {pitch_diameter_mm: 133.5}\n");
  EXPECT_NE(missing.find("pulley_material"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing key"), std::string::npos) << missing;
}

TEST(PaperReference, TheShippedFileLoads) {
  const auto r = losses::load_paper_reference(std::string(VBELT_SOURCE_DIR) + "/data/paper_reference.yaml");
  EXPECT_EQ(r.cases.size(), 10u);
  EXPECT_NEAR(r.driving_pitch_radius, 0.06675, 1e-12);
}
