// vbeltcore — belt-chain model: element forces, right-hand side, exact
// sparse Jacobian, powers and energy. Equations: dynamics.hpp, chain_model.hpp.
#include "chain_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dual.hpp"

namespace vbelt::dynamics::detail {
namespace {

template <class S>
struct V2 {
  S x, y;
};
template <class S> V2<S> sub(const V2<S>& a, const V2<S>& b) { return {a.x - b.x, a.y - b.y}; }
template <class S> S dotp(const V2<S>& a, const V2<S>& b) { return a.x * b.x + a.y * b.y; }
template <class S> S crossp(const V2<S>& a, const V2<S>& b) { return a.x * b.y - a.y * b.x; }

// ---- axial element: nodes a, b; inputs qa, qb, ua, ub ----------------------
// T = EA ε + c_a ε̇; force on a: +T e, on b: −T e.
template <class S>
void axial(const ChainModel& m, const S* q_a, const S* q_b, const S* u_a, const S* u_b, S* f_a, S* f_b,
           double* damper_power) {
  const V2<S> d{q_b[0] - q_a[0], q_b[1] - q_a[1]};
  const S l = sqrt(d.x * d.x + d.y * d.y);
  const V2<S> e{d.x / l, d.y / l};
  const S strain = l / m.rest_length - 1.0;
  const S strain_rate = ((u_b[0] - u_a[0]) * e.x + (u_b[1] - u_a[1]) * e.y) / m.rest_length;
  const S tension = m.axial_stiffness * strain + m.axial_damping * strain_rate;
  f_a[0] = tension * e.x;
  f_a[1] = tension * e.y;
  f_b[0] = -f_a[0];
  f_b[1] = -f_a[1];
  if (damper_power) *damper_power = m.axial_damping * value(strain_rate) * value(strain_rate) * m.rest_length;
}

// ---- bending element at node i (neighbours a = i−1, b = i+1) --------------
// φ = turning angle between d1 = q_i − q_a and d2 = q_b − q_i;
// ∂φ/∂q_a = perp(d1)/|d1|², ∂φ/∂q_b = perp(d2)/|d2|², ∂φ/∂q_i = −(sum);
// M = k_b φ + c_b φ̇; generalized force −M ∂φ/∂q.
template <class S>
void bending(const ChainModel& m, const S* q[3], const S* u[3], S* f[3], double* damper_power) {
  const V2<S> d1{q[1][0] - q[0][0], q[1][1] - q[0][1]};
  const V2<S> d2{q[2][0] - q[1][0], q[2][1] - q[1][1]};
  const S phi = atan2(crossp(d1, d2), dotp(d1, d2));
  const S n1 = d1.x * d1.x + d1.y * d1.y;
  const S n2 = d2.x * d2.x + d2.y * d2.y;
  const V2<S> ga{-d1.y / n1, d1.x / n1};
  const V2<S> gb{-d2.y / n2, d2.x / n2};
  const V2<S> gi{-(ga.x + gb.x), -(ga.y + gb.y)};
  const S phi_dot = ga.x * u[0][0] + ga.y * u[0][1] + gi.x * u[1][0] + gi.y * u[1][1] + gb.x * u[2][0] +
                    gb.y * u[2][1];
  const S moment = m.bending_stiffness * phi + m.bending_damping * phi_dot;
  f[0][0] = -moment * ga.x;
  f[0][1] = -moment * ga.y;
  f[1][0] = -moment * gi.x;
  f[1][1] = -moment * gi.y;
  f[2][0] = -moment * gb.x;
  f[2][1] = -moment * gb.y;
  if (damper_power) *damper_power = m.bending_damping * value(phi_dot) * value(phi_dot);
}

// Jacobian of bending() in closed form (the Jacobian's hot loop; the same
// derivatives as the dual numbers give, to round-off). With G = ∂φ/∂q =
// (g_a, g_i, g_b), M = k φ + c φ̇, φ̇ = G·u and f_a = −M G_a:
//   ∂f_a/∂u_b = −c G_a G_bᵀ,
//   ∂f_a/∂q_b = −G_a (∂M/∂q_b)ᵀ − M ∂G_a/∂q_b,
//   ∂M/∂q_b = k G_b + c Σ_c (∂G_c/∂q_b) u_c,
// where g_a = perp(d1)/|d1|², g_b = perp(d2)/|d2|², g_i = −g_a − g_b and
// ∂(perp(d)/|d|²)/∂d = H(d) = [2xy, y²−x²; y²−x², −2xy]/|d|⁴ (symmetric):
// ∂G/∂(q_a, q_i, q_b) = [−H1, H1, 0; H1, H2 − H1, −H2; 0, −H2, H2].
// J[2a + r][k]: row r of node a's force, column k = 2b + c (q_b) or
// 6 + 2b + c (u_b), as the dual numbers' inputs.
void bending_jacobian(const ChainModel& m, const double* q[3], const double* u[3], double J[6][12]) {
  const double d1x = q[1][0] - q[0][0], d1y = q[1][1] - q[0][1];
  const double d2x = q[2][0] - q[1][0], d2y = q[2][1] - q[1][1];
  const double phi = std::atan2(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
  const double n1 = d1x * d1x + d1y * d1y, n2 = d2x * d2x + d2y * d2y;
  const double G[3][2] = {{-d1y / n1, d1x / n1},
                          {d1y / n1 + d2y / n2, -(d1x / n1 + d2x / n2)},
                          {-d2y / n2, d2x / n2}};
  auto hess = [](double x, double y, double n, double H[2][2]) {
    const double n_2 = 1.0 / (n * n);
    H[0][0] = 2.0 * x * y * n_2;
    H[0][1] = H[1][0] = (y * y - x * x) * n_2;
    H[1][1] = -H[0][0];
  };
  double H1[2][2], H2[2][2];
  hess(d1x, d1y, n1, H1);
  hess(d2x, d2y, n2, H2);
  // DG[a][b] = ∂G_a/∂q_b as coefficients of H1 and H2
  static constexpr double c1[3][3] = {{-1, 1, 0}, {1, -1, 0}, {0, 0, 0}};
  static constexpr double c2[3][3] = {{0, 0, 0}, {0, 1, -1}, {0, -1, 1}};
  auto DG = [&](int a, int b, int r, int c) { return c1[a][b] * H1[r][c] + c2[a][b] * H2[r][c]; };
  const double k = m.bending_stiffness, cb = m.bending_damping;
  double phi_dot = 0.0;
  for (int a = 0; a < 3; ++a) phi_dot += G[a][0] * u[a][0] + G[a][1] * u[a][1];
  const double M = k * phi + cb * phi_dot;
  double dM[3][2];  // ∂M/∂q_b
  for (int b = 0; b < 3; ++b)
    for (int c = 0; c < 2; ++c) {
      double s = 0.0;
      for (int a = 0; a < 3; ++a) s += DG(a, b, 0, c) * u[a][0] + DG(a, b, 1, c) * u[a][1];
      dM[b][c] = k * G[b][c] + cb * s;
    }
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 2; ++r)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 2; ++c) {
          J[2 * a + r][2 * b + c] = -G[a][r] * dM[b][c] - M * DG(a, b, r, c);
          J[2 * a + r][6 + 2 * b + c] = -cb * G[a][r] * G[b][c];
        }
}

// ---- contact of one belt element with one pulley (paper eq. 1) -----------
// Smooth contact geometry. The belt surface that touches the pulleys is the
// uniform quadratic B-spline of the node polygon: the piece of node i runs
// from the midpoint of chord (i−1, i) to that of (i, i+1),
//   p(s) = w0 q_{i−1} + w1 q_i + w2 q_{i+1},
//   w0 = (1 − s)²/2, w1 = −s² + s + 1/2, w2 = s²/2,  s ∈ [0, 1],
// and the material point's velocity is v(s) = Σ w_k u_k. The curve is C¹
// (tangent to every chord at its midpoint), straight where the nodes are
// collinear, and within O((l/R)⁴ R) of the circle on a seated circumscribed
// polygon, so a belt point closes onto a pulley tangentially: no chordal
// impact when a node enters a wrap and no kink in the contact force (the
// previous segment contact at the closest point had both). The contact law
// is evaluated at Q Gauss points per piece (weights g_q, Σ g_q = 1), each
// carrying g_q of the element's k_c and c_p; the force at a point is shared
// by the three nodes with the weights w_k (virtual work).
// At a point: δ = R − |p − c|,
//   F_N = k δ⁺^e + step(δ, 0, 0, δ_p, 1) c_p δ̇, smooth max(F_N, 0),
//   F_t = −μ' F_N v_t/√(v_t² + v_s²), v_t = (v − v_c)·t − ω |p − c|.
// Inputs: q_{i−1}(0,1) q_i(2,3) q_{i+1}(4,5) u_{i−1}(6,7) u_i(8,9)
// u_{i+1}(10,11) ω(12) θ(13) θ̇(14). Outputs: force on the three nodes
// (0..5), torque on the pulley about its axle (6), moment on the tensioner
// arm about the pivot (7).
// δ⁺^e without pow() for the common exponents (Hertz 1.5, linear, quadratic).
template <class S>
S contact_power(const S& x, double e) {
  if (e == 1.5) return x * sqrt(x);
  if (e == 1.0) return x;
  if (e == 2.0) return x * x;
  return pow(x, e);
}
constexpr int kContactInputs = 15;
constexpr int kContactOutputs = 8;
struct ContactPower {
  double friction = 0.0, damping = 0.0, potential = 0.0;
  double normal = 0.0, tangential = 0.0, slip = 0.0;  ///< F_N, F_t along t, v_t
};
// The contact law at one point of the belt surface: position (px, py),
// material velocity (bvx, bvy), pulley speed om, arm angle th and rate thd;
// the point carries the Gauss weight of its piece. Outputs: force on the
// belt point (f[0], f[1]), torque on the pulley (f[2]), moment on the arm
// (f[3]). contact() below spreads the force on the piece's three nodes;
// the Jacobian differentiates this function in its 7 inputs only and
// applies the (linear) spreading itself.
template <class S>
bool contact_at(const ChainModel& m, const PulleyModel& p, const S& px, const S& py, const S& bvx, const S& bvy,
                const S& om, const S& th, const S& thd, double weight, S f[4], ContactPower* pw) {
  S cx, cy, cdx, cdy;
  if (p.on_arm) {
    const S ct = cos(th), st = sin(th);
    cx = m.pivot.x + m.arm_length * ct;
    cy = m.pivot.y + m.arm_length * st;
    cdx = -m.arm_length * st * thd;
    cdy = m.arm_length * ct * thd;
  } else {
    cx = p.centre.x;
    cy = p.centre.y;
    cdx = 0.0;
    cdy = 0.0;
  }
  const S rx = px - cx, ry = py - cy;
  const S dist = sqrt(rx * rx + ry * ry);
  const S delta = p.radius - dist;
  // Smooth positive part of δ with compact support (half-width w): δ⁺ = 0
  // for δ ≤ −w, δ⁺ = δ for δ ≥ w, and in between δ⁺ = 2w (x³ − x⁴/2),
  // x = (δ + w)/(2w), whose slope is the cubic smooth step: C² across the
  // onset, so the force law and its Jacobian are continuous. (The earlier
  // 0.5 (δ + √(δ² + w²)) has an algebraic tail w²/(4|δ|): with a stiff
  // linear law it pressed nodes still millimetres off a rim, and the
  // saturated friction of those phantom contacts, at the rim speed of their
  // radius, pulled the entering span by ~20 N on the creep test drive.)
  const double w = m.onset_width;
  if (!(value(delta) > -w)) return false;
  S delta_pos;
  if (value(delta) >= w) {
    delta_pos = delta;
  } else {
    const S x = (delta + w) / (2.0 * w);
    delta_pos = (2.0 * w) * x * x * x * (1.0 - 0.5 * x);
  }
  const S nx = rx / dist, ny = ry / dist;
  const S tx = -ny, ty = nx;
  const S vx = bvx - cdx;
  const S vy = bvy - cdy;
  const S delta_dot = -(vx * nx + vy * ny);
  const S elastic = weight * m.contact_stiffness * contact_power(delta_pos, m.contact_exponent);
  S step;
  if (value(delta) <= 0.0) {
    step = 0.0;
  } else if (value(delta) >= m.damping_depth) {
    step = 1.0;
  } else {
    const S x = delta / m.damping_depth;
    step = x * x * (3.0 - 2.0 * x);
  }
  const S raw = elastic + step * (weight * m.contact_damping) * delta_dot;
  // smooth max(raw, 0): no adhesion while separating, without a kink
  const S soft = 0.1 * elastic;
  const S normal = 0.5 * (raw + sqrt(raw * raw + soft * soft));
  const S vt = vx * tx + vy * ty - om * dist;
  const double vs = m.stiction_velocity;
  const S tangential = -p.friction * normal * vt / sqrt(vt * vt + vs * vs);
  const S fx = normal * nx + tangential * tx;
  const S fy = normal * ny + tangential * ty;
  f[0] = fx;
  f[1] = fy;
  f[2] = -dist * tangential;
  if (p.on_arm) {
    // moment about the pivot of the force on the pulley, −F, at its centre
    f[3] = -((cx - m.pivot.x) * fy - (cy - m.pivot.y) * fx);
  } else {
    f[3] = 0.0;
  }
  if (pw) {
    pw->friction = -value(tangential) * value(vt);
    pw->normal = value(normal);
    pw->tangential = value(tangential);
    pw->slip = value(vt);
    pw->damping = (value(normal) - value(elastic)) * value(delta_dot);
    // potential of the elastic law in δ⁺ (dδ⁺/dδ ≈ 1 where the force
    // matters): ∫ g k δ^e dδ = elastic δ⁺/(e + 1)
    pw->potential = value(elastic) * value(delta_pos) / (m.contact_exponent + 1.0);
  }
  return true;
}
template <class S>
bool contact(const ChainModel& m, const PulleyModel& p, const S* in, const ChainModel::ContactPoint& g, S out[8],
             ContactPower* pw) {
  const double w0 = g.w0, w1 = g.w1, w2 = g.w2;
  const S px = w0 * in[0] + w1 * in[2] + w2 * in[4];
  const S py = w0 * in[1] + w1 * in[3] + w2 * in[5];
  const S bvx = w0 * in[6] + w1 * in[8] + w2 * in[10];
  const S bvy = w0 * in[7] + w1 * in[9] + w2 * in[11];
  S f[4];
  if (!contact_at(m, p, px, py, bvx, bvy, in[12], in[13], in[14], g.weight, f, pw)) return false;
  out[0] = w0 * f[0];
  out[1] = w0 * f[1];
  out[2] = w1 * f[0];
  out[3] = w1 * f[1];
  out[4] = w2 * f[0];
  out[5] = w2 * f[1];
  out[6] = f[2];
  out[7] = f[3];
  return true;
}

// Tensioner arm moment other than the belt: spring, pivot friction, stops.
template <class S>
S arm_moment(const ChainModel& m, const S& theta, const S& theta_dot, double* loss) {
  S moment = m.arm_preload - m.arm_stiffness * (theta - m.arm_reference);
  const double ws = m.arm_stiction_rate;
  const S fr = m.arm_friction * theta_dot / sqrt(theta_dot * theta_dot + ws * ws);
  moment = moment - fr;
  double l = value(fr) * value(theta_dot);
  if (value(theta) < m.arm_min) {
    moment = moment + m.stop_stiffness * (m.arm_min - theta) - m.stop_damping * theta_dot;
    l += m.stop_damping * value(theta_dot) * value(theta_dot);
  } else if (value(theta) > m.arm_max) {
    moment = moment + m.stop_stiffness * (m.arm_max - theta) - m.stop_damping * theta_dot;
    l += m.stop_damping * value(theta_dot) * value(theta_dot);
  }
  if (loss) *loss = l;
  return moment;
}

inline int wrap(int i, int n) { return (i % n + n) % n; }

// Nodes of the contact piece of node i: i−1, i, i+1.
inline void piece_nodes(const ChainModel& m, int i, int idx[3]) {
  idx[0] = (i == 0) ? m.num_nodes - 1 : i - 1;
  idx[1] = i;
  idx[2] = (i + 1 == m.num_nodes) ? 0 : i + 1;
}

// Inputs of the contact of the piece on nodes idx with a pulley.
void gather(const ChainModel& m, const int idx[3], double om, double theta, double theta_dot, const double* y,
            double in[kContactInputs]) {
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 2; ++c) {
      in[2 * a + c] = y[m.iq(idx[a]) + c];
      in[6 + 2 * a + c] = y[m.iu(idx[a]) + c];
    }
  in[12] = om;
  in[13] = theta;
  in[14] = theta_dot;
}

