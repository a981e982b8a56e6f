// vbeltcore — CVODE integration of the section heat equation (see adaptive.hpp).
#include "vbelt/thermal/adaptive.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>

#include "thermal/detail/assembly.hpp"
#include "thermal/detail/cholmod_llt.hpp"
#include "vbelt/core/error.hpp"

namespace vbelt::thermal {

void AdaptiveOptions::validate() const {
  auto bad = [](const char* f, double v, const char* range) {
    throw InvalidInput(std::string("AdaptiveOptions.") + f + ": got " + std::to_string(v) + ", allowed " + range);
  };
  if (!(relative_tolerance > 0 && relative_tolerance < 1)) bad("relative_tolerance", relative_tolerance, "(0, 1)");
  if (!(absolute_tolerance > 0)) bad("absolute_tolerance", absolute_tolerance, "> 0 K");
  if (!(initial_step >= 0)) bad("initial_step", initial_step, ">= 0 s");
  if (!(max_step >= 0)) bad("max_step", max_step, ">= 0 s");
  if (max_order < 1 || max_order > 5) bad("max_order", max_order, "1..5");
  if (max_num_steps < 1) bad("max_num_steps", static_cast<double>(max_num_steps), ">= 1");
  if (!(output_interval > 0)) bad("output_interval", output_interval, "> 0 s");
}

namespace {

using detail::SpMat;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string flag_name(int flag) {
  char* n = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string s = n ? n : "unknown";
  std::free(n);
  return s;
}

struct Problem {
  void* cvode = nullptr;
  int n = 0;
  detail::Assembled a;
  SpMat A;                        // K + Σ h R on the common pattern
  Eigen::SparseMatrix<double, Eigen::RowMajor> A_rows, M_rows;
  std::vector<double> f, tmp, tmp2;
  bool lumped = false;
  std::vector<double> mass_diag;  // lumped
  detail::CholmodLLT mass_llt;    // consistent
  detail::CholmodLLT newton_llt;
  double gamma_factored = -1.0;
  SolverStats stats;
  std::exception_ptr error;

  explicit Problem(const SolverOptions& o) : mass_llt(o), newton_llt(o) {}

  // T' = M^{-1} (f − A T)
  void rhs(const double* T, double* out) {
    Eigen::Map<const Eigen::VectorXd> y(T, n);
    Eigen::Map<Eigen::VectorXd> r(tmp.data(), n);
    r.noalias() = -(A_rows * y);
    r += Eigen::Map<const Eigen::VectorXd>(f.data(), n);
    if (lumped) {
      for (int i = 0; i < n; ++i) out[i] = tmp[i] / mass_diag[i];
    } else {
      mass_llt.solve(tmp.data(), out);
      ++stats.num_solves;
    }
  }
  double current_gamma() const {
    double gamma = 0.0;
    const int flag = CVodeGetCurrentGamma(cvode, &gamma);
    if (flag != CV_SUCCESS) throw SolverError("CVodeGetCurrentGamma failed: " + flag_name(flag));
    return gamma;
  }
  void setup() {
    const double gamma = current_gamma();
    if (gamma == gamma_factored) return;
    const auto t0 = Clock::now();
    SpMat S = a.pattern;
    detail::axpy_into(S, 1.0, a.M);
    detail::axpy_into(S, gamma, A);
    stats.assembly_seconds += since(t0);
    const auto t1 = Clock::now();
    newton_llt.factorize(S, "Newton (M + gamma A)");
    stats.factorization_seconds += since(t1);
    ++stats.num_factorizations;
    stats.factor_nonzeros = newton_llt.factor_nonzeros();
    stats.supernodal = newton_llt.supernodal();
    gamma_factored = gamma;
  }
  // (I − γJ) x = b  ⇔  (M + γA) x = M b
  void solve(const double* b, double* x) {
    // CVODE may not call setup for a matrix-embedded solver; refactor here when
    // γ has drifted by more than 30 % (CVODE's own threshold) from the factored one (in between:
    // modified Newton, as CVODE itself does with its own matrices).
    const double gamma = current_gamma();
    if (gamma_factored <= 0.0 || std::abs(gamma / gamma_factored - 1.0) > 0.3) setup();
    Eigen::Map<const Eigen::VectorXd> bv(b, n);
    Eigen::Map<Eigen::VectorXd> r(tmp2.data(), n);
    r.noalias() = M_rows * bv;
    const auto t0 = Clock::now();
    newton_llt.solve(tmp2.data(), x);
    stats.solve_seconds += since(t0);
    ++stats.num_solves;
  }
};

// ---- callbacks: 0 = ok, < 0 = unrecoverable; exceptions are kept and rethrown
template <class F>
int guarded(Problem* p, F&& f) {
  try {
    f();
    return 0;
  } catch (...) {
    p->error = std::current_exception();
    return -1;
  }
}
int rhs_fn(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  auto* p = static_cast<Problem*>(data);
  return guarded(p, [&] { p->rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
}
SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
int ls_setup(SUNLinearSolver S, SUNMatrix) {
  auto* p = static_cast<Problem*>(S->content);
  return guarded(p, [&] { p->setup(); });
}
int ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  auto* p = static_cast<Problem*>(S->content);
  return guarded(p, [&] { p->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x)); });
}

/// RAII owner of the SUNDIALS objects.
struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  SUNLinearSolver ls = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (ls) SUNLinSolFreeEmpty(ls);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

void check(int flag, const char* call, double t, Problem& p) {
  if (p.error) std::rethrow_exception(p.error);
  if (flag < 0)
    throw SolverError(std::string(call) + " failed with " + flag_name(flag), t,
                      "loosen AdaptiveOptions tolerances, raise max_num_steps, or use the fixed-step run_transient");
}

}  // namespace

