// vbeltcore — HeatSolver: assembly, time stepping and diagnostics (model and
// schemes in heat_solver.hpp).
#include "vbelt/thermal/heat_solver.hpp"

#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "thermal/detail/cholmod_llt.hpp"
#include "thermal/detail/element.hpp"
#include "vbelt/core/error.hpp"

namespace vbelt::thermal {

const char* to_string(TimeScheme s) {
  switch (s) {
    case TimeScheme::BackwardEuler: return "backward_euler";
    case TimeScheme::CrankNicolson: return "crank_nicolson";
    case TimeScheme::BDF2: return "bdf2";
  }
  return "?";
}
const char* to_string(MassType m) { return m == MassType::Consistent ? "consistent" : "lumped"; }
const char* to_string(CholmodOrdering o) {
  switch (o) {
    case CholmodOrdering::Default: return "default";
    case CholmodOrdering::AMD: return "amd";
    case CholmodOrdering::METIS: return "metis";
    case CholmodOrdering::NESDIS: return "nesdis";
  }
  return "?";
}
const char* to_string(CholmodMode m) {
  return m == CholmodMode::Simplicial ? "simplicial" : m == CholmodMode::Supernodal ? "supernodal" : "auto";
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;  // column-major, int indices (CHOLMOD_INT)
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool finite(double v) { return std::isfinite(v); }

/// Sparse list of a tag's boundary weights w_i = ∫_tag φ_i ds [m].
struct TagWeights {
  std::vector<int> node;
  std::vector<double> weight;
  double length = 0.0;
  double dot(const std::vector<double>& T) const {
    double s = 0.0;
    for (std::size_t k = 0; k < node.size(); ++k) s += weight[k] * T[node[k]];
    return s;
  }
};

struct Assembled {
  SpMat K, M, pattern;         // conduction, mass, and the union pattern (all zeros)
  std::vector<SpMat> R;        // unit-h Robin matrix per tag
  std::vector<TagWeights> tag; // per tag
  std::vector<double> area_w;  // ∫ φ_i dA [m^2]
};

Assembled assemble(const Mesh& m, MassType mass) {
  using detail::shape;
  using detail::shape_grad;
  using detail::tri_geom;
  using detail::tri_rule;
  const int n = static_cast<int>(m.num_nodes());
  const int npt = m.nodes_per_triangle();
  const auto& q = tri_rule();
  std::vector<Eigen::Triplet<double>> tk, tm;
  tk.reserve(m.triangles.size() * npt * npt);
  tm.reserve(m.triangles.size() * npt * npt);
  Assembled a;
  a.area_w.assign(n, 0.0);
  for (std::size_t e = 0; e < m.triangles.size(); ++e) {
    const auto& t = m.triangles[e];
    const auto& mat = m.materials[m.triangle_material[e]];
    const auto g = tri_geom(m, t);
    double ke[6][6] = {}, me[6][6] = {};
    for (int k = 0; k < q.n; ++k) {
      const auto N = shape(m.order, q.l[k]);
      const auto G = shape_grad(m.order, q.l[k], g);
      const double w = q.w[k] * g.area;
      for (int i = 0; i < npt; ++i) {
        a.area_w[t[i]] += w * N[i];
        for (int j = 0; j < npt; ++j) {
          ke[i][j] += w * mat.conductivity * dot(G[i], G[j]);
          me[i][j] += w * mat.density * mat.specific_heat * N[i] * N[j];
        }
      }
    }
    if (mass == MassType::Lumped) {
      // HRZ: diagonal scaled to the element's total heat capacity (equals
      // row-sum lumping for P1; keeps P2 vertex masses positive).
      double total = 0.0, diag = 0.0;
      for (int i = 0; i < npt; ++i) {
        diag += me[i][i];
        for (int j = 0; j < npt; ++j) total += me[i][j];
      }
      for (int i = 0; i < npt; ++i) {
        const double d = me[i][i] * total / diag;
        for (int j = 0; j < npt; ++j) me[i][j] = 0.0;
        me[i][i] = d;
      }
    }
    for (int i = 0; i < npt; ++i)
      for (int j = 0; j < npt; ++j) {
        tk.emplace_back(t[i], t[j], ke[i][j]);
        if (me[i][j] != 0.0) tm.emplace_back(t[i], t[j], me[i][j]);
      }
  }
  a.K.resize(n, n);
  a.K.setFromTriplets(tk.begin(), tk.end());
  a.M.resize(n, n);
  a.M.setFromTriplets(tm.begin(), tm.end());

  const std::size_t ntags = m.tag_names.size();
  a.R.assign(ntags, SpMat(n, n));
  a.tag.assign(ntags, TagWeights{});
  std::vector<std::vector<Eigen::Triplet<double>>> tr(ntags);
  std::vector<std::vector<double>> wdense(ntags);
  const detail::EdgeRule eq;
  const int nper = m.order == 1 ? 2 : 3;
  for (const auto& be : m.boundary_edges) {
    const double len = norm(m.nodes[be.nodes[1]] - m.nodes[be.nodes[0]]);
    double re[3][3] = {}, we[3] = {};
    for (int k = 0; k < 3; ++k) {
      const auto N = detail::edge_shape(m.order, eq.s[k]);
      for (int i = 0; i < nper; ++i) {
        we[i] += eq.w[k] * len * N[i];
        for (int j = 0; j < nper; ++j) re[i][j] += eq.w[k] * len * N[i] * N[j];
      }
    }
    auto& wd = wdense[be.tag];
    if (wd.empty()) wd.assign(n, 0.0);
    for (int i = 0; i < nper; ++i) {
      wd[be.nodes[i]] += we[i];
      for (int j = 0; j < nper; ++j) tr[be.tag].emplace_back(be.nodes[i], be.nodes[j], re[i][j]);
    }
    a.tag[be.tag].length += len;
  }
  for (std::size_t t = 0; t < ntags; ++t) {
    a.R[t].setFromTriplets(tr[t].begin(), tr[t].end());
    for (int i = 0; i < n && !wdense[t].empty(); ++i)
      if (wdense[t][i] != 0.0) {
        a.tag[t].node.push_back(i);
        a.tag[t].weight.push_back(wdense[t][i]);
      }
  }
  // Union pattern: K already contains the full element connectivity (every
  // mass and boundary entry couples nodes of one element), so all system
  // matrices share K's pattern; keep explicit zeros so the pattern is fixed.
  a.pattern = a.K;
  for (int k = 0; k < a.pattern.outerSize(); ++k)
    for (SpMat::InnerIterator it(a.pattern, k); it; ++it) it.valueRef() = 0.0;
  a.pattern.makeCompressed();
  return a;
}

/// target += c A, where A's pattern is a subset of target's.
void axpy_into(SpMat& target, double c, const SpMat& A) {
  for (int k = 0; k < A.outerSize(); ++k) {
    SpMat::InnerIterator it_t(target, k);
    for (SpMat::InnerIterator it(A, k); it; ++it) {
      while (it_t && it_t.row() < it.row()) ++it_t;
      if (!it_t || it_t.row() != it.row())
        throw InvalidInput("mesh: boundary edge (" + std::to_string(it.row()) + ", " + std::to_string(k) +
                           ") is not an edge of any triangle");
      it_t.valueRef() += c * it.value();
    }
  }
}

}  // namespace

void HeatLoads::validate(const Mesh& mesh) const {
  if (!finite(volumetric_source))
    throw InvalidInput("HeatLoads.volumetric_source: got " + std::to_string(volumetric_source) +
                       " W/m^3, allowed finite");
  if (!(initial_temperature > 0 && finite(initial_temperature)))
    throw InvalidInput("HeatLoads.initial_temperature: got " + std::to_string(initial_temperature) +
                       " K, allowed > 0");
  std::set<std::string> seen;
  for (const auto& b : boundaries) {
    mesh.tag_id(b.tag);
    if (!seen.insert(b.tag).second) throw InvalidInput("HeatLoads.boundaries: tag '" + b.tag + "' given twice");
    if (!finite(b.heat_flux))
      throw InvalidInput("HeatLoads.boundaries[" + b.tag + "].heat_flux: got " + std::to_string(b.heat_flux) +
                         " W/m^2, allowed finite");
    if (!(b.heat_transfer_coeff >= 0 && finite(b.heat_transfer_coeff)))
      throw InvalidInput("HeatLoads.boundaries[" + b.tag + "].heat_transfer_coeff: got " +
                         std::to_string(b.heat_transfer_coeff) + " W/(m^2 K), allowed >= 0");
    if (!(b.reference_temperature > 0 && finite(b.reference_temperature)))
      throw InvalidInput("HeatLoads.boundaries[" + b.tag + "].reference_temperature: got " +
                         std::to_string(b.reference_temperature) + " K, allowed > 0");
  }
}

void SolverOptions::validate() const {
  if (!(time_step > 0 && finite(time_step)))
    throw InvalidInput("SolverOptions.time_step: got " + std::to_string(time_step) + " s, allowed > 0");
}

void TransientOptions::validate() const {
  solver.validate();
  if (!(duration > 0 && finite(duration)))
    throw InvalidInput("TransientOptions.duration: got " + std::to_string(duration) + " s, allowed > 0");
  if (!(steady_band_abs >= 0) || !(steady_band_rel >= 0) || steady_band_abs + steady_band_rel <= 0)
    throw InvalidInput("TransientOptions.steady_band_abs/rel: got " + std::to_string(steady_band_abs) + " K, " +
                       std::to_string(steady_band_rel) + ", allowed >= 0 and not both 0");
}

// ---------------------------------------------------------------------------
struct HeatSolver::Impl {
  Mesh mesh;
  SolverOptions opt;
  Assembled a;
  std::size_t ntags = 0;
  std::vector<double> q, h, Tref;  // per tag
  double qv = 0.0;
  std::vector<double> extra;
  std::vector<double> mass_w;      // M 1 [J/(m K)] per node
  double area = 0.0;

