// vbeltcore — steady running state of the belt chain, solved directly in an
// Eulerian (ALE) description of the same chain (dynamics::solve_steady).
//
// Description. In steady running every material point of the belt follows
// the same path and the path does not change: the belt is stationary in
// space while the material flows through it. The nodes of the chain are
// therefore taken as fixed points of the path (not as material particles)
// at equal spacing l0 of the *unstretched* material coordinate ξ, and the
// material flows through them at the reference rate v = dξ/dt [m/s] (a
// material point moves at the spatial speed v (1 + ε)). With ∂/∂t = 0 the
// material velocity and acceleration at node i are
//   u_i = v ∂r/∂ξ      ≈ v (q_{i+1} − q_{i−1}) / (2 l0),
//   a_i = v² ∂²r/∂ξ²   ≈ v² (q_{i+1} − 2 q_i + q_{i−1}) / l0²,
// and the node equations of the chain model become algebraic:
//   m a_i = F_i(q, u)   (axial and bending elements with their dampers at
//                        the material rates, contact with its damper and
//                        friction at the material velocities),
//   0 = Σ contact torques − M_load,j        (every pulley with a speed state),
//   0 = belt moment + spring moment(θ)      (tensioner arm, θ̇ = 0; the
//                                            regularized pivot friction is
//                                            zero at rest),
// with the driving pulley at its prescribed speed. The forces are those of
// the time-domain model (ChainModel::rhs, evaluated at y = (q, u(q, v), ω,
// θ, 0)), so both descriptions share one force law. Unknowns
// z = (q_0 … q_{N−1}, v, ω_free, θ): one more than the equations. The
// steady state is invariant under a shift of the mesh along the path (a
// change of which material point sits at which node), so the extra
// equation fixes the mesh: Σ_i t_i⁰ · (q_i − q_i⁰) = 0, the mean tangential
// displacement from the initial placement (t_i⁰ the path tangents) is zero.
// In this description no node passes a pulley: there is no chordal
// excitation at the node-passing frequency, and the remaining error is that
// of the spatial discretization, which converges smoothly with N.
// Energy: Σ_i m a_i·u_i telescopes to zero over the closed loop (a_i·u_i ∝
// |d_i|² − |d_{i−1}|², d_i = q_{i+1} − q_i), so input = outputs + losses
// holds up to the O(l0²) consistency of the central differences in the
// element power; the residual is reported.
// Solver: KINSOL (Newton with line search) on the sparse Jacobian, chain
// rule of the exact model Jacobian ∂ẏ/∂y with ∂y/∂z, factored by KLU.
// Initial guess: the loaded running state of the time-domain start
// (initial_loaded: torque-balance span tensions, creep-theory wraps). If
// Newton stalls from there, pseudo-transient continuation (see below).
// Resolution: the chain has max(num_nodes, L/steady_node_spacing) nodes. A
// fixed mesh must resolve the entry and exit of every wrap, where the
// contact force rises and falls over a few millimetres (the foundation
// length (EI/k')^(1/4) and √(T/k')), so it needs a finer chain than the
// time-domain model, whose nodes sample every position as they pass: on the
// 4LZ-6A, case 7, the external loss is 24.2 / 15.1 / 13.8 / 13.5 / 13.4 W at
// 400 / 800 / 1178 / 1600 / 1766 nodes (about third order), the internal one
// 276 / 267 / 266 / 266 / 266 W. The default 3 mm spacing (1178 nodes there)
// costs ~0.5 s per case.
#include <kinsol/kinsol.h>
#include <kinsol/kinsol_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>

#include "dynamics/detail/chain_model.hpp"
#include "dynamics/detail/cycle_counter.hpp"
#include "dynamics/detail/result.hpp"
#include "dynamics/detail/setup.hpp"
#include "numerics/sundials.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/layout/layout.hpp"