// Calls f(idx, out, power) for every active contact point of pulley j
// (the loop shared by rhs, powers, energy and pulley_force).
template <class F>
void for_each_contact(const ChainModel& m, std::size_t j, double t, const double* y, F&& f) {
  const auto& p = m.pulleys[j];
  const double om = m.omega(static_cast<int>(j), t, y);
  const double theta = m.has_arm ? y[m.itheta()] : 0.0;
  const double theta_dot = m.has_arm ? y[m.itheta_dot()] : 0.0;
  for (int i : m.candidates[j]) {
    int idx[3];
    piece_nodes(m, i, idx);
    double in[kContactInputs], out[kContactOutputs];
    gather(m, idx, om, theta, theta_dot, y, in);
    for (const auto& g : m.contact_quadrature) {
      ContactPower cp;
      if (contact<double>(m, p, in, g, out, &cp)) f(idx, out, cp);
    }
  }
}

// The Jacobian block of one contact piece (inputs in as gathered, outputs
// and inputs as in contact(), summed over the contact points; block zero on
// entry): the law at each point differentiated with K derivatives, in the
// point's position and material velocity (0..3), ω (4, if om_variable) and
// θ, θ̇ (5, 6, if K = 7), spread over the three nodes. False if no point
// touches.
template <int K>
bool contact_block(const ChainModel& m, const PulleyModel& p, const double in[kContactInputs], bool om_variable,
                   double block[kContactOutputs][kContactInputs]) {
  using DC = Dual<K>;
  const DC om_d = om_variable ? DC::variable(in[12], 4) : DC(in[12]);
  DC th_d(in[13]), thd_d(in[14]);
  if constexpr (K >= 7) {
    th_d = DC::variable(in[13], 5);
    thd_d = DC::variable(in[14], 6);
  }
  bool any = false;
  for (const auto& g : m.contact_quadrature) {
    const double w[3] = {g.w0, g.w1, g.w2};
    const DC px = DC::variable(w[0] * in[0] + w[1] * in[2] + w[2] * in[4], 0);
    const DC py = DC::variable(w[0] * in[1] + w[1] * in[3] + w[2] * in[5], 1);
    const DC bvx = DC::variable(w[0] * in[6] + w[1] * in[8] + w[2] * in[10], 2);
    const DC bvy = DC::variable(w[0] * in[7] + w[1] * in[9] + w[2] * in[11], 3);
    DC f[4];
    if (!contact_at(m, p, px, py, bvx, bvy, om_d, th_d, thd_d, g.weight, f, nullptr)) continue;
    any = true;
    // output rows: node a's force w_a f, the torque f[2], the arm moment f[3]
    for (int r = 0; r < kContactOutputs; ++r) {
      const DC& fr = r < 6 ? f[r % 2] : f[r - 4];
      const double wr = r < 6 ? w[r / 2] : 1.0;
      double* row = block[r];
      for (int b = 0; b < 3; ++b) {
        const double wb = wr * w[b];
        row[2 * b] += wb * fr.d[0];
        row[2 * b + 1] += wb * fr.d[1];
        row[6 + 2 * b] += wb * fr.d[2];
        row[6 + 2 * b + 1] += wb * fr.d[3];
      }
      if constexpr (K >= 5) row[12] += wr * fr.d[4];
      if constexpr (K >= 7) {
        row[13] += wr * fr.d[5];
        row[14] += wr * fr.d[6];
      }
    }
  }
  return any;
}

}  // namespace

