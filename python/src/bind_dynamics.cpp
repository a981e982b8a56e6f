// Bindings of vbelt/dynamics: the belt-chain dynamics (the heat-source model,
// docs/model/dynamics.md, docs/model/losses.md). Histories are numpy arrays: time (k,), per-span or
// per-pulley quantities (num_spans | num_pulleys, k); cycle averages as
// plain numbers, per-pulley results and a dict of losses [W].
#include "bindings.hpp"
#include "vbelt/dynamics/dynamics.hpp"

namespace vbelt::python {
namespace {

using namespace vbelt::dynamics;
using namespace pybind11::literals;

py::array_t<double> rows_array(const std::vector<std::vector<double>>& rows) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  const py::ssize_t k = n ? static_cast<py::ssize_t>(rows[0].size()) : 0;
  for (const auto& r : rows)
    if (static_cast<py::ssize_t>(r.size()) != k) throw std::runtime_error("ragged history rows");
  py::array_t<double> a({n, k});
  for (py::ssize_t i = 0; i < n; ++i) std::copy(rows[i].begin(), rows[i].end(), a.mutable_data(i, 0));
  return a;
}

py::dict losses_dict(const CycleAverages& a) {
  py::dict d, ext;
  for (const auto& p : a.pulleys) {
    py::dict q;
    q["friction"] = p.friction_loss;
    q["contact_damping"] = p.contact_damping_loss;
    q["total"] = p.external_loss();
    ext[py::str(p.name)] = q;
  }
  d["input_power"] = a.input_power;
  d["output_power"] = a.output_power();
  d["external"] = ext;
  d["external_total"] = a.external_loss();
  d["axial_damper"] = a.axial_damper_loss;
  d["bending_damper"] = a.bending_damper_loss;
  d["bending_hysteresis"] = a.bending_hysteresis_loss;
  d["tension_hysteresis"] = a.tension_hysteresis_loss;
  d["internal_total"] = a.internal_loss();
  d["arm"] = a.arm_loss;
  d["energy_rate"] = a.energy_rate;
  d["energy_residual"] = a.energy_residual;
  return d;
}

}  // namespace