namespace vbelt::dynamics {
namespace {

using detail::ChainModel;
using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, long long>;
using Triplet = Eigen::Triplet<double, long long>;

namespace sun = numerics::sundials;

// KINSOL reports errors through its return flags, which the solver turns
// into SolverError messages; its own printing to stderr is switched off.
void silent_error_handler(int, const char*, const char*, char*, void*) {}



// The steady problem on z = (q, v, ω_free, θ).
struct SteadyProblem {
  ChainModel* m = nullptr;
  int N = 0, nf = 0, nz = 0;
  double l0 = 0.0;
  int iv() const { return 2 * N; }
  int iw(int k) const { return 2 * N + 1 + k; }
  int ith() const { return 2 * N + 1 + nf; }
  std::vector<double> q0, t0;  ///< initial node positions and path tangents (gauge)
  std::vector<double> y, ydot, jac;
  long num_residuals = 0, num_jacobians = 0;
  // pseudo-transient term −D (z − z_k)/Δτ (inv_dtau = 0: plain steady problem)
  double inv_dtau = 0.0;
  std::vector<double> zk, dscale;
  SpMat select;  ///< picks and scales the residual rows of ẏ (built on first use)

  void to_state(const double* z) {
    const int n = m->size();
    y.assign(static_cast<std::size_t>(n), 0.0);
    const double v = z[iv()];
    for (int i = 0; i < N; ++i) {
      const int a = (i == 0) ? N - 1 : i - 1, b = (i + 1 == N) ? 0 : i + 1;
      for (int c = 0; c < 2; ++c) {
        y[static_cast<std::size_t>(m->iq(i) + c)] = z[2 * i + c];
        y[static_cast<std::size_t>(m->iu(i) + c)] = v * (z[2 * b + c] - z[2 * a + c]) / (2.0 * l0);
      }
    }
    for (int k = 0; k < nf; ++k) y[static_cast<std::size_t>(4 * N + k)] = z[iw(k)];
    if (m->has_arm) y[static_cast<std::size_t>(m->itheta())] = z[ith()];
  }

  void residual(const double* z, double* F) {
    ++num_residuals;
    to_state(z);
    m->update_candidates(y.data());
    ydot.resize(y.size());  // rhs() fills all of it
    m->rhs(0.0, y.data(), ydot.data());
    const double v = z[iv()], mass = m->node_mass, c2 = v * v / (l0 * l0);
    double gauge = 0.0;
    for (int i = 0; i < N; ++i) {
      const int a = (i == 0) ? N - 1 : i - 1, b = (i + 1 == N) ? 0 : i + 1;
      for (int c = 0; c < 2; ++c) {
        const double d2 = z[2 * b + c] - 2.0 * z[2 * i + c] + z[2 * a + c];
        F[2 * i + c] = mass * (ydot[static_cast<std::size_t>(m->iu(i) + c)] - c2 * d2);
        gauge += t0[static_cast<std::size_t>(2 * i + c)] * (z[2 * i + c] - q0[static_cast<std::size_t>(2 * i + c)]);
      }
    }
    F[iv()] = gauge / N;
    for (std::size_t j = 0; j < m->pulleys.size(); ++j) {
      const auto& p = m->pulleys[j];
      if (p.state >= 0) F[iw(p.state - 4 * N)] = p.inertia * ydot[static_cast<std::size_t>(p.state)];
    }
    if (m->has_arm) F[ith()] = m->arm_inertia * ydot[static_cast<std::size_t>(m->itheta_dot())];
    if (inv_dtau > 0)
      for (int k = 0; k < nz; ++k)
        F[k] -= dscale[static_cast<std::size_t>(k)] * (z[k] - zk[static_cast<std::size_t>(k)]) * inv_dtau;
  }

