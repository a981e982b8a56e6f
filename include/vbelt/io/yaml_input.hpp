// vbeltcore — YAML input for drives and case tables (yaml-cpp).
//
// Every physical value is written with its unit ("133.5 mm", "0.09 kg m^2",
// "16.2 degC"); see core/units.hpp. Unknown keys, missing keys, missing or
// unknown units and out-of-range values are errors (InvalidInput) naming the
// file, line, column and key. File formats: docs/input_format.md.
#pragma once

#include <string>

#include "vbelt/layout/case.hpp"
#include "vbelt/layout/drive.hpp"

namespace vbelt::io {

/// Read a drive file.
Drive load_drive(const std::string& path);
/// Parse drive YAML text; `name` is used as the file name in messages.
Drive parse_drive(const std::string& yaml_text, const std::string& name = "<string>");

/// Read a case table; it names its drive file (relative to itself).
cases::CaseTable load_case_table(const std::string& path);
/// Parse case-table YAML text. `base_dir` resolves the drive file reference.
cases::CaseTable parse_case_table(const std::string& yaml_text, const std::string& name,
                                  const std::string& base_dir);

}  // namespace vbelt::io