// ---------------------------------------------------------------------------
double ChainModel::ramp(double t) const {
  if (ramp_time <= 0.0) return 1.0;
  const double x = (t - settle_time) / ramp_time;
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}
double ChainModel::ramp_rate(double t) const {
  if (ramp_time <= 0.0) return 0.0;
  const double x = (t - settle_time) / ramp_time;
  if (x <= 0.0 || x >= 1.0) return 0.0;
  return 30.0 * x * x * (1.0 - x) * (1.0 - x) / ramp_time;
}

Vec2 ChainModel::centre(int j, const double* y) const {
  const auto& p = pulleys[static_cast<std::size_t>(j)];
  if (!p.on_arm) return p.centre;
  const double th = y[itheta()];
  return {pivot.x + arm_length * std::cos(th), pivot.y + arm_length * std::sin(th)};
}

double ChainModel::omega(int j, double t, const double* y) const {
  const auto& p = pulleys[static_cast<std::size_t>(j)];
  return p.state < 0 ? driving_omega(t) : y[p.state];
}

void ChainModel::set_contact_points(int n) {
  // Gauss–Legendre nodes and weights on [−1, 1], n = 1..6
  static const double xs[6][6] = {
      {0.0},
      {-0.5773502691896257, 0.5773502691896257},
      {-0.7745966692414834, 0.0, 0.7745966692414834},
      {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526},
      {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640},
      {-0.9324695142031519, -0.6612093864662645, -0.2386191860831969, 0.2386191860831969, 0.6612093864662645,
       0.9324695142031519}};
  static const double ws[6][6] = {
      {2.0},
      {1.0, 1.0},
      {0.5555555555555556, 0.8888888888888888, 0.5555555555555556},
      {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538},
      {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891},
      {0.1713244923791704, 0.3607615730481386, 0.4679139345726910, 0.4679139345726910, 0.3607615730481386,
       0.1713244923791704}};
  if (n < 1 || n > 6) throw std::invalid_argument("contact points per piece must be 1..6");
  contact_quadrature.clear();
  for (int k = 0; k < n; ++k) {
    const double sk = 0.5 * (1.0 + xs[n - 1][k]);  // Gauss–Legendre point on [0, 1]
    ContactPoint g;
    g.weight = 0.5 * ws[n - 1][k];
    g.w0 = 0.5 * (1.0 - sk) * (1.0 - sk);
    g.w2 = 0.5 * sk * sk;
    g.w1 = 1.0 - g.w0 - g.w2;
    contact_quadrature.push_back(g);
  }
}

