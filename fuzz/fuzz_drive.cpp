// libFuzzer harness: the drive reader (io::parse_drive) on arbitrary YAML
// text. Bad input must come out as a vbelt::Error (InvalidInput, ...); any
// other exception escaping (YAML::Exception, std::out_of_range, bad_alloc)
// or a sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/io/yaml_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)vbelt::io::parse_drive(text, "fuzz_drive.yaml");
  } catch (const vbelt::Error&) {
  }
  return 0;
}