  // ∂F/∂z = S (∂ẏ/∂y) (∂y/∂z) + the advective terms, as a compressed CSC.
  SpMat jacobian(const double* z) {
    ++num_jacobians;
    to_state(z);
    m->update_candidates(y.data());
    const int n = m->size();
    jac.assign(static_cast<std::size_t>(m->nnz()), 0.0);
    m->jacobian(0.0, y.data(), jac.data());
    const Eigen::Map<const SpMat> Jy(n, n, m->nnz(), m->col_ptr.data(), m->row_idx.data(), jac.data());
    const double v = z[iv()];
    std::vector<Triplet> t;
    t.reserve(static_cast<std::size_t>(10 * N + 4));
    for (int i = 0; i < N; ++i) {
      const int a = (i == 0) ? N - 1 : i - 1, b = (i + 1 == N) ? 0 : i + 1;
      for (int c = 0; c < 2; ++c) {
        t.emplace_back(m->iq(i) + c, 2 * i + c, 1.0);
        t.emplace_back(m->iu(i) + c, 2 * b + c, v / (2.0 * l0));
        t.emplace_back(m->iu(i) + c, 2 * a + c, -v / (2.0 * l0));
        t.emplace_back(m->iu(i) + c, iv(), (z[2 * b + c] - z[2 * a + c]) / (2.0 * l0));
      }
    }
    for (int k = 0; k < nf; ++k) t.emplace_back(4 * N + k, iw(k), 1.0);
    if (m->has_arm) t.emplace_back(m->itheta(), ith(), 1.0);
    SpMat Dyz(n, nz);
    Dyz.setFromTriplets(t.begin(), t.end());
    if (select.rows() == 0) {
      // row selection and scaling of the residual rows (constant)
      t.clear();
      for (int i = 0; i < N; ++i)
        for (int c = 0; c < 2; ++c) t.emplace_back(2 * i + c, m->iu(i) + c, m->node_mass);
      for (const auto& p : m->pulleys)
        if (p.state >= 0) t.emplace_back(iw(p.state - 4 * N), p.state, p.inertia);
      if (m->has_arm) t.emplace_back(ith(), m->itheta_dot(), m->arm_inertia);
      select.resize(nz, n);
      select.setFromTriplets(t.begin(), t.end());
    }
    const double mass = m->node_mass;
    SpMat Jz = select * (Jy * Dyz);
    // advective acceleration −m v² D2 q / l0² and the gauge row
    t.clear();
    const double c2 = mass * v * v / (l0 * l0);
    for (int i = 0; i < N; ++i) {
      const int a = (i == 0) ? N - 1 : i - 1, b = (i + 1 == N) ? 0 : i + 1;
      for (int c = 0; c < 2; ++c) {
        t.emplace_back(2 * i + c, 2 * b + c, -c2);
        t.emplace_back(2 * i + c, 2 * i + c, 2.0 * c2);
        t.emplace_back(2 * i + c, 2 * a + c, -c2);
        const double d2 = z[2 * b + c] - 2.0 * z[2 * i + c] + z[2 * a + c];
        t.emplace_back(2 * i + c, iv(), -2.0 * mass * v * d2 / (l0 * l0));
        t.emplace_back(iv(), 2 * i + c, t0[static_cast<std::size_t>(2 * i + c)] / N);
      }
    }
    for (int k = 0; k < nz; ++k) t.emplace_back(k, k, -dscale[static_cast<std::size_t>(k)] * inv_dtau);
    SpMat extra(nz, nz);
    extra.setFromTriplets(t.begin(), t.end());
    SpMat J = Jz + extra;
    J.makeCompressed();
    return J;
  }
};

struct KinsolData {
  SteadyProblem* problem = nullptr;
  SUNLinearSolver ls = nullptr;
  sunindextype last_nnz = -1;
  sun::CallbackGuard guard;  ///< keeps what the callbacks throw
  std::function<void()> on_jacobian;  ///< after each Jacobian (one per Newton iteration)
};

int residual_cb(N_Vector z, N_Vector F, void* user) {
  auto* d = static_cast<KinsolData*>(user);
  return d->guard([&] {
    const double* zv = N_VGetArrayPointer(z);
    for (int k = 0; k < d->problem->nz; ++k)
      if (!std::isfinite(zv[k])) return 1;  // recoverable: the line search backs off
    d->problem->residual(zv, N_VGetArrayPointer(F));
    const double* fv = N_VGetArrayPointer(F);
    for (int k = 0; k < d->problem->nz; ++k)
      if (!std::isfinite(fv[k])) return 1;
    return 0;
  });
}

int jacobian_cb(N_Vector z, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector) {
  auto* d = static_cast<KinsolData*>(user);
  return d->guard([&] {
    const SpMat A = d->problem->jacobian(N_VGetArrayPointer(z));
    const auto nnz = static_cast<sunindextype>(A.nonZeros());
    if (SUNSparseMatrix_NNZ(J) < nnz && SUNSparseMatrix_Reallocate(J, nnz) != 0) return -1;
    sunindextype* cp = SUNSparseMatrix_IndexPointers(J);
    sunindextype* ri = SUNSparseMatrix_IndexValues(J);
    double* val = SUNSparseMatrix_Data(J);
    for (Eigen::Index c = 0; c <= A.cols(); ++c) cp[c] = static_cast<sunindextype>(A.outerIndexPtr()[c]);
    for (sunindextype k = 0; k < nnz; ++k) {
      ri[k] = static_cast<sunindextype>(A.innerIndexPtr()[k]);
      val[k] = A.valuePtr()[k];
    }
    // a changed pattern needs a new symbolic factorization
    if (d->last_nnz >= 0 && nnz != d->last_nnz &&
        SUNLinSol_KLUReInit(d->ls, J, SUNSparseMatrix_NNZ(J), SUNKLU_REINIT_FULL) != 0)
      return -1;
    d->last_nnz = nnz;
    if (d->on_jacobian) d->on_jacobian();
    return 0;
  });
}


// One chain resolution: its setup, the steady problem and its solution.
struct Level {
  detail::Setup S;
  SteadyProblem P;
  std::vector<double> z;
  long iterations = 0;
  int ptc_steps = 0;
};

// Set up the N-node chain and its initial guess, the loaded running state.
void init_level(const Drive& drive, const OperatingPoint& op, DynamicsOptions o, int N, Level& L) {
  o.num_nodes = N;
  o.integrator.initial_spin = true;
  o.integrator.initial_loaded = true;
  detail::setup_drive(drive, op, o, L.S);
  ChainModel& m = L.S.model;
  SteadyProblem& P = L.P;
  P.m = &m;
  P.N = N;
  P.nf = m.num_free;
  P.nz = 2 * N + 1 + m.num_free + (m.has_arm ? 1 : 0);
  P.l0 = m.rest_length;
  const auto& y0 = L.S.y0;
  P.q0.resize(static_cast<std::size_t>(2 * N));
  P.t0.resize(static_cast<std::size_t>(2 * N));
  L.z.assign(static_cast<std::size_t>(P.nz), 0.0);
  double speed_sum = 0.0, chord_sum = 0.0;
  for (int i = 0; i < N; ++i) {
    const int a = (i == 0) ? N - 1 : i - 1, b = (i + 1 == N) ? 0 : i + 1;
    const double tx = y0[static_cast<std::size_t>(m.iq(b))] - y0[static_cast<std::size_t>(m.iq(a))];
    const double ty = y0[static_cast<std::size_t>(m.iq(b) + 1)] - y0[static_cast<std::size_t>(m.iq(a) + 1)];
    const double tl = std::hypot(tx, ty);
    for (int c = 0; c < 2; ++c) {
      P.q0[static_cast<std::size_t>(2 * i + c)] = y0[static_cast<std::size_t>(m.iq(i) + c)];
      L.z[static_cast<std::size_t>(2 * i + c)] = y0[static_cast<std::size_t>(m.iq(i) + c)];
    }
    P.t0[static_cast<std::size_t>(2 * i)] = tx / tl;
    P.t0[static_cast<std::size_t>(2 * i + 1)] = ty / tl;
    speed_sum += std::hypot(y0[static_cast<std::size_t>(m.iu(i))], y0[static_cast<std::size_t>(m.iu(i) + 1)]);
    chord_sum += std::hypot(y0[static_cast<std::size_t>(m.iq(b))] - y0[static_cast<std::size_t>(m.iq(i))],
                            y0[static_cast<std::size_t>(m.iq(b) + 1)] - y0[static_cast<std::size_t>(m.iq(i) + 1)]);
  }
  L.z[static_cast<std::size_t>(P.iv())] = speed_sum * P.l0 / chord_sum;
  for (int k = 0; k < P.nf; ++k) L.z[static_cast<std::size_t>(P.iw(k))] = y0[static_cast<std::size_t>(4 * N + k)];
  if (m.has_arm) L.z[static_cast<std::size_t>(P.ith())] = y0[static_cast<std::size_t>(m.itheta())];
  for (double v : L.z)
    if (!std::isfinite(v))
      throw SolverError("the loaded running state used as the start is not finite (the loads leave no positive "
                        "slack-span tension?)",
                        0.0, "lower the load torque or raise the tension");
}

// The KINSOL objects of one level (context, vectors and scales, the sparse
// Jacobian with KLU) and the Newton solves on them. Members are destroyed in
// reverse order of declaration, the context last. The Jacobian callback's
// progress hook points into the object, so it is neither copied nor moved.
struct LevelSolver {
  Level& L;
  ChainModel& m;
  SteadyProblem& P;
  const long max_iters;
  sun::ContextPtr ctx;
  sun::VectorPtr zv, us, fs;
  sun::MatrixPtr J;
  sun::SolverPtr LS;
  KinsolData data;
  ProgressThrottle throttle;
  long jacobians = 0;
  std::string failure;  ///< what the last failed attempt reported
  static constexpr double fnorm_tol = 1e-9;

