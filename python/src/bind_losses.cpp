// Bindings of vbelt/losses: the cycle-averaged power losses hand-over type.
#include "bindings.hpp"
#include "vbelt/losses/power_losses.hpp"

namespace vbelt::python {

void init_losses(py::module_& m) {
  using namespace vbelt::losses;
  py::class_<PowerLosses> p(m, "PowerLosses", "Cycle-averaged heat sources of a drive [W].");
  def_kwargs_init<PowerLosses>(p);
  p.def_readwrite("pulley_names", &PowerLosses::pulley_names, "Pulley names in route order.")
      .def_readwrite("external", &PowerLosses::external, "External (friction) loss per pulley [W] (list, copied).")
      .def_readwrite("internal", &PowerLosses::internal, "Internal (hysteresis + damping) loss of the belt [W].")
      .def_readwrite("source", &PowerLosses::source, "Provenance: 'dynamics', 'given', ...")
      .def("external_total", &PowerLosses::external_total, "Sum of external losses P_fn [W] (paper eq. 5).")
      .def("external_by_pulley",
           [](const PowerLosses& self) {
             py::dict d;
             for (std::size_t i = 0; i < self.pulley_names.size() && i < self.external.size(); ++i)
               d[py::str(self.pulley_names[i])] = self.external[i];
             return d;
           },
           "External loss per pulley name [W] as a dict.");
}

}  // namespace vbelt::python