void ChainModel::finalize() {
  num_free = 0;
  for (auto& p : pulleys) p.state = -1;
  for (std::size_t j = 0; j < pulleys.size(); ++j)
    if (static_cast<int>(j) != driving) pulleys[j].state = 4 * num_nodes + num_free++;
  candidates.assign(pulleys.size(), {});

  // Pattern: the (row, col) pairs, bucketed by row (generated twice:
  // counted, then stored), then transposed into columns: walking the rows
  // in ascending order appends every column's rows in ascending order (a
  // counting sort, without a comparison sort per column), with repeated
  // pairs adjacent, which are dropped.
  const int n = size();
  auto for_each_entry = [&](auto&& add) {
    for (int k = 0; k < n; ++k) add(k, k);
    for (int i = 0; i < num_nodes; ++i)
      for (int c = 0; c < 2; ++c) add(iq(i) + c, iu(i) + c);
    // node–node couplings through axial and bending elements: i with i±1, i±2
    for (int i = 0; i < num_nodes; ++i)
      for (int o = -2; o <= 2; ++o) {
        const int k = wrap(i + o, num_nodes);
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c) {
            add(iu(i) + r, iq(k) + c);
            add(iu(i) + r, iu(k) + c);
          }
      }
    // contacts: every node with every pulley
    for (const auto& p : pulleys) {
      int ext_cols[3], ext_rows[2], ne = 0, nr = 0;
      if (p.state >= 0) {
        ext_cols[ne++] = p.state;
        ext_rows[nr++] = p.state;
      }
      if (p.on_arm) {
        ext_cols[ne++] = itheta();
        ext_cols[ne++] = itheta_dot();
        ext_rows[nr++] = itheta_dot();
      }
      for (int i = 0; i < num_nodes; ++i) {
        const int node_cols[4] = {iq(i), iq(i) + 1, iu(i), iu(i) + 1};
        const int node_rows[2] = {iu(i), iu(i) + 1};
        for (int r : node_rows)
          for (int e = 0; e < ne; ++e) add(r, ext_cols[e]);
        for (int x = 0; x < nr; ++x)
          for (int c : node_cols) add(ext_rows[x], c);
      }
      for (int x = 0; x < nr; ++x)
        for (int e = 0; e < ne; ++e) add(ext_rows[x], ext_cols[e]);
    }
    if (has_arm) {
      add(itheta(), itheta_dot());
      add(itheta_dot(), itheta());
    }
  };
  const auto un = static_cast<std::size_t>(n);
  std::vector<long long> rstart(un + 1, 0), cstart(un + 1, 0);
  for_each_entry([&](int row, int col) {
    ++rstart[static_cast<std::size_t>(row) + 1];
    ++cstart[static_cast<std::size_t>(col) + 1];
  });
  for (std::size_t r = 0; r < un; ++r) rstart[r + 1] += rstart[r];
  const auto total = static_cast<std::size_t>(rstart[un]);
  std::vector<int> cols_by_row(total);
  {
    std::vector<long long> fill(rstart.begin(), rstart.end() - 1);
    for_each_entry([&](int row, int col) { cols_by_row[static_cast<std::size_t>(fill[static_cast<std::size_t>(row)]++)] = col; });
  }
  for (std::size_t c = 0; c < un; ++c) cstart[c + 1] += cstart[c];
  std::vector<int> rows_by_col(total);
  {
    std::vector<long long> fill(cstart.begin(), cstart.end() - 1);
    for (std::size_t r = 0; r < un; ++r)
      for (auto e = static_cast<std::size_t>(rstart[r]); e < static_cast<std::size_t>(rstart[r + 1]); ++e)
        rows_by_col[static_cast<std::size_t>(fill[static_cast<std::size_t>(cols_by_row[e])]++)] = static_cast<int>(r);
  }
  col_ptr.assign(un + 1, 0);
  row_idx.resize(total);
  std::size_t kept = 0;
  for (std::size_t c = 0; c < un; ++c) {
    for (auto e = static_cast<std::size_t>(cstart[c]); e < static_cast<std::size_t>(cstart[c + 1]); ++e)
      if (e == static_cast<std::size_t>(cstart[c]) || rows_by_col[e] != rows_by_col[e - 1]) row_idx[kept++] = rows_by_col[e];
    col_ptr[c + 1] = static_cast<long long>(kept);
  }
  row_idx.resize(kept);
  if (nnz() > std::numeric_limits<int>::max())
    throw std::length_error("belt-chain Jacobian pattern beyond 2^31 entries: too many nodes");
  build_slot_tables();
}

// Slots of one column at a time: scatter(col) writes the slot of every
// entry of the column into a table indexed by row, at(row) reads it back
// and checks that it lies in that column and holds that row (a stale value
// of another column, or the initial −1, fails the check: the pattern lacks
// the entry). A column costs one pass over its entries (~16 for a node
// column), where a binary search per entry cost ~80 instructions each.
struct ChainModel::ColumnSlots {
  const std::vector<long long>& col_ptr;
  const std::vector<long long>& row_idx;
  std::vector<long long> where;
  long long begin = 0, end = 0;
  int col = -1;
  ColumnSlots(const std::vector<long long>& cp, const std::vector<long long>& ri, int n)
      : col_ptr(cp), row_idx(ri), where(static_cast<std::size_t>(n), -1) {}
  void scatter(int c) {
    col = c;
    begin = col_ptr[static_cast<std::size_t>(c)];
    end = col_ptr[static_cast<std::size_t>(c) + 1];
    for (long long s = begin; s < end; ++s) where[static_cast<std::size_t>(row_idx[static_cast<std::size_t>(s)])] = s;
  }
  int at(int row) const {
    const long long s = where[static_cast<std::size_t>(row)];
    if (s < begin || s >= end || row_idx[static_cast<std::size_t>(s)] != row)
      throw std::logic_error("Jacobian entry (" + std::to_string(row) + ", " + std::to_string(col) +
                             ") is missing from the sparsity pattern");
    return static_cast<int>(s);
  }
};