  LevelSolver(Level& level, long iterations, const ProgressCallback& progress, double progress_interval)
      : L(level), m(level.S.model), P(level.P), max_iters(iterations), ctx(sun::make_context()),
        throttle(progress, progress_interval) {
    zv.reset(N_VNew_Serial(P.nz, *ctx));
    us.reset(N_VNew_Serial(P.nz, *ctx));
    fs.reset(N_VNew_Serial(P.nz, *ctx));
    if (!zv || !us || !fs) throw SolverError("N_VNew_Serial failed", 0.0, "out of memory?");
    set_scales();
    J.reset(SUNSparseMatrix(P.nz, P.nz, 40LL * P.nz, CSC_MAT, *ctx));
    if (!J) throw SolverError("SUNSparseMatrix failed", 0.0, "out of memory?");
    LS.reset(SUNLinSol_KLU(zv.get(), J.get(), *ctx));
    if (!LS) throw SolverError("SUNLinSol_KLU failed", 0.0, "out of memory?");
    data.problem = &P;
    data.ls = LS.get();
    data.on_jacobian = [this] { on_jacobian(); };
  }
  LevelSolver(const LevelSolver&) = delete;
  LevelSolver& operator=(const LevelSolver&) = delete;

  // scales: positions by l0, v by its guess, speeds by theirs; node forces
  // by the installed tension, torques by tension × radius
  void set_scales() {
    const int N = P.N;
    const std::vector<double>& z = L.z;
    double* u = N_VGetArrayPointer(us.get());
    double* f = N_VGetArrayPointer(fs.get());
    const double T = L.S.installed_tension;
    for (int k = 0; k < 2 * N; ++k) {
      u[k] = 1.0 / P.l0;
      f[k] = 1.0 / T;
    }
    u[P.iv()] = 1.0 / z[static_cast<std::size_t>(P.iv())];
    f[P.iv()] = 1.0 / P.l0;
    for (const auto& p : m.pulleys)
      if (p.state >= 0) {
        const int k = P.iw(p.state - 4 * N);
        u[k] = 1.0 / std::max(std::abs(z[static_cast<std::size_t>(k)]), 1.0);
        f[k] = 1.0 / (T * p.radius);
      }
    if (m.has_arm) {
      u[P.ith()] = 1.0;
      f[P.ith()] = 1.0 / (T * m.arm_length);
    }
  }

