// Bindings of vbelt/io: YAML readers for drives and case tables.
// Every value in the files carries its unit; errors raise InvalidInputError
// naming file:line:column and the key (IoError if a file cannot be read).
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bindings.hpp"
#include "vbelt/io/yaml_input.hpp"

namespace vbelt::python {

void init_io(py::module_& m) {
  using namespace pybind11::literals;
  using release = py::call_guard<py::gil_scoped_release>;
  using std::filesystem::path;

  m.def("load_drive", [](const path& p) { return io::load_drive(p.string()); }, "path"_a, release(),
        "Read a drive YAML file (docs/input_format.md) into a Drive (SI).");
  m.def("drive_from_yaml_text", &io::parse_drive, "text"_a, "name"_a = "<string>", release(),
        "Parse drive YAML text; `name` is used as the file name in error messages.");
  m.def("load_case_table", [](const path& p) { return io::load_case_table(p.string()); }, "path"_a, release(),
        "Read a case table YAML file; its drive file is resolved relative to it.");
  m.def("case_table_from_yaml_text",
        [](const std::string& text, const std::string& name, const path& base_dir) {
          return io::parse_case_table(text, name, base_dir.string());
        },
        "text"_a, "name"_a = "<string>", "base_dir"_a = path("."), release(),
        "Parse case-table YAML text; `base_dir` resolves the drive file it names.");
}

}  // namespace vbelt::python