TransientResult run_transient_adaptive(const Mesh& mesh, const HeatLoads& loads, const TransientOptions& options,
                                       const AdaptiveOptions& ad) {
  options.validate();
  ad.validate();
  // The fixed-step solver provides validation, diagnostics and the steady solution.
  HeatSolver diag(mesh, loads, options.solver);
  const Mesh& m = diag.mesh();
  TransientResult r;
  r.sensor_name = options.sensor_name;
  r.sensor_point = options.sensor ? *options.sensor : default_sensor_point(m);
  const auto bb = m.bounding_box();
  const auto loc = locate(m, r.sensor_point, 1e-9 * std::max(bb[2] - bb[0], bb[3] - bb[1]));
  if (loc.triangle < 0) throw InvalidInput("TransientOptions.sensor: point is outside the mesh");

  Problem p(options.solver);
  const auto t0 = Clock::now();
  p.n = static_cast<int>(m.num_nodes());
  p.a = detail::assemble(m, options.solver.mass);
  p.lumped = options.solver.mass == MassType::Lumped;
  p.A = p.a.pattern;
  detail::axpy_into(p.A, 1.0, p.a.K);
  p.f.assign(p.n, 0.0);
  for (int i = 0; i < p.n; ++i) p.f[i] = loads.volumetric_source * p.a.area_w[i];
  for (const auto& b : loads.boundaries) {
    const int t = m.tag_id(b.tag);
    const double hsum = b.heat_transfer_coeff + b.contact_conductance;
    if (hsum != 0.0) detail::axpy_into(p.A, hsum, p.a.R[t]);
    const double g = b.heat_flux + b.heat_transfer_coeff * b.reference_temperature +
                     b.contact_conductance * b.contact_temperature;
    const auto& tw = p.a.tag[t];
    for (std::size_t k = 0; k < tw.node.size(); ++k) p.f[tw.node[k]] += g * tw.weight[k];
  }
  p.A_rows = p.A;
  p.M_rows = p.a.M;
  p.tmp.assign(p.n, 0.0);
  p.tmp2.assign(p.n, 0.0);
  if (p.lumped) {
    p.mass_diag.assign(p.n, 0.0);
    for (int k = 0; k < p.a.M.outerSize(); ++k)
      for (SpMat::InnerIterator it(p.a.M, k); it; ++it) p.mass_diag[it.row()] += it.value();
  }
  p.stats.assembly_seconds += since(t0);
  if (!p.lumped) {
    const auto t1 = Clock::now();
    p.mass_llt.factorize(p.a.M, "mass");
    p.stats.factorization_seconds += since(t1);
    ++p.stats.num_factorizations;
  }

  Cvode cv;
  if (SUNContext_Create(nullptr, &cv.ctx) != 0) throw SolverError("SUNContext_Create failed");
  cv.y = N_VNew_Serial(p.n, cv.ctx);
  if (!cv.y) throw SolverError("N_VNew_Serial failed (out of memory?)");
  double* y = N_VGetArrayPointer(cv.y);
  std::fill(y, y + p.n, loads.initial_temperature);
  cv.mem = CVodeCreate(CV_BDF, cv.ctx);
  if (!cv.mem) throw SolverError("CVodeCreate failed");
  p.cvode = cv.mem;
  check(CVodeInit(cv.mem, rhs_fn, 0.0, cv.y), "CVodeInit", 0.0, p);
  check(CVodeSStolerances(cv.mem, ad.relative_tolerance, ad.absolute_tolerance), "CVodeSStolerances", 0.0, p);
  check(CVodeSetUserData(cv.mem, &p), "CVodeSetUserData", 0.0, p);
  check(CVodeSetMaxOrd(cv.mem, ad.max_order), "CVodeSetMaxOrd", 0.0, p);
  check(CVodeSetMaxNumSteps(cv.mem, ad.max_num_steps), "CVodeSetMaxNumSteps", 0.0, p);
  if (ad.initial_step > 0) check(CVodeSetInitStep(cv.mem, ad.initial_step), "CVodeSetInitStep", 0.0, p);
  if (ad.max_step > 0) check(CVodeSetMaxStep(cv.mem, ad.max_step), "CVodeSetMaxStep", 0.0, p);
  cv.ls = SUNLinSolNewEmpty(cv.ctx);
  if (!cv.ls) throw SolverError("SUNLinSolNewEmpty failed");
  cv.ls->content = &p;
  cv.ls->ops->gettype = ls_type;
  cv.ls->ops->setup = ls_setup;
  cv.ls->ops->solve = ls_solve;
  check(CVodeSetLinearSolver(cv.mem, cv.ls, nullptr), "CVodeSetLinearSolver", 0.0, p);

  std::vector<double> T(y, y + p.n);
  auto record = [&](double t) {
    r.times.push_back(t);
    r.max_temperature.push_back(*std::max_element(y, y + p.n));
    T.assign(y, y + p.n);
    r.mean_temperature.push_back(diag.mean_temperature(T));
    r.sensor_temperature.push_back(evaluate(m, T, loc));
  };
  record(0.0);
  const auto ts = Clock::now();
  const int nout = static_cast<int>(std::ceil(options.duration / ad.output_interval - 1e-9));
  double t = 0.0;
  for (int k = 1; k <= nout; ++k) {
    const double tout = std::min(k * ad.output_interval, options.duration);
    check(CVodeSetStopTime(cv.mem, options.duration), "CVodeSetStopTime", t, p);
    check(CVode(cv.mem, tout, cv.y, &t, CV_NORMAL), "CVode", t, p);
    record(t);
  }
  p.stats.step_seconds = since(ts);
  long nsteps = 0;
  check(CVodeGetNumSteps(cv.mem, &nsteps), "CVodeGetNumSteps", t, p);
  p.stats.num_steps = static_cast<int>(nsteps);

  r.final_field.assign(y, y + p.n);
  r.steady_field = diag.solve_steady();
  r.steady_max = *std::max_element(r.steady_field.begin(), r.steady_field.end());
  r.steady_mean = diag.mean_temperature(r.steady_field);
  r.steady_sensor = evaluate(m, r.steady_field, loc);
  finish_steady_metrics(r, options);
  r.stats = p.stats;
  return r;
}

}  // namespace vbelt::thermal
