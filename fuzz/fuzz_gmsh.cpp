// libFuzzer harness: the Gmsh .msh reader (thermal::read_gmsh). The reader
// takes a path, so each input is written to a file of this process in the
// temporary directory first. Bad input must come out as a vbelt::Error; any
// other exception or a sanitizer report is a finding.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/thermal/gmsh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("vbelt_fuzz_gmsh_" + std::to_string(::getpid()) + ".msh")).string();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)vbelt::thermal::read_gmsh(path);
  } catch (const vbelt::Error&) {
  }
  return 0;
}