  std::vector<double> T, T_prev, f, rhs, work;
  bool f_dirty = true;
  int history = 0;                 // steps since the last restart (BDF2 start-up)

  enum class Kind { None, Theta, Bdf2 };
  Kind factored = Kind::None;      // what the factor currently holds
  bool matrices_dirty = true;      // h or dt changed
  SpMat S;                         // system matrix
  // Row-major copies for the right-hand-side products: a row-major sparse
  // matrix-vector product is a gather (dot per row), faster than the
  // column-major scatter, and the per-step cost is budgeted against the solve.
  Eigen::SparseMatrix<double, Eigen::RowMajor> M_rows, B_rows;
  detail::CholmodLLT llt;
  std::vector<double> step_heat;   // per tag
  SolverStats stats;

  Impl(const Mesh& m, const HeatLoads& loads, const SolverOptions& o) : mesh(m), opt(o), llt(o) {
    mesh.validate();
    opt.validate();
    loads.validate(mesh);
    const auto t0 = Clock::now();
    a = assemble(mesh, opt.mass);
    ntags = mesh.tag_names.size();
    q.assign(ntags, 0.0);
    h.assign(ntags, 0.0);
    Tref.assign(ntags, loads.initial_temperature);
    for (const auto& b : loads.boundaries) {
      const int t = mesh.tag_id(b.tag);
      q[t] = b.heat_flux;
      h[t] = b.heat_transfer_coeff;
      Tref[t] = b.reference_temperature;
    }
    qv = loads.volumetric_source;
    const int n = static_cast<int>(mesh.num_nodes());
    mass_w.assign(n, 0.0);
    for (int k = 0; k < a.M.outerSize(); ++k)
      for (SpMat::InnerIterator it(a.M, k); it; ++it) mass_w[it.row()] += it.value();
    for (double w : a.area_w) area += w;
    M_rows = a.M;
    T.assign(n, loads.initial_temperature);
    T_prev = T;
    f.assign(n, 0.0);
    rhs.assign(n, 0.0);
    work.assign(n, 0.0);
    step_heat.assign(ntags, 0.0);
    stats.assembly_seconds += seconds_since(t0);
  }

