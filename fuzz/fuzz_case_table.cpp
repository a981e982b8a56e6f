// libFuzzer harness: the case-table reader (io::parse_case_table) on
// arbitrary YAML text, relative drive names resolved in the source tree's
// data/ (so "drive: drive_4lz6a.yaml" reads the study's drive, and its
// overrides, defaults and settings are exercised). Bad input must come out
// as a vbelt::Error; any other exception or a sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/io/yaml_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)vbelt::io::parse_case_table(text, "fuzz_cases.yaml", VBELT_FUZZ_DATA_DIR);
  } catch (const vbelt::Error&) {
  }
  return 0;
}