// The slot tables of the element blocks (same orderings as in jacobian()),
// of the identity block ∂q̇/∂u and of the arm's entries.
void ChainModel::build_slot_tables() {
  const int nn = num_nodes;
  axial_slots_.assign(static_cast<std::size_t>(nn) * 32, -1);
  bending_slots_.assign(static_cast<std::size_t>(nn) * 72, -1);
  identity_slots_.assign(2 * static_cast<std::size_t>(nn), -1);
  ColumnSlots cs(col_ptr, row_idx, size());
  // The bending element of node i has the rows u and the columns q, u of
  // its three nodes idx = (i−1, i, i+1) (also the first 12 inputs of its
  // contact piece): every node column, scattered once, serves the three
  // elements i = k+1, k, k−1 in which node k is idx[0], idx[1], idx[2].
  for (int k = 0; k < nn; ++k)
    for (int col = 0; col < 4; ++col) {  // q_k (x, y), u_k (x, y)
      const int c = col % 2;
      cs.scatter(col < 2 ? iq(k) + c : iu(k) + c);
      // the column of u_k holds the identity entry of q_k
      if (col >= 2) identity_slots_[static_cast<std::size_t>(2 * k + c)] = cs.at(iq(k) + c);
      for (int a = 0; a < 3; ++a) {
        const int i = wrap(k + 1 - a, nn);  // the element in which node k is idx[a]
        int idx[3];
        piece_nodes(*this, i, idx);
        const int kk = (col < 2 ? 0 : 6) + 2 * a + c;  // the block's column
        int* bs = &bending_slots_[static_cast<std::size_t>(i) * 72];
        for (int b = 0; b < 3; ++b)
          for (int r = 0; r < 2; ++r) bs[(2 * b + r) * 12 + kk] = cs.at(iu(idx[b]) + r);
      }
    }
  // the axial element i (nodes i, i+1; rows u_i, u_{i+1}; columns q_i,
  // q_{i+1}, u_i, u_{i+1}) is the part of the bending block of node i at
  // rows 2..5 and columns 2..5, 8..11
  static constexpr int axial_col[8] = {2, 3, 4, 5, 8, 9, 10, 11};
  for (int i = 0; i < nn; ++i) {
    const int* bs = &bending_slots_[static_cast<std::size_t>(i) * 72];
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 8; ++k)
        axial_slots_[static_cast<std::size_t>(i * 32 + r * 8 + k)] = bs[(2 + r) * 12 + axial_col[k]];
  }
  if (has_arm) {
    arm_slots_[0] = static_cast<int>(slot(itheta(), itheta_dot()));
    arm_slots_[1] = static_cast<int>(slot(itheta_dot(), itheta()));
    arm_slots_[2] = static_cast<int>(slot(itheta_dot(), itheta_dot()));
  }
  build_contact_slot_tables(cs);
}

// The slots of the contact blocks outside the node rows × node columns:
// the node rows × the pulley's speed and arm columns, the speed and arm
// rows × the node columns and their corner (see ext_col_slots_ …). A
// piece's block entry is found from these by its node (jacobian()), so
// there is no table per piece.
void ChainModel::build_contact_slot_tables(ColumnSlots& cs) {
  const int nn = num_nodes;
  const std::size_t nu = 2 * static_cast<std::size_t>(nn), nc = 4 * static_cast<std::size_t>(nn);
  // rows of the states from 4N on (pulley speeds, arm) × node columns, for
  // all pulleys at once: one pass over each node column
  const int first_ext = 4 * nn, num_ext = dynamic_size() - first_ext;
  ext_row_slots_.assign(static_cast<std::size_t>(num_ext) * nc, -1);
  for (std::size_t k = 0; k < nc; ++k)
    for (long long s = col_ptr[k]; s < col_ptr[k + 1]; ++s) {
      const long long r = row_idx[static_cast<std::size_t>(s)];
      if (r >= first_ext && r < first_ext + num_ext)
        ext_row_slots_[static_cast<std::size_t>(r - first_ext) * nc + k] = static_cast<int>(s);
    }
  ext_col_slots_.assign(pulleys.size() * 3 * nu, -1);
  ext_corner_slots_.assign(pulleys.size() * 6, -1);
  for (std::size_t j = 0; j < pulleys.size(); ++j) {
    int ext_cols[3], ext_rows[2];
    contact_ext_states(static_cast<int>(j), ext_cols, ext_rows);
    for (int e = 0; e < 3; ++e) {
      if (ext_cols[e] < 0) continue;
      cs.scatter(ext_cols[e]);
      int* col = &ext_col_slots_[(3 * j + static_cast<std::size_t>(e)) * nu];
      for (std::size_t k = 0; k < nu; ++k) col[k] = cs.at(iu(0) + static_cast<int>(k));
      for (int x = 0; x < 2; ++x)
        if (ext_rows[x] >= 0) ext_corner_slots_[6 * j + static_cast<std::size_t>(3 * x + e)] = cs.at(ext_rows[x]);
    }
    // every node column holds the pulley's rows (the pattern couples every
    // node with every pulley)
    for (int x = 0; x < 2; ++x) {
      if (ext_rows[x] < 0) continue;
      const int* row = &ext_row_slots_[static_cast<std::size_t>(ext_rows[x] - first_ext) * nc];
      for (std::size_t k = 0; k < nc; ++k)
        if (row[k] < 0) (void)slot(ext_rows[x], static_cast<int>(k));  // throws: missing from the pattern
    }
  }
}

void ChainModel::contact_ext_states(int j, int ext_cols[3], int ext_rows[2]) const {
  const auto& p = pulleys[static_cast<std::size_t>(j)];
  ext_cols[0] = p.state;
  ext_cols[1] = p.on_arm ? itheta() : -1;
  ext_cols[2] = p.on_arm ? itheta_dot() : -1;
  ext_rows[0] = p.state;
  ext_rows[1] = p.on_arm ? itheta_dot() : -1;
}

long long ChainModel::slot(int row, int col) const {
  const auto b = row_idx.begin() + col_ptr[static_cast<std::size_t>(col)];
  const auto e = row_idx.begin() + col_ptr[static_cast<std::size_t>(col) + 1];
  const auto it = std::lower_bound(b, e, static_cast<long long>(row));
  if (it == e || *it != row)
    throw std::logic_error("Jacobian entry (" + std::to_string(row) + ", " + std::to_string(col) +
                           ") is missing from the sparsity pattern");
  return it - row_idx.begin();
}

void ChainModel::refresh_candidates(const double* y) {
  const double lim = 0.25 * contact_margin;
  bool moved = candidate_state.empty();
  for (int i = 0; i < num_nodes && !moved; ++i) {
    const double dx = y[iq(i)] - candidate_state[static_cast<std::size_t>(2 * i)];
    const double dy = y[iq(i) + 1] - candidate_state[static_cast<std::size_t>(2 * i + 1)];
    moved = dx * dx + dy * dy > lim * lim;
  }
  if (!moved && has_arm) moved = std::abs(y[itheta()] - candidate_state.back()) * arm_length > lim;
  if (moved) update_candidates(y);
}

