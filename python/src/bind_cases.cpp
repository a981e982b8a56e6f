// Bindings of vbelt/cases: operating cases and case tables (paper Table IV).
#include <pybind11/stl_bind.h>

#include "bindings.hpp"
#include "vbelt/cases/case_table.hpp"
#include "vbelt/cases/report.hpp"
#include "vbelt/cases/static_state.hpp"

namespace vbelt::python {

void init_cases(py::module_& m) {
  using namespace vbelt::cases;
  using namespace pybind11::literals;

  py::native_enum<TensionMeaning>(m, "TensionMeaning", "enum.Enum",
                                  "What a case's tension means (DESIGN §2).")
      .value("SLACK_SPAN", TensionMeaning::SlackSpan,
             "Tension of the span leaving the driving pulley, held by the tensioner.")
      .value("INSTALLED", TensionMeaning::Installed, "Uniform static span tension at rest.")
      .value("HUB_FORCE", TensionMeaning::HubForce, "Belt force on the tensioner pulley at rest.")
      .finalize();

  py::class_<GivenLosses> given(m, "GivenLosses", "Loss values given in the case file [W].");
  def_kwargs_init<GivenLosses>(given);
  given.def_readwrite("external", &GivenLosses::external, "Friction loss per pulley name [W] (dict, copied).")
      .def_readwrite("internal", &GivenLosses::internal, "Internal (hysteresis) loss [W].");

  py::class_<Case> c(m, "Case", "One operating point: driving speed, load torques, belt tension, drive.");
  def_kwargs_init<Case>(c);
  c.def_readwrite("id", &Case::id, "Case id, e.g. '1' or 'extreme'.")
      .def_readwrite("driving_speed", &Case::driving_speed, "Driving pulley speed [rad/s].")
      .def_readwrite("load_torque", &Case::load_torque,
                     "Load torque per driven pulley name [N m] (dict, copied: assign a new dict to change it).")
      .def_readwrite("tension", &Case::tension, "Belt tension [N]; meaning given by tension_meaning.")
      .def_readwrite("tension_meaning", &Case::tension_meaning, "TensionMeaning.")
      .def_readwrite("duration", &Case::duration, "Duration in a duty cycle [s] (0 = not given).")
      .def_readwrite("given_losses", &Case::given_losses, "GivenLosses or None (copied).")
      .def_readwrite("drive", &Case::drive, "The drive with this case's overrides applied (by reference).")
      .def_readwrite("where", &Case::where, "Where the case is defined.")
      .def("copy", [](const Case& self) { return Case(self); }, "A deep copy.")
      .def("__copy__", [](const Case& self) { return Case(self); })
      .def("__deepcopy__", [](const Case& self, py::dict) { return Case(self); }, "memo"_a);

  py::bind_vector<std::vector<Case>>(m, "CaseList", "List of cases (by reference).");
  py::implicitly_convertible<py::list, std::vector<Case>>();
  py::implicitly_convertible<py::tuple, std::vector<Case>>();

  py::class_<CaseTable> t(m, "CaseTable", "A table of operating cases on one drive.");
  def_kwargs_init<CaseTable>(t);
  t.def_readwrite("source_file", &CaseTable::source_file, "The case table file.")
      .def_readwrite("drive_file", &CaseTable::drive_file, "The drive file it references (resolved path).")
      .def_readwrite("title", &CaseTable::title, "Title.")
      .def_readwrite("cases", &CaseTable::cases, "Cases (CaseList, by reference).")
      .def("__len__", [](const CaseTable& self) { return self.cases.size(); })
      .def("case", [](CaseTable& self, const std::string& id) -> Case& {
             for (auto& cs : self.cases)
               if (cs.id == id) return cs;
             throw py::key_error("no case with id '" + id + "'");
           },
           "id"_a, py::return_value_policy::reference_internal, "The case with this id (by reference).")
      .def("copy", [](const CaseTable& self) { return CaseTable(self); }, "A deep copy.")
      .def("__copy__", [](const CaseTable& self) { return CaseTable(self); })
      .def("__deepcopy__", [](const CaseTable& self, py::dict) { return CaseTable(self); }, "memo"_a);

  py::class_<StaticState>(m, "StaticState", "The drive at rest under a case's installed tension.")
      .def_readonly("span_tension", &StaticState::span_tension, "Uniform span tension at rest [N].")
      .def_readonly("layout", &StaticState::layout, "Layout at rest (tensioner solved, if any).")
      .def_readonly("target_length", &StaticState::target_length, "Stretched belt length solved for [m].");
  m.def("static_state", &static_state, "case"_a, py::call_guard<py::gil_scoped_release>(),
        "Layout at rest of a case (tensioner solved for the stretched length); raises "
        "InvalidInputError naming the case if the belt cannot close within the travel.");
  m.def("layout_report", &layout_report, "case"_a, "state"_a,
        "Text table of a case at rest: span lengths, wrap angles and sides, total length, tensioner angle.");
}

}  // namespace vbelt::python