  void update_f() {
    if (!f_dirty) return;
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = qv * a.area_w[i];
    if (!extra.empty())
      for (std::size_t i = 0; i < f.size(); ++i) f[i] += extra[i];
    for (std::size_t t = 0; t < ntags; ++t) {
      const double g = q[t] + h[t] * Tref[t];
      if (g == 0.0) continue;
      const auto& tw = a.tag[t];
      for (std::size_t k = 0; k < tw.node.size(); ++k) f[tw.node[k]] += g * tw.weight[k];
    }
    f_dirty = false;
  }

  /// S = cm M + ck (K + Σ h R), B = bm M + bk (K + Σ h R), on the common pattern.
  void build(double cm, double ck, double bm, double bk) {
    const auto t0 = Clock::now();
    auto combo = [&](double m_coef, double k_coef) {
      SpMat X = a.pattern;
      if (m_coef != 0.0) axpy_into(X, m_coef, a.M);
      if (k_coef != 0.0) {
        axpy_into(X, k_coef, a.K);
        for (std::size_t t = 0; t < ntags; ++t)
          if (h[t] != 0.0) axpy_into(X, k_coef * h[t], a.R[t]);
      }
      return X;
    };
    S = combo(cm, ck);
    if (opt.scheme == TimeScheme::CrankNicolson) B_rows = combo(bm, bk);
    stats.assembly_seconds += seconds_since(t0);
  }