void init_dynamics(py::module_& m) {
  py::class_<OperatingPoint> op(m, "OperatingPoint", "One operating point (speed, load torques, tension).");
  def_kwargs_init<OperatingPoint>(op);
  op.def_readwrite("driving_speed", &OperatingPoint::driving_speed, "Driving pulley speed [rad/s], > 0.")
      .def_readwrite("load_torque", &OperatingPoint::load_torque, "Load torque per pulley name [N m] (dict, copied).")
      .def_readwrite("tension", &OperatingPoint::tension, "[N], meaning given by tension_meaning.")
      .def_readwrite("tension_meaning", &OperatingPoint::tension_meaning, "TensionMeaning.");

  py::native_enum<DynamicsMethod>(m, "DynamicsMethod", "enum.Enum", "How the steady state is reached.")
      .value("TRANSIENT", DynamicsMethod::Transient)
      .value("STEADY", DynamicsMethod::Steady)
      .finalize();

  py::class_<DynamicsOptions> o(m, "DynamicsOptions", "Options of the dynamic simulation (SI).");
  def_kwargs_init<DynamicsOptions>(o);
  o.def_readwrite("num_nodes", &DynamicsOptions::num_nodes, "Belt nodes N [-], >= 20.")
      .def_readwrite("rtol", &DynamicsOptions::rtol, "CVODE relative tolerance [-].")
      .def_readwrite("atol_position", &DynamicsOptions::atol_position, "Absolute tolerance of positions [m], [rad].")
      .def_readwrite("atol_velocity", &DynamicsOptions::atol_velocity, "Absolute tolerance of velocities [m/s], [rad/s].")
      .def_readwrite("max_step", &DynamicsOptions::max_step, "Maximum internal step [s].")
      .def_readwrite("max_order", &DynamicsOptions::max_order, "Maximum BDF order 1..5.")
      .def_readwrite("max_nonlin_iters", &DynamicsOptions::max_nonlin_iters, "Newton iterations per step.")
      .def_readwrite("nonlin_conv_coef", &DynamicsOptions::nonlin_conv_coef, "Newton convergence coefficient.")
      .def_readwrite("lsetup_frequency", &DynamicsOptions::lsetup_frequency, "Steps between linear-solver setups.")
      .def_readwrite("jac_eval_frequency", &DynamicsOptions::jac_eval_frequency, "Steps between Jacobian evaluations.")
      .def_readwrite("output_interval", &DynamicsOptions::output_interval, "Sampling interval of the histories [s].")
      .def_readwrite("ramp_time", &DynamicsOptions::ramp_time, "Speed/torque ramp from rest [s].")
      .def_readwrite("settle_time", &DynamicsOptions::settle_time, "Time at rest before the ramp [s].")
      .def_readwrite("max_revolutions", &DynamicsOptions::max_revolutions, "Give up after this many revolutions.")
      .def_readwrite("min_revolutions", &DynamicsOptions::min_revolutions, "Revolutions before settling is tested.")
      .def_readwrite("steady_tolerance", &DynamicsOptions::steady_tolerance, "Relative change of cycle averages [-].")
      .def_readwrite("stiction_velocity", &DynamicsOptions::stiction_velocity, "v_s [m/s]; <= 0: the drive's.")
      .def_readwrite("arm_stiction_rate", &DynamicsOptions::arm_stiction_rate, "Pivot friction regularization [rad/s].")
      .def_readwrite("tensioner_friction_torque", &DynamicsOptions::tensioner_friction_torque,
                     "Pivot Coulomb torque [N m]; < 0: the drive's.")
      .def_readwrite("contact_points", &DynamicsOptions::contact_points, "Gauss points per contact piece (B-spline belt surface) [-], 1..6.")
      .def_readwrite("contact_margin", &DynamicsOptions::contact_margin, "Broad-phase contact margin [m].")
      .def_readwrite("stop_stiffness", &DynamicsOptions::stop_stiffness, "Travel-stop stiffness [N m/rad].")
      .def_readwrite("stop_damping", &DynamicsOptions::stop_damping, "Travel-stop damping [N m s/rad].")
      .def_readwrite("reference_spacing", &DynamicsOptions::reference_spacing,
                     "Node spacing of k_c and c_p [m]; 0: the drive's, else L0/200.")
      .def_readwrite("hysteresis_eta0", &DynamicsOptions::hysteresis_eta0, "Loss factor at f0 [-] (0 disables).")
      .def_readwrite("hysteresis_f0", &DynamicsOptions::hysteresis_f0, "Reference frequency [Hz].")
      .def_readwrite("hysteresis_n", &DynamicsOptions::hysteresis_n, "Frequency exponent [-].")
      .def_readwrite("hysteresis_tension_eta", &DynamicsOptions::hysteresis_tension_eta,
                     "Loss factor of tension cycles [-]; < 0: same as bending.")
      .def_readwrite("curvature_threshold", &DynamicsOptions::curvature_threshold, "Curvature reversal threshold [1/m].")
      .def_readwrite("strain_threshold", &DynamicsOptions::strain_threshold, "Strain reversal threshold [-].")
      .def_readwrite("contact_on_wraps_only", &DynamicsOptions::contact_on_wraps_only,
                     "Restrict contact to each pulley's static wrap arc +- wrap_margin_angle.")
      .def_readwrite("wrap_margin_angle", &DynamicsOptions::wrap_margin_angle, "[rad].")
      .def_readwrite("initial_loaded", &DynamicsOptions::initial_loaded,
                     "With initial_spin: start from the loaded running state (torque-balance span tensions, "
                     "creep-theory wrap profiles), loads from t = 0.")
      .def_readwrite("initial_spin", &DynamicsOptions::initial_spin,
                     "Start with belt and pulleys at the nominal speeds; only the load torques ramp.")
      .def_readwrite("record_histories", &DynamicsOptions::record_histories, "Keep the time histories.")
      .def_readwrite("method", &DynamicsOptions::method,
                     "How the pipeline reaches the steady state: TRANSIENT (simulate) or STEADY (solve_steady).")
      .def_readwrite("steady_node_spacing", &DynamicsOptions::steady_node_spacing,
                     "solve_steady: largest node spacing [m]; N = max(num_nodes, L/spacing) (0: num_nodes).")
      .def_readwrite("steady_max_iterations", &DynamicsOptions::steady_max_iterations,
                     "solve_steady: Newton iterations allowed in all.")
      .def("validate", &DynamicsOptions::validate, "InvalidInputError naming the field, value and range.");

  py::native_enum<SteadyStatus>(m, "SteadyStatus", "enum.Enum", "Whether the run reached steady state.")
      .value("SETTLED", SteadyStatus::Settled)
      .value("NOT_SETTLED", SteadyStatus::NotSettled)
      .finalize();

  py::class_<DynamicsReport>(m, "DynamicsReport", "Summary of a dynamics run.")
      .def_readonly("status", &DynamicsReport::status)
      .def_readonly("message", &DynamicsReport::message)
      .def_readonly("time_reached", &DynamicsReport::time_reached, "[s].")
      .def_readonly("revolutions", &DynamicsReport::revolutions)
      .def_readonly("max_relative_change", &DynamicsReport::max_relative_change, "[-].")
      .def_readonly("num_steps", &DynamicsReport::num_steps, "simulate: CVODE steps (0 from solve_steady).")
      .def_readonly("num_rhs_evals", &DynamicsReport::num_rhs_evals, "simulate: right-hand-side evaluations.")
      .def_readonly("num_jac_evals", &DynamicsReport::num_jac_evals, "Jacobian evaluations (both solvers).")
      .def_readonly("num_lin_setups", &DynamicsReport::num_lin_setups, "simulate: linear solver setups.")
      .def_readonly("num_nonlin_iters", &DynamicsReport::num_nonlin_iters, "simulate: CVODE's Newton iterations.")
      .def_readonly("num_nonlin_conv_fails", &DynamicsReport::num_nonlin_conv_fails,
                    "simulate: Newton convergence failures.")
      .def_readonly("num_err_test_fails", &DynamicsReport::num_err_test_fails, "simulate: error test failures.")
      .def_readonly("num_newton_iterations", &DynamicsReport::num_newton_iterations,
                    "solve_steady: Newton iterations in all, pseudo-transient steps included (0 from simulate).")
      .def_readonly("num_ptc_steps", &DynamicsReport::num_ptc_steps,
                    "solve_steady: pseudo-transient continuation steps.")
      .def_readonly("num_residual_evals", &DynamicsReport::num_residual_evals,
                    "solve_steady: evaluations of the steady residual.")
      .def_readonly("wall_time", &DynamicsReport::wall_time, "[s].")
      .def_readonly("jacobian_time", &DynamicsReport::jacobian_time, "[s].")
      .def_readonly("linear_solve_time", &DynamicsReport::linear_solve_time, "[s].")
      .def_readonly("rhs_time", &DynamicsReport::rhs_time, "[s].");

  py::class_<TimeHistory>(m, "TimeHistory", "Time histories sampled every output_interval.")
      .def_property_readonly("time", [](const TimeHistory& h) { return to_array(h.time); }, "float64 (k,) [s].")
      .def_property_readonly("span_tension", [](const TimeHistory& h) { return rows_array(h.span_tension); },
                             "Mid-span axial force, float64 (num_spans, k) [N].")
      .def_property_readonly("pulley_speed", [](const TimeHistory& h) { return rows_array(h.pulley_speed); },
                             "|omega|, float64 (num_pulleys, k) [rad/s].")
      .def_property_readonly("slip", [](const TimeHistory& h) { return rows_array(h.slip); },
                             "1 - |omega_j| r_j/(|omega_d| r_d), float64 (num_pulleys, k) [-].")
      .def_property_readonly("tensioner_angle", [](const TimeHistory& h) { return to_array(h.tensioner_angle); },
                             "Arm angle, float64 (k,) [rad] (empty without tensioner).")
      .def_property_readonly("tensioner_force", [](const TimeHistory& h) { return to_array(h.tensioner_force); },
                             "Belt force on the tensioner pulley, float64 (k,) [N].")
      .def_property_readonly("input_power", [](const TimeHistory& h) { return to_array(h.input_power); },
                             "Driving power, float64 (k,) [W].")
      .def_property_readonly("belt_speed", [](const TimeHistory& h) { return to_array(h.belt_speed); },
                             "Belt speed at mid-span of span 0, float64 (k,) [m/s].");

  py::class_<PulleyResult>(m, "PulleyResult", "Cycle-averaged results of one pulley.")
      .def_readonly("name", &PulleyResult::name)
      .def_readonly("speed", &PulleyResult::speed, "Mean |omega| [rad/s].")
      .def_readonly("slip", &PulleyResult::slip, "[-].")
      .def_readonly("torque", &PulleyResult::torque, "Mean belt torque along its rotation [N m].")
      .def_readonly("output_power", &PulleyResult::output_power, "[W].")
      .def_readonly("friction_loss", &PulleyResult::friction_loss, "[W].")
      .def_readonly("contact_damping_loss", &PulleyResult::contact_damping_loss, "[W].")
      .def("external_loss", &PulleyResult::external_loss, "friction + contact damping [W].");

  py::class_<CycleAverages>(m, "CycleAverages", "Cycle averages over the last revolution.")
      .def_readonly("period", &CycleAverages::period, "[s].")
      .def_readonly("input_power", &CycleAverages::input_power, "[W].")
      .def_readonly("pulleys", &CycleAverages::pulleys, "List of PulleyResult (route order).")
      .def_property_readonly("span_tension", [](const CycleAverages& a) { return to_array(a.span_tension); },
                             "Mean mid-span tension per span, float64 (num_spans,) [N].")
      .def_readonly("axial_damper_loss", &CycleAverages::axial_damper_loss, "[W].")
      .def_readonly("bending_damper_loss", &CycleAverages::bending_damper_loss, "[W].")
      .def_readonly("arm_loss", &CycleAverages::arm_loss, "[W].")
      .def_readonly("bending_hysteresis_loss", &CycleAverages::bending_hysteresis_loss, "[W].")
      .def_readonly("tension_hysteresis_loss", &CycleAverages::tension_hysteresis_loss, "[W].")
      .def_readonly("energy_rate", &CycleAverages::energy_rate, "[W].")
      .def_readonly("energy_start", &CycleAverages::energy_start, "[J].")
      .def_readonly("energy_end", &CycleAverages::energy_end, "[J].")
      .def_readonly("energy_residual", &CycleAverages::energy_residual, "[W].")
      .def_readonly("tensioner_angle", &CycleAverages::tensioner_angle, "[rad].")
      .def_readonly("tensioner_force", &CycleAverages::tensioner_force, "[N].")
      .def_readonly("loss_factor", &CycleAverages::loss_factor, "[-].")
      .def("internal_loss", &CycleAverages::internal_loss, "Belt dampers + hysteresis [W].")
      .def("external_loss", &CycleAverages::external_loss, "Sum over pulleys [W].")
      .def("output_power", &CycleAverages::output_power, "[W].")
      .def("losses", &losses_dict, "All cycle-averaged powers [W] as a dict (external per pulley, internal parts).");

  py::class_<BeltState>(m, "BeltState", "The belt at the last sample of a run, one entry per node.")
      .def_readonly("time", &BeltState::time, "[s].")
      .def_property_readonly("x", [](const BeltState& b) { return to_array(b.x); }, "float64 (N,) node x [m].")
      .def_property_readonly("y", [](const BeltState& b) { return to_array(b.y); }, "float64 (N,) node y [m].")
      .def_property_readonly("vx", [](const BeltState& b) { return to_array(b.vx); }, "float64 (N,) [m/s].")
      .def_property_readonly("vy", [](const BeltState& b) { return to_array(b.vy); }, "float64 (N,) [m/s].")
      .def_property_readonly("tension", [](const BeltState& b) { return to_array(b.tension); },
                             "float64 (N,) axial force of element i (node i to i + 1) [N].")
      .def_property_readonly("curvature", [](const BeltState& b) { return to_array(b.curvature); },
                             "float64 (N,) discrete curvature at node i [1/m].")
      .def_property_readonly(
          "contact_pulley",
          [](const BeltState& b) {
            py::array_t<int> a(static_cast<py::ssize_t>(b.contact_pulley.size()));
            std::copy(b.contact_pulley.begin(), b.contact_pulley.end(), a.mutable_data());
            return a;
          },
          "int (N,) pulley pressing node i's contact piece most (-1: none).")
      .def_property_readonly("normal_force", [](const BeltState& b) { return to_array(b.normal_force); },
                             "float64 (N,) normal force on node i's piece [N].")
      .def_property_readonly("friction_force", [](const BeltState& b) { return to_array(b.friction_force); },
                             "float64 (N,) friction on the belt, positive along the pulley's rotation [N].")
      .def_property_readonly("slip_velocity", [](const BeltState& b) { return to_array(b.slip_velocity); },
                             "float64 (N,) belt speed relative to the rim, positive along the pulley's rotation [m/s].")
      .def_property_readonly("pulley_speed", [](const BeltState& b) { return to_array(b.pulley_speed); },
                             "float64 (num_pulleys,) |omega| [rad/s].")
      .def_readonly("tensioner_angle", &BeltState::tensioner_angle, "[rad] (0 without tensioner).");

  py::class_<DynamicsResult>(m, "DynamicsResult", "Result of simulate().")
      .def_readonly("report", &DynamicsResult::report)
      .def_readonly("average", &DynamicsResult::average)
      .def_readonly("history", &DynamicsResult::history)
      .def_readonly("final_state", &DynamicsResult::final_state, "The belt at the last sample (BeltState).")
      .def_readonly("span_names", &DynamicsResult::span_names)
      .def_readonly("belt_speed", &DynamicsResult::belt_speed, "[m/s].")
      .def_readonly("revolution_period", &DynamicsResult::revolution_period, "[s].")
      .def_readonly("installed_tension", &DynamicsResult::installed_tension, "[N].")
      .def_readonly("node_spacing", &DynamicsResult::node_spacing, "[m].")
      .def_readonly("contact_decay_length", &DynamicsResult::contact_decay_length,
                    "Length over which the contact force rises and falls at a wrap entry or exit [m].");

  using release = py::call_guard<py::gil_scoped_release>;
  m.def("simulate", py::overload_cast<const Drive&, const OperatingPoint&, const DynamicsOptions&>(&simulate),
        "drive"_a, "operating_point"_a, py::arg_v("options", DynamicsOptions{}, "DynamicsOptions()"), release(),
        "Run the drive from rest to steady state (SolverError if the integrator fails).");
  m.def("simulate", py::overload_cast<const cases::Case&, const DynamicsOptions&>(&simulate), "case"_a,
        py::arg_v("options", DynamicsOptions{}, "DynamicsOptions()"), release(), "Same, for a case.");
  m.def("solve_steady_running",
        py::overload_cast<const Drive&, const OperatingPoint&, const DynamicsOptions&>(&solve_steady), "drive"_a,
        "operating_point"_a, py::arg_v("options", DynamicsOptions{}, "DynamicsOptions()"), release(),
        "Steady running state solved directly (Eulerian chain, Newton/KINSOL): same force laws as simulate(), "
        "no time stepping and no history (SolverError if Newton fails).");
  m.def("solve_steady_running", py::overload_cast<const cases::Case&, const DynamicsOptions&>(&solve_steady),
        "case"_a,
        py::arg_v("options", DynamicsOptions{}, "DynamicsOptions()"), release(), "Same, for a case.");
  m.def("run_dynamics", py::overload_cast<const Drive&, const OperatingPoint&, const DynamicsOptions&>(&run),
        "drive"_a, "operating_point"_a, py::arg_v("options", DynamicsOptions{}, "DynamicsOptions()"), release(),
        "simulate() or solve_steady() by options.method.");
  m.def("contact_decay_length", &contact_decay_length, "drive"_a, "tension"_a,
        "Contact decay length of a drive at a tension [m] (see DynamicsResult.contact_decay_length).");
  m.def("operating_point", &operating_point, "case"_a, "OperatingPoint of a case.");
  m.def("to_power_losses", &to_power_losses, "drive"_a, "result"_a,
        "PowerLosses hand-over: external = friction + contact damping per pulley, internal = dampers + hysteresis.");
  m.def("hysteresis_loss_factor", &hysteresis_loss_factor, "options"_a, "belt_speed"_a, "belt_length"_a,
        "eta of the hysteresis model at belt speed [m/s] and length [m].");
}

}  // namespace vbelt::python
