// Private: the `settings:` block of a case-table file, read from its YAML node
// (by cases::read_settings and by io::parse_case_table, which stores it in the
// table and its cases).
#pragma once

#include <string>

#include "vbelt/io/settings.hpp"
#include "yaml_reader.hpp"

namespace vbelt::io::detail {

/// PipelineOptions from a `settings:` mapping of `case_file`; fields not given
/// keep `base`'s values. Throws InvalidInput naming file:line:column and key.
cases::PipelineOptions read_settings_node(const YAML::Node& settings, const std::string& case_file,
                                          cases::PipelineOptions base);

/// The keys of a `settings:` mapping read into `o`, without validation (for
/// cases::apply_settings, which validates once after all assignments).
/// `source` names the input in messages.
void read_settings_fields(const YAML::Node& settings, const std::string& source, cases::PipelineOptions& o);

/// The path of the calibration file a case table names (`calibration:`,
/// relative to the table `case_file`); InvalidInput naming the place when it
/// is not a file name or does not exist.
std::string calibration_path(const YAML::Node& ref, const std::string& case_file);

}  // namespace vbelt::io::detail