  void factor(Kind kind) {
    const double dt = opt.time_step;
    switch (kind) {
      case Kind::Theta: {
        const double th = opt.scheme == TimeScheme::CrankNicolson ? 0.5 : 1.0;
        build(1.0 / dt, th, 1.0 / dt, -(1.0 - th));  // B used by Crank–Nicolson only
        break;
      }
      case Kind::Bdf2: build(1.5 / dt, 1.0, 0.0, 0.0); break;
      case Kind::None: return;
    }
    if (!llt.analyzed()) {
      const auto t0 = Clock::now();
      llt.analyze(S, "time-step");
      stats.analysis_seconds += seconds_since(t0);
    }
    const auto t0 = Clock::now();
    llt.factorize(S, "time-step");
    stats.factorization_seconds += seconds_since(t0);
    ++stats.num_factorizations;
    stats.factor_nonzeros = llt.factor_nonzeros();
    stats.supernodal = llt.supernodal();
    factored = kind;
    matrices_dirty = false;
  }

  double tag_heat(std::size_t t, const std::vector<double>& field) const {
    const auto& tw = a.tag[t];
    return q[t] * tw.length + h[t] * (Tref[t] * tw.length - tw.dot(field));
  }

  void step(double time) {
    const auto t0 = Clock::now();
    update_f();
    const bool bdf2 = opt.scheme == TimeScheme::BDF2 && history >= 1;
    const Kind want = bdf2 ? Kind::Bdf2 : Kind::Theta;
    if (matrices_dirty || factored != want) factor(want);
    // rhs = B T^n (+ BDF2 history) + f
    const int n = static_cast<int>(T.size());
    Eigen::Map<const Eigen::VectorXd> Tn(T.data(), n);
    Eigen::Map<Eigen::VectorXd> r(rhs.data(), n);
    Eigen::Map<Eigen::VectorXd> w(work.data(), n);
    const double idt = 1.0 / opt.time_step;
    if (bdf2) {  // rhs = M (2 T^n − ½ T^{n−1}) / dt + f
      w = (2.0 * idt) * Tn - (0.5 * idt) * Eigen::Map<const Eigen::VectorXd>(T_prev.data(), n);
      r.noalias() = M_rows * w;
    } else if (opt.scheme == TimeScheme::CrankNicolson) {
      r.noalias() = B_rows * Tn;
    } else {  // backward Euler: rhs = M T^n / dt + f
      w = idt * Tn;
      r.noalias() = M_rows * w;
    }
    r += Eigen::Map<const Eigen::VectorXd>(f.data(), n);
    const bool cn = opt.scheme == TimeScheme::CrankNicolson;
    if (cn)
      for (std::size_t t = 0; t < ntags; ++t) step_heat[t] = 0.5 * tag_heat(t, T);
    const auto ts = Clock::now();
    llt.solve(rhs.data(), work.data());
    stats.solve_seconds += seconds_since(ts);
    ++stats.num_solves;
    for (double v : work)
      if (!std::isfinite(v))
        throw SolverError("heat solver: non-finite temperature after a step", time,
                          "check the loads and materials; reduce the time step");
    T_prev.swap(T);
    T.swap(work);
    for (std::size_t t = 0; t < ntags; ++t)
      step_heat[t] = cn ? step_heat[t] + 0.5 * tag_heat(t, T) : tag_heat(t, T);
    ++history;
    ++stats.num_steps;
    stats.step_seconds += seconds_since(t0);
  }
};

HeatSolver::HeatSolver(const Mesh& mesh, const HeatLoads& loads, const SolverOptions& options)
    : impl_(std::make_unique<Impl>(mesh, loads, options)) {}
HeatSolver::~HeatSolver() = default;
HeatSolver::HeatSolver(HeatSolver&&) noexcept = default;
HeatSolver& HeatSolver::operator=(HeatSolver&&) noexcept = default;

void HeatSolver::set_heat_flux(const std::string& tag, double v) {
  if (!finite(v)) throw InvalidInput("set_heat_flux(" + tag + "): got " + std::to_string(v) + " W/m^2, allowed finite");
  impl_->q[impl_->mesh.tag_id(tag)] = v;
  impl_->f_dirty = true;
}
void HeatSolver::set_reference_temperature(const std::string& tag, double v) {
  if (!(v > 0 && finite(v)))
    throw InvalidInput("set_reference_temperature(" + tag + "): got " + std::to_string(v) + " K, allowed > 0");
  impl_->Tref[impl_->mesh.tag_id(tag)] = v;
  impl_->f_dirty = true;
}
void HeatSolver::set_volumetric_source(double v) {
  if (!finite(v)) throw InvalidInput("set_volumetric_source: got " + std::to_string(v) + " W/m^3, allowed finite");
  impl_->qv = v;
  impl_->f_dirty = true;
}
void HeatSolver::set_extra_load(std::vector<double> load) {
  if (!load.empty() && load.size() != impl_->mesh.num_nodes())
    throw InvalidInput("set_extra_load: got " + std::to_string(load.size()) + " values, allowed 0 or " +
                       std::to_string(impl_->mesh.num_nodes()));
  impl_->extra = std::move(load);
  impl_->f_dirty = true;
}
void HeatSolver::set_heat_transfer_coeff(const std::string& tag, double v) {
  if (!(v >= 0 && finite(v)))
    throw InvalidInput("set_heat_transfer_coeff(" + tag + "): got " + std::to_string(v) + " W/(m^2 K), allowed >= 0");
  auto& h = impl_->h[impl_->mesh.tag_id(tag)];
  if (h != v) {
    h = v;
    impl_->matrices_dirty = true;
    impl_->f_dirty = true;
  }
}
void HeatSolver::set_time_step(double dt) {
  if (!(dt > 0 && finite(dt))) throw InvalidInput("set_time_step: got " + std::to_string(dt) + " s, allowed > 0");
  if (dt != impl_->opt.time_step) {
    impl_->opt.time_step = dt;
    impl_->matrices_dirty = true;
    impl_->history = 0;  // BDF2 restarts with one backward-Euler step
  }
}
void HeatSolver::set_temperature(const std::vector<double>& temperature) {
  if (temperature.size() != impl_->mesh.num_nodes())
    throw InvalidInput("set_temperature: got " + std::to_string(temperature.size()) + " values, allowed " +
                       std::to_string(impl_->mesh.num_nodes()));
  impl_->T = temperature;
  impl_->T_prev = temperature;
  impl_->history = 0;
}

void HeatSolver::step() {
  impl_->step(time_);
  time_ += impl_->opt.time_step;
}
void HeatSolver::advance(int n) {
  for (int k = 0; k < n; ++k) step();
}

std::vector<double> HeatSolver::solve_steady() {
  auto& I = *impl_;
  bool any = false;
  for (double hv : I.h) any |= hv > 0;
  if (!any)
    throw FactorizationError(
        "steady heat problem is singular: no boundary tag has a heat transfer coefficient > 0; "
        "add convection (Robin) on some boundary");
  I.update_f();
  SpMat A = I.a.pattern;
  axpy_into(A, 1.0, I.a.K);
  for (std::size_t t = 0; t < I.ntags; ++t)
    if (I.h[t] != 0.0) axpy_into(A, I.h[t], I.a.R[t]);
  detail::CholmodLLT llt(I.opt);
  const auto t0 = Clock::now();
  llt.factorize(A, "steady conduction");
  I.stats.factorization_seconds += seconds_since(t0);
  ++I.stats.num_factorizations;
  std::vector<double> x(I.T.size());
  llt.solve(I.f.data(), x.data());
  ++I.stats.num_solves;
  return x;
}

const std::vector<double>& HeatSolver::temperature() const { return impl_->T; }
double HeatSolver::max_temperature() const { return *std::max_element(impl_->T.begin(), impl_->T.end()); }
double HeatSolver::mean_temperature() const { return mean_temperature(impl_->T); }
double HeatSolver::mean_temperature(const std::vector<double>& field) const {
  double s = 0.0;
  for (std::size_t i = 0; i < field.size(); ++i) s += impl_->a.area_w[i] * field[i];
  return s / impl_->area;
}
double HeatSolver::stored_energy() const {
  double s = 0.0;
  for (std::size_t i = 0; i < impl_->T.size(); ++i) s += impl_->mass_w[i] * impl_->T[i];
  return s;
}
double HeatSolver::boundary_heat(const std::string& tag) const {
  return impl_->tag_heat(static_cast<std::size_t>(impl_->mesh.tag_id(tag)), impl_->T);
}
const std::vector<double>& HeatSolver::last_step_boundary_heat() const { return impl_->step_heat; }
double HeatSolver::source_power() const {
  double s = impl_->qv * impl_->area;
  for (double v : impl_->extra) s += v;
  return s;
}
double HeatSolver::time_step() const { return impl_->opt.time_step; }
const Mesh& HeatSolver::mesh() const { return impl_->mesh; }
const SolverOptions& HeatSolver::options() const { return impl_->opt; }
const SolverStats& HeatSolver::stats() const { return impl_->stats; }

double HeatSolver::measure_bare_solve_seconds(int repetitions) {
  auto& I = *impl_;
  if (I.factored == Impl::Kind::None)
    throw SolverError("measure_bare_solve_seconds: no factor yet", time_, "take a step first");
  if (repetitions < 1) throw InvalidInput("measure_bare_solve_seconds: repetitions must be >= 1");
  std::vector<double> x(I.rhs.size());
  const auto t0 = Clock::now();
  for (int k = 0; k < repetitions; ++k) I.llt.solve(I.rhs.data(), x.data());
  return seconds_since(t0) / repetitions;
}

// ---------------------------------------------------------------------------
Vec2 default_sensor_point(const Mesh& mesh) {
  const auto b = mesh.bounding_box();
  return {0.5 * (b[0] + b[2]), b[3]};
}

TransientResult run_transient(const Mesh& mesh, const HeatLoads& loads, const TransientOptions& options) {
  options.validate();
  HeatSolver solver(mesh, loads, options.solver);
  TransientResult r;
  r.sensor_name = options.sensor_name;
  r.sensor_point = options.sensor ? *options.sensor : default_sensor_point(mesh);
  const auto b = mesh.bounding_box();
  const double size = std::max(b[2] - b[0], b[3] - b[1]);
  const auto loc = locate(solver.mesh(), r.sensor_point, 1e-9 * size);
  if (loc.triangle < 0)
    throw InvalidInput("TransientOptions.sensor: point (" + std::to_string(r.sensor_point.x) + ", " +
                       std::to_string(r.sensor_point.y) + ") m is outside the mesh");
  const int nsteps = static_cast<int>(std::ceil(options.duration / options.solver.time_step - 1e-9));
  r.times.reserve(nsteps + 1);
  auto record = [&] {
    r.times.push_back(solver.time());
    r.max_temperature.push_back(solver.max_temperature());
    r.mean_temperature.push_back(solver.mean_temperature());
    r.sensor_temperature.push_back(evaluate(solver.mesh(), solver.temperature(), loc));
  };
  record();
  for (int k = 0; k < nsteps; ++k) {
    solver.step();
    record();
  }
  r.final_field = solver.temperature();
  r.steady_field = solver.solve_steady();
  r.steady_max = *std::max_element(r.steady_field.begin(), r.steady_field.end());
  r.steady_mean = solver.mean_temperature(r.steady_field);
  r.steady_sensor = evaluate(solver.mesh(), r.steady_field, loc);
  const std::vector<double>* series = &r.sensor_temperature;
  double target = r.steady_sensor;
  if (options.steady_monitor == Monitor::Max) {
    series = &r.max_temperature;
    target = r.steady_max;
  } else if (options.steady_monitor == Monitor::Mean) {
    series = &r.mean_temperature;
    target = r.steady_mean;
  }
  const double rise = std::abs(target - series->front());
  const double band = std::max(options.steady_band_abs, options.steady_band_rel * rise);
  int first = -1;
  for (int k = static_cast<int>(series->size()) - 1; k >= 0; --k) {
    if (std::abs((*series)[k] - target) <= band) first = k;
    else break;
  }
  if (first >= 0) r.time_to_steady = r.times[first];
  r.stats = solver.stats();
  return r;
}

std::vector<double> solve_steady(const Mesh& mesh, const HeatLoads& loads, const SolverOptions& options) {
  HeatSolver s(mesh, loads, options);
  return s.solve_steady();
}

}  // namespace vbelt::thermal