  // progress: Newton iterations (exact Newton: one Jacobian each) of at most max_iters
  void on_jacobian() {
    ++jacobians;
    if (!throttle.due()) return;
    ProgressInfo info;
    info.stage = "dynamics";
    info.current = static_cast<double>(jacobians);
    info.target = static_cast<double>(max_iters);
    info.unit = "iterations";
    info.text = "steady solve, " + std::to_string(P.N) + " nodes: Newton iteration " + std::to_string(jacobians) +
                " of at most " + std::to_string(max_iters) +
                (L.ptc_steps > 0 ? " (" + std::to_string(L.ptc_steps) + " pseudo-transient steps)" : "");
    throttle.report(info);
  }

  // One KINSOL solve from L.z with at most iters Newton iterations; on
  // success L.z is the solution, else failure says why.
  bool attempt(long iters) {
    std::vector<double>& z = L.z;
    std::copy(z.begin(), z.end(), N_VGetArrayPointer(zv.get()));
    sun::KinsolPtr kin(KINCreate(*ctx));
    if (!kin) throw SolverError("KINCreate failed", 0.0, "out of memory?");
    void* mem = kin.get();
    auto check = [&](int flag, const char* call) { sun::check(sun::Solver::Kinsol, flag, call, -1); };
    check(KINInit(mem, residual_cb, zv.get()), "KINInit");
    check(KINSetUserData(mem, &data), "KINSetUserData");
    check(KINSetLinearSolver(mem, LS.get(), J.get()), "KINSetLinearSolver");
    check(KINSetJacFn(mem, jacobian_cb), "KINSetJacFn");
    check(KINSetFuncNormTol(mem, fnorm_tol), "KINSetFuncNormTol");
    check(KINSetScaledStepTol(mem, 1e-13), "KINSetScaledStepTol");
    check(KINSetNumMaxIters(mem, std::max(1L, iters)), "KINSetNumMaxIters");
    check(KINSetMaxSetupCalls(mem, 1), "KINSetMaxSetupCalls");  // exact Newton: a Jacobian every iteration
    check(KINSetErrHandlerFn(mem, silent_error_handler, nullptr), "KINSetErrHandlerFn");
    const int flag = KINSol(mem, zv.get(), KIN_LINESEARCH, us.get(), fs.get());
    data.guard.rethrow(flag);
    long it = 0;
    KINGetNumNonlinSolvIters(mem, &it);
    L.iterations += it;
    double fnorm = 0.0;
    KINGetFuncNorm(mem, &fnorm);
    // a line search that cannot improve on an iterate that already meets a
    // slightly looser tolerance has converged (round-off floor)
    if (flag >= 0 || ((flag == KIN_LINESEARCH_NONCONV || flag == KIN_STEP_LT_STPTOL) && fnorm < 100.0 * fnorm_tol)) {
      const double* r = N_VGetArrayPointer(zv.get());
      std::copy(r, r + P.nz, z.begin());
      return true;
    }
    std::ostringstream os;
    os << " (scaled residual " << fnorm << ")";
    failure = sun::describe(sun::Solver::Kinsol, "KINSol", flag, static_cast<double>(it), os.str());
    return false;
  }

