// cases::ResultsWriter: the results folder written case by case (pending rows
// for the unfinished cases), complete case folders with their marker, no
// temporaries after a failed write, --resume / --overwrite / refusal.
// Synthetic records (no solve): the folder logic alone.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vbelt/cases/results_writer.hpp"
#include "vbelt/core/error.hpp"
#include "vbelt/io/yaml_input.hpp"

namespace fs = std::filesystem;
using namespace vbelt;
using namespace vbelt::cases;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The status column of summary.csv, one entry per row.
std::vector<std::string> statuses(const fs::path& dir) {
  std::istringstream in(slurp(dir / "summary.csv"));
  std::string line;
  std::vector<std::string> out;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    out.push_back(line.substr(0, a) + ":" + line.substr(a + 1, b - a - 1));
  }
  return out;
}

CaseRecord record(const CaseTable& t, std::size_t i, bool ok, std::size_t samples = 3) {
  CaseRecord r;
  r.id = t.cases[i].id;
  r.ok = ok;
  r.inputs.driving_speed = t.cases[i].driving_speed;
  if (!ok) r.error = "case '" + r.id + "' failed in stage layout: planted";
  for (std::size_t k = 0; k < samples; ++k) {
    r.thermal.time.push_back(k * 1.0);
    for (auto* v : {&r.thermal.T_max, &r.thermal.T_mean, &r.thermal.T_sensor}) v->push_back(300.0 + k);
  }
  r.losses.source = "given";
  return r;
}

std::size_t count_matching(const fs::path& dir, const std::string& part) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos) ++n;
  return n;
}

}  // namespace

TEST(ResultsWriter, WritesEachCaseAsItEndsAndMarksTheOthersPending) {
  const auto t = io::load_case_table(std::string(VBELT_SOURCE_DIR) + "/tests/data/two_cases.yaml");
  const PipelineOptions o;
  const fs::path d = fresh_dir("vbelt_results_writer_order");
  ResultsWriter w(d.string(), t, o, OutputReuse::Refuse);
  EXPECT_EQ(statuses(d), (std::vector<std::string>{"1:pending", "10:pending"}));
  w.case_done(1, record(t, 1, false));  // the second case ends first
  EXPECT_EQ(statuses(d), (std::vector<std::string>{"1:pending", "10:failed"}));
  EXPECT_FALSE(fs::exists(d / "case_10"));
  w.case_done(0, record(t, 0, true));
  EXPECT_EQ(statuses(d), (std::vector<std::string>{"1:ok", "10:failed"}));
  EXPECT_TRUE(fs::is_regular_file(d / "case_1" / "temperature.csv"));
  EXPECT_NE(slurp(d / "case_1" / "case.json").find("\"written_by\": \"belt_sim\""), std::string::npos);
  EXPECT_EQ(w.finished(), 2u);
  fs::remove_all(d);
}

// A write that fails partway (a file-size limit standing in for a full
// disk): IoError, no case folder and no temporary left, the summary as before.
TEST(ResultsWriter, FailedCaseWriteLeavesNothingHalfWritten) {
  const auto t = io::load_case_table(std::string(VBELT_SOURCE_DIR) + "/tests/data/two_cases.yaml");
  const PipelineOptions o;
  const fs::path d = fresh_dir("vbelt_results_writer_full");
  ResultsWriter w(d.string(), t, o, OutputReuse::Refuse);
  w.case_done(0, record(t, 0, true));
  const std::string before = slurp(d / "summary.csv");
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;  // [bytes] temperature.csv of 20000 samples is larger
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  EXPECT_THROW(w.case_done(1, record(t, 1, true, 20000)), IoError);
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(fs::exists(d / "case_10"));
  EXPECT_EQ(count_matching(d, ".partial"), 0u);
  EXPECT_EQ(count_matching(d, ".tmp"), 0u);
  EXPECT_EQ(slurp(d / "summary.csv"), before);
  EXPECT_TRUE(fs::is_regular_file(d / "case_1" / "case.json"));
  fs::remove_all(d);
}

TEST(ResultsWriter, ReuseIsRefusedResumedOrOverwritten) {
  const auto t = io::load_case_table(std::string(VBELT_SOURCE_DIR) + "/tests/data/two_cases.yaml");
  PipelineOptions o;
  const fs::path d = fresh_dir("vbelt_results_writer_reuse");
  {
    ResultsWriter w(d.string(), t, o, OutputReuse::Refuse);
    w.case_done(0, record(t, 0, true));
    w.case_done(1, record(t, 1, true));
  }
  try {
    ResultsWriter w(d.string(), t, o, OutputReuse::Refuse);
    ADD_FAILURE() << "an earlier run was not refused";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("holds an earlier run"), std::string::npos) << m;
    EXPECT_NE(m.find("--resume"), std::string::npos) << m;
    EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
  }
  {
    ResultsWriter w(d.string(), t, o, OutputReuse::Resume);  // same inputs: both kept
    EXPECT_TRUE(w.kept(0));
    EXPECT_TRUE(w.kept(1));
    EXPECT_EQ(statuses(d), (std::vector<std::string>{"1:ok", "10:ok"}));
  }
  fs::create_directories(d / "notes");
  o.duration *= 2.0;  // changed settings: nothing is kept, the marked folders go
  {
    ResultsWriter w(d.string(), t, o, OutputReuse::Resume);
    EXPECT_FALSE(w.kept(0));
    EXPECT_FALSE(w.kept(1));
    EXPECT_EQ(w.removed().size(), 2u);
    EXPECT_FALSE(fs::exists(d / "case_1"));
    EXPECT_EQ(statuses(d), (std::vector<std::string>{"1:pending", "10:pending"}));
    w.case_done(0, record(t, 0, true));
  }
  {
    ResultsWriter w(d.string(), t, o, OutputReuse::Overwrite);
    EXPECT_FALSE(w.kept(0));
    EXPECT_FALSE(fs::exists(d / "case_1"));
    EXPECT_TRUE(fs::is_directory(d / "notes"));  // not written by belt_sim: left alone
  }
  // a case folder of the table that belt_sim did not write is never removed
  fs::create_directories(d / "case_10");
  EXPECT_THROW(ResultsWriter(d.string(), t, o, OutputReuse::Overwrite), IoError);
  EXPECT_TRUE(fs::is_directory(d / "case_10"));
  EXPECT_THROW(ResultsWriter("", t, o, OutputReuse::Refuse), IoError);
  fs::remove_all(d);
}
