// belt_sim — run a case table through the vbeltcore pipeline.
// Thin client: parse arguments (CLI11), call the library, report.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

#include "vbelt/cases/report.hpp"
#include "vbelt/cases/static_state.hpp"
#include "vbelt/core/error.hpp"
#include "vbelt/io/yaml_input.hpp"

int main(int argc, char** argv) {
  CLI::App app{"belt_sim: V-belt drive layout, losses, temperature and life for a case table"};
  std::string case_file;
  bool layout_only = false;
  app.add_option("--case", case_file, "case table YAML file (references its drive file)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_flag("--layout-only", layout_only, "print the layout table of each case and stop");
  app.footer("Units: every value in the input files carries its unit (e.g. '133.5 mm').\n"
             "Exit status: 0 all cases ran, 1 a case failed, 2 bad input or usage.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  vbelt::cases::CaseTable table;
  try {
    table = vbelt::io::load_case_table(case_file);
  } catch (const vbelt::Error& e) {
    std::cerr << "belt_sim: " << e.what() << "\n";
    return 2;
  }
  int failed = 0;
  for (const auto& c : table.cases) {
    try {
      const auto st = vbelt::cases::static_state(c);
      std::cout << vbelt::cases::layout_report(c, st) << "\n";
    } catch (const vbelt::Error& e) {
      std::cerr << "belt_sim: case " << c.id << ": " << e.what() << "\n";
      ++failed;
    }
  }
  (void)layout_only;
  return failed ? 1 : 0;
}