  // the pseudo-time scale D: the residual scale over the unknown scale
  // (none on the gauge row)
  void set_ptc_scale() {
    P.dscale.assign(static_cast<std::size_t>(P.nz), 0.0);
    const double* u = N_VGetArrayPointer(us.get());
    const double* f = N_VGetArrayPointer(fs.get());
    for (int k = 0; k < P.nz; ++k) P.dscale[static_cast<std::size_t>(k)] = k == P.iv() ? 0.0 : u[k] / f[k];
  }

  // scaled norm of the steady residual at zz
  double scaled_norm(const std::vector<double>& zz) {
    std::vector<double> F(static_cast<std::size_t>(P.nz));
    const double save = P.inv_dtau;
    P.inv_dtau = 0.0;
    P.residual(zz.data(), F.data());
    P.inv_dtau = save;
    const double* f = N_VGetArrayPointer(fs.get());
    double s2 = 0.0;
    for (int k = 0; k < P.nz; ++k) s2 += F[static_cast<std::size_t>(k)] * f[k] * F[static_cast<std::size_t>(k)] * f[k];
    return std::sqrt(s2);
  }

  // Pseudo-transient continuation from z_start (see solve_level); true
  // once a plain Newton solve has converged.
  bool pseudo_transient(const std::vector<double>& z_start) {
    std::vector<double>& z = L.z;
    bool ok = false;
    z = z_start;
    double dtau = 0.3, norm_prev = scaled_norm(z);
    while (!ok && L.iterations < max_iters) {
      P.zk = z;
      P.inv_dtau = 1.0 / dtau;
      const long before = L.iterations;
      const bool step_ok = attempt(std::min<long>(20, max_iters - L.iterations));
      ++L.ptc_steps;
      if (!step_ok) {
        z = P.zk;
        dtau *= 0.25;
        if (dtau < 1e-8) break;
        continue;
      }
      const double nrm = scaled_norm(z);
      const long used = L.iterations - before;
      dtau *= std::max(used <= 6 ? 4.0 : 2.0, norm_prev / std::max(nrm, 1e-300));
      norm_prev = nrm;
      if (nrm < 1e-3) {
        // close enough for Newton's quadratic convergence, or back to PTC
        P.inv_dtau = 0.0;
        const std::vector<double> keep = z;
        ok = attempt(std::min<long>(12, std::max(1L, max_iters - L.iterations)));
        if (!ok) z = keep;
        P.inv_dtau = 1.0 / dtau;
      }
    }
    P.inv_dtau = 0.0;
    return ok;
  }
};

// Solve one level: Newton (KINSOL), and pseudo-transient continuation if
// Newton stalls. Throws SolverError if neither converges within the budget.
//
// Globalization. Newton from a good guess converges in 10–30 iterations.
// Where it stalls (the statically seated placement can be far from the
// steady state: Table II's c_p is ~200× the critical damping of a seated
// node, so in steady running the damper carries much of the entry's
// contact force and the belt seats over a long arc), pseudo-transient
// continuation: backward-Euler steps of the relaxation D ż = F(z) in a
// pseudo-time τ (D the residual scale over the unknown scale, so that Δτ
// is dimensionless; none on the gauge row), each solved by KINSOL, Δτ
// grown by at least 2× per step (4× after an easy step, or by the
// residual ratio if larger); once the scaled residual is below 1e-3 a
// plain Newton solve is tried after every step (12 iterations), until one
// succeeds. No time accuracy is needed, only a path along which every step
// is well posed.
void solve_level(Level& L, long max_iters, const ProgressCallback& progress, double progress_interval) {
  const std::vector<double> z_start = L.z;
  LevelSolver solver(L, max_iters, progress, progress_interval);
  solver.set_ptc_scale();
  bool ok = solver.attempt(std::min<long>(max_iters, 40));
  if (!ok) ok = solver.pseudo_transient(z_start);
  if (!ok)
    throw SolverError("steady belt-chain solve failed on the " + std::to_string(L.P.N) + "-node chain: " +
                          solver.failure + " (" + std::to_string(L.ptc_steps) + " pseudo-transient steps, " +
                          std::to_string(L.iterations) + " Newton iterations in all)",
                      0.0,
                      "raise steady_max_iterations, refine the chain (smaller steady_node_spacing), a larger "
                      "stiction_velocity, or the time-domain model (dynamics method: transient)");
}

// Capstan check of the loads (Euler–Eytelwein with the effective tensions):
// the belt can pass at most T_tight/T_slack = e^(μ'θ) over a wrap of angle
// θ, with the slack span at the case's tension held by the tensioner; ""
// if every
// loaded pulley is within its capacity.
std::string gross_slip_estimate(const detail::Setup& S, const OperatingPoint& op) {
  const ChainModel& m = S.model;
  double total = 0.0, worst = 0.0;
  std::string name;
  double ratio_at_worst = 0.0, capacity_at_worst = 0.0;
  for (const auto& p : m.pulleys) total += p.load_torque / p.radius;
  // Only where a tensioner holds the slack span is its tension known in
  // advance; a fixed-length belt runs tauter than installed (bending lift-off
  // at the tangent points), so no estimate is made there.
  if (!(m.has_arm && op.tension_meaning == cases::TensionMeaning::SlackSpan)) return "";
  const double slack = op.tension;
  for (std::size_t j = 0; j < m.pulleys.size(); ++j) {
    const auto& p = m.pulleys[j];
    const double dT = static_cast<int>(j) == m.driving ? total : p.load_torque / p.radius;
    if (dT <= 0) continue;
    const double capacity = std::exp(p.friction * p.wrap_angle);
    const double ratio = slack > 0 ? (slack + dT) / slack : std::numeric_limits<double>::infinity();
    if (ratio / capacity > worst) {
      worst = ratio / capacity;
      name = p.name;
      ratio_at_worst = ratio;
      capacity_at_worst = capacity;
    }
  }
  if (worst <= 1.0) return "";
  std::ostringstream os;
  os.precision(3);
  os << "the loads exceed the friction capacity (gross slip): on '" << name
     << "' they need T_tight/T_slack ≈ " << ratio_at_worst << " against e^(μ'θ) = " << capacity_at_worst;
  return os.str();
}

// The averages of the solved steady state z of a level: its powers, speeds
// and span tensions, and the hysteresis model over one pass of the material.
CycleAverages steady_averages(const Drive& drive, const DynamicsOptions& options, Level& Lv,
                              const detail::HysteresisFactors& eta) {
  detail::Setup& S = Lv.S;
  ChainModel& m = S.model;
  SteadyProblem& P = Lv.P;
  const int N = P.N;
  const double* y = P.y.data();
  const double v = Lv.z[static_cast<std::size_t>(P.iv())];
  const auto& pd = m.pulleys[static_cast<std::size_t>(m.driving)];
  detail::MeanTerms mt;
  m.powers(0.0, y, mt.power);
  const std::size_t np = m.pulleys.size();
  mt.period = N * P.l0 / v;  // one pass of the material around the loop
  const double wd = std::abs(m.driving_omega(0.0));
  mt.speed.resize(np);
  mt.slip.resize(np);
  for (std::size_t j = 0; j < np; ++j) {
    mt.speed[j] = std::abs(m.omega(static_cast<int>(j), 0.0, y));
    mt.slip[j] = 1.0 - mt.speed[j] * m.pulleys[j].radius / (wd * pd.radius);
  }
  // Hysteresis (docs/model/losses.md): every material point sees the curvature and
  // strain sequence of the nodes along the loop once per pass; the counters
  // run two passes and the second one counts. Energy per pass of the whole
  // belt: N × (π/2) η EI l0 Σ Δκ², per second × v/(N l0).
  {
    detail::CycleCounter ck, ce;
    ck.init(1, options.hysteresis.curvature_threshold);
    ce.init(1, options.hysteresis.strain_threshold);
    double sk = 0.0, se = 0.0;
    for (int pass = 0; pass < 2; ++pass)
      for (int i = 0; i < N; ++i) {
        const double dk = ck.update(1, [&](std::size_t) { return m.node_curvature(y, i); });
        const double de = ce.update(1, [&](std::size_t) { return m.element_strain(y, i); });
        if (pass == 1) {
          sk += dk;
          se += de;
        }
      }
    mt.bending_hysteresis = 0.5 * units::pi * eta.bending * drive.belt.bending_stiffness * sk * v;
    mt.tension_hysteresis = 0.5 * units::pi * eta.tension * drive.belt.axial_stiffness * se * v;
  }
  mt.energy_rate = 0.0;
  mt.energy_start = mt.energy_end = m.energy(0.0, y);
  mt.span_tension.resize(S.span_mid.size());
  for (std::size_t k = 0; k < S.span_mid.size(); ++k) mt.span_tension[k] = detail::span_tension(S, y, k);
  if (m.has_arm) {
    mt.tensioner_angle = y[m.itheta()];
    mt.tensioner_force = norm(m.pulley_force(y, m.arm_pulley, 0.0));
  }
  return detail::cycle_averages(m, mt, eta.bending);
}

}  // namespace

DynamicsResult solve_steady(const Drive& drive, const OperatingPoint& op, const DynamicsOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  options.validate();
  detail::check_operating_point(drive, op);
  int N = options.num_nodes;
  if (options.steady.node_spacing > 0) {
    const double L = drive.belt.pitch_length > 0 ? drive.belt.pitch_length : layout::compute_layout(drive).path.length;
    N = std::max(N, static_cast<int>(std::ceil(L / options.steady.node_spacing)));
  }
  auto level = std::make_unique<Level>();
  try {
    init_level(drive, op, options, N, *level);
    solve_level(*level, options.steady.max_iterations, options.progress, options.progress_interval);
  } catch (const SolverError& e) {
    // No steady state exists beyond the friction capacity: say so if the
    // loads ask for more than the capstan ratio of a wrap.
    const std::string gross = level->S.model.pulleys.empty() ? "" : gross_slip_estimate(level->S, op);
    if (gross.empty()) throw;
    throw SolverError("no steady running state: " + gross, 0.0,
                      "lower the load torque or raise the tension; the time-domain model (method transient) "
                      "shows the slipping drive");
  }
  Level& Lv = *level;
  ChainModel& m = Lv.S.model;

  // ---- results ---------------------------------------------------------------
  Lv.P.to_state(Lv.z.data());
  const double* y = Lv.P.y.data();
  m.update_candidates(y);
  DynamicsResult res = detail::begin_result(drive, op, Lv.S);
  res.average = steady_averages(drive, options, Lv, detail::hysteresis_factors(options, res, Lv.S));

  DynamicsReport& rep = res.report;
  rep.status = SteadyStatus::Settled;
  rep.num_newton_iterations = Lv.iterations;
  rep.num_ptc_steps = Lv.ptc_steps;
  rep.num_residual_evals = Lv.P.num_residuals;
  rep.num_jac_evals = Lv.P.num_jacobians;
  std::ostringstream msg;
  msg << "steady state solved (Eulerian chain, " << N << " nodes): " << Lv.iterations << " Newton iterations";
  if (Lv.ptc_steps > 0) msg << " (" << Lv.ptc_steps << " pseudo-transient steps)";
  detail::finish_result(res, m, 0.0, y, msg.str(), wall0);
  return res;
}

DynamicsResult solve_steady(const cases::Case& c, const DynamicsOptions& options) {
  return solve_steady(c.drive, operating_point(c), options);
}

}  // namespace vbelt::dynamics