void ChainModel::update_candidates(const double* y) {
  // A piece is a candidate when one of its contact points comes within
  // R + margin of the pulley centre (and, optionally, lies on the static
  // wrap arc ± wrap_margin).
  candidate_state.assign(y, y + 2 * num_nodes);
  candidate_state.push_back(has_arm ? y[itheta()] : 0.0);
  // A piece's points are within its longer chord of its centre node (the
  // B-spline weights are positive and sum to 1): a node farther than
  // reach + that chord from a centre has no point within reach (quick
  // reject, same lists).
  piece_extent_.resize(static_cast<std::size_t>(num_nodes));
  for (int i = 0; i < num_nodes; ++i) {
    int idx[3];
    piece_nodes(*this, i, idx);
    double l2 = 0.0;
    for (int a : {idx[0], idx[2]}) {
      const double dx = y[iq(a)] - y[iq(i)], dy = y[iq(a) + 1] - y[iq(i) + 1];
      l2 = std::max(l2, dx * dx + dy * dy);
    }
    piece_extent_[static_cast<std::size_t>(i)] = 1.001 * std::sqrt(l2) + 1e-9;
  }
  for (std::size_t j = 0; j < pulleys.size(); ++j) {
    auto& list = candidates[j];
    list.clear();
    const auto& p = pulleys[j];
    const Vec2 c = centre(static_cast<int>(j), y);
    const double reach = p.radius + contact_margin;
    const double reach2 = reach * reach;
    for (int i = 0; i < num_nodes; ++i) {
      {
        const double far = reach + piece_extent_[static_cast<std::size_t>(i)];
        const double dx = y[iq(i)] - c.x, dy = y[iq(i) + 1] - c.y;
        if (dx * dx + dy * dy > far * far) continue;
      }
      int idx[3];
      piece_nodes(*this, i, idx);
      bool near = false;
      for (const auto& g : contact_quadrature) {
        const double dx = g.w0 * y[iq(idx[0])] + g.w1 * y[iq(idx[1])] + g.w2 * y[iq(idx[2])] - c.x;
        const double dy = g.w0 * y[iq(idx[0]) + 1] + g.w1 * y[iq(idx[1]) + 1] + g.w2 * y[iq(idx[2]) + 1] - c.y;
        if (!(dx * dx + dy * dy < reach2)) continue;
        if (wrap_margin >= 0.0) {
          // position along the static wrap, in the wrap's sense, from its entry
          double a = p.sense * (std::atan2(dy, dx) - p.wrap_entry);
          a = std::remainder(a - 0.5 * p.wrap_angle, 2.0 * 3.14159265358979323846) + 0.5 * p.wrap_angle;
          if (a < -wrap_margin || a > p.wrap_angle + wrap_margin) continue;
        }
        near = true;
        break;
      }
      if (near) list.push_back(i);
    }
  }
}

void ChainModel::rhs(double t, const double* y, double* ydot) const {
  const int n = dynamic_size();
  const int nn = num_nodes;
  const std::size_t np = pulleys.size();
  std::fill(ydot, ydot + size(), 0.0);
  double* acc = ydot + 2 * nn;  // node forces first, divided by the mass at the end
  double* quad = ydot + n;
  for (int k = 0; k < 2 * nn; ++k) ydot[k] = y[2 * nn + k];
  double axial_power = 0.0, bending_power = 0.0;
  for (int i = 0; i < nn; ++i) {
    const int b = (i + 1 == nn) ? 0 : i + 1;
    double fa[2], fb[2], pd = 0.0;
    axial<double>(*this, y + iq(i), y + iq(b), y + iu(i), y + iu(b), fa, fb, &pd);
    axial_power += pd;
    acc[2 * i] += fa[0];
    acc[2 * i + 1] += fa[1];
    acc[2 * b] += fb[0];
    acc[2 * b + 1] += fb[1];
  }
  for (int i = 0; i < nn; ++i) {
    const int a = (i == 0) ? nn - 1 : i - 1;
    const int b = (i + 1 == nn) ? 0 : i + 1;
    const double* q[3] = {y + iq(a), y + iq(i), y + iq(b)};
    const double* u[3] = {y + iu(a), y + iu(i), y + iu(b)};
    double f0[2], f1[2], f2[2], pd = 0.0;
    double* f[3] = {f0, f1, f2};
    bending<double>(*this, q, u, f, &pd);
    bending_power += pd;
    acc[2 * a] += f0[0];
    acc[2 * a + 1] += f0[1];
    acc[2 * i] += f1[0];
    acc[2 * i + 1] += f1[1];
    acc[2 * b] += f2[0];
    acc[2 * b + 1] += f2[1];
  }
  const double theta = has_arm ? y[itheta()] : 0.0;
  const double theta_dot = has_arm ? y[itheta_dot()] : 0.0;
  double arm_belt = 0.0;
  const double s = ramp(t);
  for (std::size_t j = 0; j < np; ++j) {
    const auto& p = pulleys[j];
    const double om = omega(static_cast<int>(j), t, y);
    double torque = 0.0, fric = 0.0, damp = 0.0;
    for_each_contact(*this, j, t, y, [&](const int idx[3], const double out[], const ContactPower& cp) {
      for (int a = 0; a < 3; ++a) {
        acc[2 * idx[a]] += out[2 * a];
        acc[2 * idx[a] + 1] += out[2 * a + 1];
      }
      torque += out[6];
      arm_belt += out[7];
      fric += cp.friction;
      damp += cp.damping;
    });
    quad[1 + j] = fric;
    quad[1 + np + j] = damp;
    quad[1 + 3 * np + j] = torque * p.sense;
    if (p.state >= 0) {
      ydot[p.state] = (torque - p.sense * p.load_torque * s) / p.inertia;
      quad[1 + 2 * np + j] = p.sense * p.load_torque * s * om;
    } else {
      quad[0] = (p.inertia * driving_alpha(t) - torque) * om;
    }
  }
  const double inv_m = 1.0 / node_mass;
  for (int k = 0; k < 2 * nn; ++k) acc[k] *= inv_m;
  quad[1 + 4 * np] = axial_power;
  quad[2 + 4 * np] = bending_power;
  if (has_arm) {
    double loss = 0.0;
    ydot[itheta()] = theta_dot;
    ydot[itheta_dot()] = (arm_belt + arm_moment<double>(*this, theta, theta_dot, &loss)) / arm_inertia;
    quad[3 + 4 * np] = loss;
  }
}

void ChainModel::jacobian(double t, const double* y, double* values) const { fill_jacobian(t, y, values, true); }

void ChainModel::force_jacobian(double t, const double* y, double* values) const {
  fill_jacobian(t, y, values, false);
}

// ∂ẏ/∂y (per_mass) or ∂(M ẏ)/∂y (!per_mass): one code for both. The
// element forces' derivatives are multiplied by inv_m = 1/m (per_mass) or by
// exactly 1 (a product by 1.0 is exact, so the force Jacobian is the
// derivative of the forces without the round trip through 1/m and back);
// with per_mass the operations are those of ∂ẏ/∂y as always.
void ChainModel::fill_jacobian(double t, const double* y, double* values, bool per_mass) const {
  std::fill(values, values + nnz(), 0.0);
  const int nn = num_nodes;
  const double inv_m = per_mass ? 1.0 / node_mass : 1.0;
  for (int k = 0; k < 2 * nn; ++k) values[identity_slots_[static_cast<std::size_t>(k)]] += 1.0;
  // axial: inputs qa(0,1) qb(2,3) ua(4,5) ub(6,7)
  using D8 = Dual<8>;
  for (int i = 0; i < nn; ++i) {
    const int b = (i + 1 == nn) ? 0 : i + 1;
    D8 qa[2], qb[2], ua[2], ub[2];
    for (int c = 0; c < 2; ++c) {
      qa[c] = D8::variable(y[iq(i) + c], c);
      qb[c] = D8::variable(y[iq(b) + c], 2 + c);
      ua[c] = D8::variable(y[iu(i) + c], 4 + c);
      ub[c] = D8::variable(y[iu(b) + c], 6 + c);
    }
    D8 fa[2], fb[2];
    axial<D8>(*this, qa, qb, ua, ub, fa, fb, nullptr);
    const int* sl = &axial_slots_[static_cast<std::size_t>(i) * 32];
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 8; ++k) {
        values[sl[r * 8 + k]] += fa[r].d[static_cast<std::size_t>(k)] * inv_m;
        values[sl[(2 + r) * 8 + k]] += fb[r].d[static_cast<std::size_t>(k)] * inv_m;
      }
  }
  // bending: inputs q_a q_i q_b (0..5), u_a u_i u_b (6..11)
  for (int i = 0; i < nn; ++i) {
    const int idx[3] = {(i == 0) ? nn - 1 : i - 1, i, (i + 1 == nn) ? 0 : i + 1};
    const double* q[3] = {y + iq(idx[0]), y + iq(idx[1]), y + iq(idx[2])};
    const double* u[3] = {y + iu(idx[0]), y + iu(idx[1]), y + iu(idx[2])};
    double J[6][12];
    bending_jacobian(*this, q, u, J);
    const int* sl = &bending_slots_[static_cast<std::size_t>(i) * 72];
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < 12; ++k) values[sl[r * 12 + k]] += J[r][k] * inv_m;
  }
  add_contact_jacobian(t, y, values, inv_m, per_mass);
  const double theta = has_arm ? y[itheta()] : 0.0;
  const double theta_dot = has_arm ? y[itheta_dot()] : 0.0;
  if (has_arm) {
    values[arm_slots_[0]] += 1.0;
    using D2 = Dual<2>;
    const D2 m = arm_moment<D2>(*this, D2::variable(theta, 0), D2::variable(theta_dot, 1), nullptr);
    const double arm_scale = per_mass ? arm_inertia : 1.0;  // divisor: θ̈ = moment / I_arm
    values[arm_slots_[1]] += m.d[0] / arm_scale;
    values[arm_slots_[2]] += m.d[1] / arm_scale;
  }
}

void ChainModel::add_contact_jacobian(double t, const double* y, double* values, double node_scale,
                                      bool per_mass) const {
  const int nn = num_nodes;
  // contacts: the law at each point differentiated in its own inputs
  // (position, material velocity, ω, θ, θ̇: contact_at()), spread over the
  // piece's three nodes with the B-spline weights (chain rule of contact()),
  // summed over the points into the piece's block (inputs and outputs as in
  // contact()), then added at its slots
  const double theta = has_arm ? y[itheta()] : 0.0;
  const double theta_dot = has_arm ? y[itheta_dot()] : 0.0;
  for (std::size_t j = 0; j < pulleys.size(); ++j) {
    const auto& p = pulleys[j];
    const double om = omega(static_cast<int>(j), t, y);
    double scale[kContactOutputs];  // outputs → rates: 1/m, 1/I_j, 1/I_arm (or forces: 1)
    for (int r = 0; r < 6; ++r) scale[r] = node_scale;
    scale[6] = per_mass ? 1.0 / p.inertia : 1.0;
    scale[7] = has_arm ? (per_mass ? 1.0 / arm_inertia : 1.0) : 0.0;
    const std::size_t nu = 2 * static_cast<std::size_t>(nn), nc = 4 * static_cast<std::size_t>(nn);
    int ext_cols[3], ext_rows[2];
    contact_ext_states(static_cast<int>(j), ext_cols, ext_rows);
    const int* csl = &ext_col_slots_[3 * j * nu];
    const int* rsl[2] = {nullptr, nullptr};
    for (int x = 0; x < 2; ++x)
      if (ext_rows[x] >= 0) rsl[x] = &ext_row_slots_[static_cast<std::size_t>(ext_rows[x] - 4 * nn) * nc];
    const int* corner = &ext_corner_slots_[6 * j];
    for (int i : candidates[j]) {
      int idx[3];
      piece_nodes(*this, i, idx);
      double inv[kContactInputs];
      gather(*this, idx, om, theta, theta_dot, y, inv);
      double block[kContactOutputs][kContactInputs] = {};
      // derivatives in (p, v, ω, θ, θ̇): those of a pulley's constant ω and
      // of a fixed pulley's unused θ, θ̇ are zero and left out
      const bool any = p.on_arm ? contact_block<7>(*this, p, inv, p.state >= 0, block)
                       : p.state >= 0 ? contact_block<5>(*this, p, inv, true, block)
                                      : contact_block<4>(*this, p, inv, false, block);
      if (!any) continue;
      // slots: node rows × node columns those of the bending element of
      // node i; node rows × speed and arm columns by the node's row; speed
      // and arm rows × node columns by the column; their corner
      const int* bsl = &bending_slots_[static_cast<std::size_t>(i) * 72];
      int ccols[12];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c) {
          ccols[2 * a + c] = iq(idx[a]) + c;
          ccols[6 + 2 * a + c] = iu(idx[a]) + c;
        }
      // (each entry of a piece's block is a distinct (row, column): the
      // order of the additions within a piece does not matter)
      auto add = [&](int sk, double v, double sc) {
        if (sk >= 0 && v != 0.0) values[sk] += v * sc;
      };
      for (int r = 0; r < 6; ++r) {  // node rows
        const auto row = static_cast<std::size_t>(ccols[6 + r] - iu(0));
        for (int k = 0; k < 12; ++k) add(bsl[r * 12 + k], block[r][k], scale[r]);
        for (int e = 0; e < 3; ++e) add(csl[static_cast<std::size_t>(e) * nu + row], block[r][12 + e], scale[r]);
      }
      for (int x = 0; x < 2; ++x) {  // speed and arm rows
        if (!rsl[x]) continue;
        for (int k = 0; k < 12; ++k) add(rsl[x][ccols[k]], block[6 + x][k], scale[6 + x]);
        for (int e = 0; e < 3; ++e) add(corner[3 * x + e], block[6 + x][12 + e], scale[6 + x]);
      }
    }
  }
}

void ChainModel::powers(double t, const double* y, PowerTerms& pw) const {
  const std::size_t np = pulleys.size();
  pw.friction.assign(np, 0.0);
  pw.contact_damping.assign(np, 0.0);
  pw.output.assign(np, 0.0);
  pw.belt_torque.assign(np, 0.0);
  pw.axial_damper = pw.bending_damper = pw.arm = 0.0;
  const int nn = num_nodes;
  for (int i = 0; i < nn; ++i) {
    const int b = (i + 1 == nn) ? 0 : i + 1;
    double fa[2], fb[2], pd = 0.0;
    axial<double>(*this, y + iq(i), y + iq(b), y + iu(i), y + iu(b), fa, fb, &pd);
    pw.axial_damper += pd;
    const int a = (i == 0) ? nn - 1 : i - 1;
    const double* q[3] = {y + iq(a), y + iq(i), y + iq(b)};
    const double* u[3] = {y + iu(a), y + iu(i), y + iu(b)};
    double f0[2], f1[2], f2[2];
    double* f[3] = {f0, f1, f2};
    bending<double>(*this, q, u, f, &pd);
    pw.bending_damper += pd;
  }
  const double theta = has_arm ? y[itheta()] : 0.0;
  const double theta_dot = has_arm ? y[itheta_dot()] : 0.0;
  for (std::size_t j = 0; j < np; ++j) {
    const auto& p = pulleys[j];
    const double om = omega(static_cast<int>(j), t, y);
    double torque = 0.0;
    for_each_contact(*this, j, t, y, [&](const int*, const double out[], const ContactPower& cp) {
      torque += out[6];
      pw.friction[j] += cp.friction;
      pw.contact_damping[j] += cp.damping;
    });
    pw.belt_torque[j] = torque * p.sense;
    if (p.state >= 0) {
      pw.output[j] = p.sense * p.load_torque * ramp(t) * om;
    } else {
      pw.input = (p.inertia * driving_alpha(t) - torque) * om;
    }
  }
  if (has_arm) {
    double loss = 0.0;
    arm_moment<double>(*this, theta, theta_dot, &loss);
    pw.arm = loss;
  }
}

double ChainModel::energy(double t, const double* y) const {
  const int nn = num_nodes;
  double e = 0.0;
  for (int i = 0; i < nn; ++i) {
    e += 0.5 * node_mass * (y[iu(i)] * y[iu(i)] + y[iu(i) + 1] * y[iu(i) + 1]);
    const double eps = element_strain(y, i);
    e += 0.5 * axial_stiffness * eps * eps * rest_length;
    const int a = (i == 0) ? nn - 1 : i - 1;
    const int b = (i + 1 == nn) ? 0 : i + 1;
    const double d1x = y[iq(i)] - y[iq(a)], d1y = y[iq(i) + 1] - y[iq(a) + 1];
    const double d2x = y[iq(b)] - y[iq(i)], d2y = y[iq(b) + 1] - y[iq(i) + 1];
    const double phi = std::atan2(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
    e += 0.5 * bending_stiffness * phi * phi;
  }
  for (std::size_t j = 0; j < pulleys.size(); ++j) {
    const double om = omega(static_cast<int>(j), t, y);
    e += 0.5 * pulleys[j].inertia * om * om;
    for_each_contact(*this, j, t, y, [&](const int*, const double*, const ContactPower& cp) { e += cp.potential; });
  }
  if (has_arm) {
    const double th = y[itheta()], thd = y[itheta_dot()];
    e += 0.5 * arm_inertia * thd * thd;
    const double dth = th - arm_reference;
    e += 0.5 * arm_stiffness * dth * dth - arm_preload * dth;
    if (th < arm_min) e += 0.5 * stop_stiffness * (arm_min - th) * (arm_min - th);
    if (th > arm_max) e += 0.5 * stop_stiffness * (th - arm_max) * (th - arm_max);
  }
  return e;
}

double ChainModel::element_strain(const double* y, int i) const {
  const int b = (i + 1 == num_nodes) ? 0 : i + 1;
  return std::hypot(y[iq(b)] - y[iq(i)], y[iq(b) + 1] - y[iq(i) + 1]) / rest_length - 1.0;
}

double ChainModel::element_tension(const double* y, int i) const {
  const int b = (i + 1 == num_nodes) ? 0 : i + 1;
  double fa[2], fb[2];
  axial<double>(*this, y + iq(i), y + iq(b), y + iu(i), y + iu(b), fa, fb, nullptr);
  const double dx = y[iq(b)] - y[iq(i)], dy = y[iq(b) + 1] - y[iq(i) + 1];
  return (fa[0] * dx + fa[1] * dy) / std::hypot(dx, dy);
}

double ChainModel::node_curvature(const double* y, int i) const {
  const int nn = num_nodes;
  const int a = (i == 0) ? nn - 1 : i - 1;
  const int b = (i + 1 == nn) ? 0 : i + 1;
  const double d1x = y[iq(i)] - y[iq(a)], d1y = y[iq(i) + 1] - y[iq(a) + 1];
  const double d2x = y[iq(b)] - y[iq(i)], d2y = y[iq(b) + 1] - y[iq(i) + 1];
  const double phi = std::atan2(d1x * d2y - d1y * d2x, d1x * d2x + d1y * d2y);
  return 2.0 * phi / (std::hypot(d1x, d1y) + std::hypot(d2x, d2y));
}

void ChainModel::contact_state(double t, const double* y, std::vector<int>& pulley, std::vector<double>& normal,
                               std::vector<double>& friction, std::vector<double>& slip) const {
  const auto nn = static_cast<std::size_t>(num_nodes);
  pulley.assign(nn, -1);
  normal.assign(nn, 0.0);
  friction.assign(nn, 0.0);
  slip.assign(nn, 0.0);
  std::vector<double> best(nn, 0.0);
  for (std::size_t j = 0; j < pulleys.size(); ++j) {
    const double sense = pulleys[j].sense;
    std::vector<double> fn(nn, 0.0), ft(nn, 0.0), sv(nn, 0.0);
    for_each_contact(*this, j, t, y, [&](const int idx[3], const double*, const ContactPower& cp) {
      const auto i = static_cast<std::size_t>(idx[1]);
      fn[i] += cp.normal;
      ft[i] += sense * cp.tangential;
      sv[i] += cp.normal * sense * cp.slip;
    });
    for (std::size_t i = 0; i < nn; ++i)
      if (fn[i] > best[i]) {
        best[i] = fn[i];
        pulley[i] = static_cast<int>(j);
        normal[i] = fn[i];
        friction[i] = ft[i];
        slip[i] = sv[i] / fn[i];
      }
  }
}

Vec2 ChainModel::pulley_force(const double* y, int j, double t) const {
  Vec2 f;
  for_each_contact(*this, static_cast<std::size_t>(j), t, y, [&](const int*, const double out[], const ContactPower&) {
    f.x -= out[0] + out[2] + out[4];
    f.y -= out[1] + out[3] + out[5];
  });
  return f;
}

}  // namespace vbelt::dynamics::detail
