#include "relsph/exact/sr_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "gsl_tools.hpp"

namespace relsph::exact {

namespace {

void validate_state(const FlowState& s, const char* side) {
  std::ostringstream msg;
  if (!(s.rho > 0.0) || !std::isfinite(s.rho)) {
    msg << side << " state: density rho must be positive and finite, got " << s.rho;
  } else if (!(s.p >= 0.0) || !std::isfinite(s.p)) {
    msg << side << " state: pressure p must be non-negative and finite, got " << s.p;
  } else if (!std::isfinite(s.rapidity) || !std::isfinite(s.ut)) {
    msg << side << " state: velocity must satisfy vx^2 + vt^2 < 1";
  } else {
    return;
  }
  throw Error(msg.str());
}

FlowState checked_flow_state(const PrimitiveState& s, const char* side) {
  const double v2 = s.vx * s.vx + s.vt * s.vt;
  if (!(v2 < 1.0)) {
    std::ostringstream msg;
    msg << side << " state: |v| must be < 1, got vx = " << s.vx << ", vt = " << s.vt;
    throw Error(msg.str());
  }
  return FlowState::from_primitive(s);
}

}  // namespace

RiemannSolver::RiemannSolver(std::shared_ptr<const Eos> eos, const PrimitiveState& left,
                             const PrimitiveState& right)
    : RiemannSolver(std::move(eos), checked_flow_state(left, "left"),
                    checked_flow_state(right, "right")) {}

RiemannSolver::RiemannSolver(std::shared_ptr<const Eos> eos, const FlowState& left,
                             const FlowState& right)
    : eos_(std::move(eos)) {
  if (!eos_) throw Error("Riemann solver: no EOS given");
  validate_state(left, "left");
  validate_state(right, "right");
  const FlowState states[2] = {left, right};
  for (int k = 0; k < 2; ++k) {
    Side& s = sides_[k];
    s.state = states[k];
    s.h = eos_->enthalpy(s.state.rho, s.state.p);
    s.cs = s.state.p > 0.0 ? eos_->sound_speed(s.state.rho, s.state.p) : 0.0;
    s.A = s.h * s.state.ut;
    s.sign = k == 0 ? -1 : +1;
  }
  solve();
}

// ∫_p^{p_a} |d phi/d p'| dp' along the isentrope of side s (the rapidity a rarefaction gains).
double RiemannSolver::rarefaction_integral(const Side& s, double p) const {
  const FlowState& a = s.state;
  if (a.p == 0.0 || p >= a.p) return 0.0;
  if (s.A == 0.0) {
    const double i_a = eos_->riemann_invariant_integral(a.rho, a.p);
    if (p == 0.0) return i_a;
    return i_a - eos_->riemann_invariant_integral(eos_->isentrope_density(a.rho, a.p, p), p);
  }
  const double a2 = s.A * s.A;
  const auto slope = [&](double pp) {  // |d phi/d p| with tangential motion
    const double rho = eos_->isentrope_density(a.rho, a.p, pp);
    const double h = eos_->enthalpy(rho, pp);
    const double cs2 = eos_->sound_speed_squared(rho, pp);
    return std::sqrt(h * h + a2 * (1.0 - cs2)) / (rho * std::sqrt(cs2) * (h * h + a2));
  };
  if (p == 0.0) {
    return detail::integrate_singular(slope, 0.0, a.p, "rarefaction to vacuum", 1e-13);
  }
  // Smooth in s = ln p even when p << p_a.
  const auto slope_log = [&](double lp) {
    const double pp = std::exp(lp);
    return slope(pp) * pp;
  };
  return detail::integrate(slope_log, std::log(p), std::log(a.p), "rarefaction rapidity", 1e-14);
}

// Rapidity of the post-shock gas relative to the x-rest frame of the unshocked gas a.
double RiemannSolver::shock_rapidity(const Side& s, double p, double h_b, double rho_b) const {
  const FlowState& a = s.state;
  const double dp = p - a.p;
  if (a.ut == 0.0) {
    // W_rel^2 - 1 = [p][e] / ((e_a + p_a)(e_b + p_b)), e = rho h - p.
    const double e_a = a.rho * s.h - a.p;
    const double e_b = rho_b * h_b - p;
    const double de = (rho_b - a.rho) + (rho_b * (h_b - 1.0) - a.rho * (s.h - 1.0)) - dp;
    const double u2 = dp * de / ((e_a + a.p) * (e_b + p));
    return std::asinh(std::sqrt(std::max(u2, 0.0)));
  }
  // Pons, Marti & Mueller (2000): v_b = [p] / (V (rho_a h_a W_a^2 + [p])) with v_a = 0.
  const double speed = std::abs(std::tanh(shock_frame_speed(s, p, h_b, rho_b)));
  const double w_a2 = 1.0 + a.ut * a.ut;
  const double v_b = dp / (speed * (a.rho * s.h * w_a2 + dp));
  return std::atanh(v_b);
}

// Shock rapidity (signed, towards s.sign) in the x-rest frame of a: asinh(|j| / (rho_a W_a)),
// with the mass flux j^2 = [p] / (h_a/rho_a - h_b/rho_b).
double RiemannSolver::shock_frame_speed(const Side& s, double p, double h_b, double rho_b) const {
  const FlowState& a = s.state;
  const double dp = p - a.p;
  const double w_a = std::sqrt(1.0 + a.ut * a.ut);
  const double dx = s.h / a.rho - h_b / rho_b;
  double j2 = 0.0;
  if (dx > 0.0 && dp > 1e-13 * a.p) {
    j2 = dp / dx;
  } else {
    // Infinitesimal shock: the acoustic limit j^2 = (rho h c_s)^2 / (1 - c_s^2) of the mean state.
    const double rho = 0.5 * (a.rho + rho_b);
    const double h = 0.5 * (s.h + h_b);
    const double cs2 = eos_->sound_speed_squared(rho, 0.5 * (a.p + p));
    j2 = rho * rho * h * h * cs2 / (1.0 - cs2);
  }
  return s.sign * std::asinh(std::sqrt(j2) / (a.rho * w_a));
}

double RiemannSolver::rapidity_gain(const Side& s, double p) const {
  const FlowState& a = s.state;
  if (p <= a.p) return -rarefaction_integral(s, p);
  const double z_b = eos_->taub_enthalpy_excess(a.rho, a.p, p);
  const double rho_b = eos_->density_from_enthalpy_excess(z_b, p);
  return shock_rapidity(s, p, 1.0 + z_b, rho_b);
}

FlowState RiemannSolver::post_wave(const Side& s, double p) const {
  const FlowState& a = s.state;
  FlowState b;
  b.p = p;
  double h_b = 1.0;
  if (p <= a.p) {
    b.rho = p == a.p ? a.rho : eos_->isentrope_density(a.rho, a.p, p);
    h_b = p > 0.0 ? eos_->enthalpy(b.rho, p) : 1.0;
    b.rapidity = a.rapidity - s.sign * rarefaction_integral(s, p);
  } else {
    const double z_b = eos_->taub_enthalpy_excess(a.rho, a.p, p);
    b.rho = eos_->density_from_enthalpy_excess(z_b, p);
    h_b = 1.0 + z_b;
    b.rapidity = a.rapidity + s.sign * shock_rapidity(s, p, h_b, b.rho);
  }
  b.ut = s.A / h_b;
  return b;
}

FlowState RiemannSolver::wave_curve(int side, double p) const {
  if (side != 0 && side != 1) throw Error("wave_curve: side must be 0 (left) or 1 (right)");
  if (!(p >= 0.0)) throw Error("wave_curve: pressure must be non-negative");
  return post_wave(sides_[side], p);
}

// Rapidity of the acoustic characteristic facing away from the contact, for a state on side s:
// phi + sign * artanh(c'), with c' = c_s / sqrt(1 + ut^2 (1 - c_s^2)) the sound speed along x
// seen in the x-rest frame of a fluid with tangential four-velocity ut.
double RiemannSolver::characteristic_rapidity(const Side& s, double rho, double p,
                                              double rapidity) const {
  if (p == 0.0) return rapidity;
  const double h = eos_->enthalpy(rho, p);
  const double ut = s.A / h;
  const double cs2 = eos_->sound_speed_squared(rho, p);
  const double c_x = std::sqrt(cs2 / (1.0 + ut * ut * (1.0 - cs2)));
  return rapidity + s.sign * std::atanh(c_x);
}

// The state inside the fan of side s whose characteristic has rapidity chi:
// solve artanh(c'(p)) - R(p) = sign (chi - phi_a) for p between the tail and the head.
FlowState RiemannSolver::fan_state(const Side& s, double chi) const {
  const FlowState& a = s.state;
  const double p_tail = vacuum_ ? 0.0 : star_.p;
  const auto mismatch = [&](double p) {
    const double rho = p > 0.0 ? eos_->isentrope_density(a.rho, a.p, p) : 0.0;
    const double phi = a.rapidity - s.sign * rarefaction_integral(s, p);
    return s.sign * (characteristic_rapidity(s, rho, p, phi) - chi);
  };
  // At a fan edge, chi and the edge's characteristic agree to round-off while the mismatch at
  // the tail carries the error of the rarefaction integral (~1e-13): a root that is not
  // bracketed lies at the edge nearer in value.
  const double f_tail = mismatch(p_tail);
  const double f_head = mismatch(a.p);
  if ((f_tail > 0.0) == (f_head > 0.0) && std::min(std::abs(f_tail), std::abs(f_head)) <= 1e-10) {
    return post_wave(s, std::abs(f_tail) < std::abs(f_head) ? p_tail : a.p);
  }
  const double p = detail::find_root(mismatch, p_tail, a.p, "rarefaction fan", 1e-15, 0.0);
  return post_wave(s, p);
}

void RiemannSolver::solve() {
  const Side& L = sides_[0];
  const Side& R = sides_[1];
  const double approach = L.state.rapidity - R.state.rapidity;
  // phi_L*(p) - phi_R*(p); decreasing in p.
  const auto mismatch = [&](double p) {
    return approach - rapidity_gain(L, p) - rapidity_gain(R, p);
  };

  const double f0 = approach + rarefaction_integral(L, 0.0) + rarefaction_integral(R, 0.0);
  vacuum_ = f0 <= 0.0;
  if (vacuum_) {
    star_ = StarRegion{};
    star_.vx = std::numeric_limits<double>::quiet_NaN();
    star_.rapidity = star_.vx;
    vacuum_edge_rapidities_[0] = L.state.rapidity + rarefaction_integral(L, 0.0);
    vacuum_edge_rapidities_[1] = R.state.rapidity - rarefaction_integral(R, 0.0);
    for (int k = 0; k < 2; ++k) {
      vacuum_edges_[k] = std::tanh(vacuum_edge_rapidities_[k]);
      const Side& s = sides_[k];
      Wave& w = waves_[k];
      w.kind = WaveKind::Rarefaction;
      w.head_rapidity = characteristic_rapidity(s, s.state.rho, s.state.p, s.state.rapidity);
      w.tail_rapidity = vacuum_edge_rapidities_[k];
      w.head = std::tanh(w.head_rapidity);
      w.tail = std::tanh(w.tail_rapidity);
      star_states_[k] = FlowState{0.0, 0.0, vacuum_edge_rapidities_[k], 0.0};
    }
    return;
  }

  const double p_min = std::min(L.state.p, R.state.p);
  const double p_max = std::max(L.state.p, R.state.p);
  double p_star = 0.0;
  const auto log_mismatch = [&](double lp) { return mismatch(std::exp(lp)); };
  if (p_min > 0.0 && mismatch(p_min) <= 0.0) {
    // Two rarefactions: f(0) > 0 >= f(p_min).
    p_star =
        detail::find_root(mismatch, 0.0, p_min, "star pressure (two rarefactions)", 4e-16, 0.0);
  } else if (p_max > p_min && mismatch(p_max) <= 0.0) {
    // One shock, one rarefaction.
    if (p_min > 0.0) {
      p_star = std::exp(detail::find_root(log_mismatch, std::log(p_min), std::log(p_max),
                                          "star pressure (shock and rarefaction)", 0.0, 2e-16));
    } else {
      p_star = detail::find_root(mismatch, 0.0, p_max, "star pressure (shock and rarefaction)",
                                 4e-16, 0.0);
    }
  } else {
    // Two shocks: the star pressure exceeds p_max. Start from a strong-shock estimate and widen
    // the bracket by decades, a bounded number of times.
    const double e_sum = L.state.rho * L.h + R.state.rho * R.h;
    double lo = p_max;
    double hi = std::max(p_max, 1e-300) + e_sum * (std::cosh(approach) - 1.0) + 2.0 * p_max;
    int widenings = 0;
    while (mismatch(hi) > 0.0) {
      lo = hi;
      hi *= 10.0;
      if (++widenings > 60 || !std::isfinite(hi)) {
        throw Error("star pressure (two shocks): could not bracket the root");
      }
    }
    if (lo > 0.0) {
      p_star = std::exp(detail::find_root(log_mismatch, std::log(lo), std::log(hi),
                                          "star pressure (two shocks)", 0.0, 2e-16));
    } else {
      p_star = detail::find_root(mismatch, lo, hi, "star pressure (two shocks)", 4e-16, 0.0);
    }
  }

  star_states_[0] = post_wave(L, p_star);
  star_states_[1] = post_wave(R, p_star);
  const double phi_star = 0.5 * (star_states_[0].rapidity + star_states_[1].rapidity);
  star_states_[0].rapidity = phi_star;
  star_states_[1].rapidity = phi_star;

  star_.p = p_star;
  star_.rapidity = phi_star;
  star_.vx = std::tanh(phi_star);
  star_.rho_left = star_states_[0].rho;
  star_.rho_right = star_states_[1].rho;
  star_.vt_left = star_states_[0].vt();
  star_.vt_right = star_states_[1].vt();
  star_.W_left = star_states_[0].lorentz_factor();
  star_.W_right = star_states_[1].lorentz_factor();

  for (int k = 0; k < 2; ++k) {
    const Side& s = sides_[k];
    Wave& w = waves_[k];
    if (p_star > s.state.p) {
      w.kind = WaveKind::Shock;
      w.speed_rapidity = s.state.rapidity +
                         shock_frame_speed(s, p_star, eos_->enthalpy(star_states_[k].rho, p_star),
                                           star_states_[k].rho);
      w.speed = std::tanh(w.speed_rapidity);
    } else {
      w.kind = WaveKind::Rarefaction;
      w.head_rapidity = characteristic_rapidity(s, s.state.rho, s.state.p, s.state.rapidity);
      w.tail_rapidity = characteristic_rapidity(s, star_states_[k].rho, p_star, phi_star);
      w.head = std::tanh(w.head_rapidity);
      w.tail = std::tanh(w.tail_rapidity);
    }
  }
}

std::string RiemannSolver::pattern() const {
  if (vacuum_) return "RVR";
  std::string out;
  for (const Wave& w : waves_) out += w.kind == WaveKind::Shock ? 'S' : 'R';
  return out;
}

SampledState RiemannSolver::sample(double xi) const {
  if (std::isnan(xi)) throw Error("sample: xi is NaN");
  if (xi <= -1.0) return SampledState::from_flow(sides_[0].state);
  if (xi >= 1.0) return SampledState::from_flow(sides_[1].state);
  const double chi = std::atanh(xi);

  // Which side of the contact (or of the vacuum) the point lies on.
  int k = 0;
  if (vacuum_) {
    if (chi > vacuum_edge_rapidities_[0] && chi < vacuum_edge_rapidities_[1]) {
      SampledState v;
      v.rho = 0.0;
      v.p = 0.0;
      v.vx = xi;
      v.vt = 0.0;
      v.W = 1.0 / std::sqrt((1.0 - xi) * (1.0 + xi));
      return v;
    }
    k = chi <= vacuum_edge_rapidities_[0] ? 0 : 1;
  } else {
    k = chi < star_.rapidity ? 0 : 1;
  }
  const Side& s = sides_[k];
  const Wave& w = waves_[k];
  // Orientation: for the left side "outside" means chi smaller than the wave.
  const auto outside = [&](double edge) { return s.sign * (chi - edge) > 0.0; };
  if (w.kind == WaveKind::Shock) {
    return SampledState::from_flow(outside(w.speed_rapidity) ? s.state : star_states_[k]);
  }
  if (outside(w.head_rapidity) || chi == w.head_rapidity) return SampledState::from_flow(s.state);
  if (!outside(w.tail_rapidity)) return SampledState::from_flow(star_states_[k]);
  return SampledState::from_flow(fan_state(s, chi));
}

std::vector<double> RiemannSolver::discontinuities() const {
  std::vector<double> xs;
  for (int k = 0; k < 2; ++k) {
    const Wave& w = waves_[k];
    if (w.kind == WaveKind::Shock) {
      xs.push_back(w.speed);
    } else {
      xs.push_back(w.head);
      xs.push_back(w.tail);
    }
  }
  if (!vacuum_) xs.push_back(star_.vx);
  std::sort(xs.begin(), xs.end());
  return xs;
}

RiemannSolver::CellAverage RiemannSolver::cell_average(double x_l, double x_r, double t,
                                                       double x0) const {
  if (!(x_r > x_l)) throw Error("cell_average: needs x_r > x_l");
  if (!(t >= 0.0)) throw Error("cell_average: needs t >= 0");
  std::vector<double> cuts{x_l};
  if (t == 0.0) {
    if (x0 > x_l && x0 < x_r) cuts.push_back(x0);
  } else {
    for (double xi : discontinuities()) {
      const double x = x0 + xi * t;
      if (x > x_l && x < x_r) cuts.push_back(x);
    }
  }
  cuts.push_back(x_r);
  std::sort(cuts.begin(), cuts.end());

  const auto at = [&](double x) {
    if (t == 0.0) return SampledState::from_flow(x < x0 ? sides_[0].state : sides_[1].state);
    return sample((x - x0) / t);
  };
  double sums[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i];
    const double b = cuts[i + 1];
    if (b <= a) continue;
    const SampledState mid = at(0.5 * (a + b));
    const SampledState sa = at(a + 1e-12 * (b - a));
    const SampledState sb = at(b - 1e-12 * (b - a));
    const bool constant = sa.rho == mid.rho && sb.rho == mid.rho && sa.vx == mid.vx &&
                          sb.vx == mid.vx && sa.p == mid.p && sb.p == mid.p;
    const double width = b - a;
    if (constant) {
      const double vals[6] = {mid.rho, mid.p, mid.vx, mid.vt, mid.W, mid.N()};
      for (int f = 0; f < 6; ++f) sums[f] += vals[f] * width;
      continue;
    }
    // Inside a fan: all six fields from one self-similar solve per quadrature node. The
    // velocities may pass through zero (at a head at rest); they are judged on the scale of c.
    static constexpr double kFieldScales[6] = {0.0, 0.0, 1.0, 1.0, 0.0, 0.0};
    double fan[6];
    detail::integrate_smooth_fields(
        [&](double x, double* vals) {
          const SampledState q = at(x);
          vals[0] = q.rho;
          vals[1] = q.p;
          vals[2] = q.vx;
          vals[3] = q.vt;
          vals[4] = q.W;
          vals[5] = q.N();
        },
        6, a, b, fan, "cell average", 1e-12, kFieldScales);
    for (int f = 0; f < 6; ++f) sums[f] += fan[f];
  }
  const double len = x_r - x_l;
  return {sums[0] / len, sums[1] / len, sums[2] / len, sums[3] / len, sums[4] / len, sums[5] / len};
}

}  // namespace relsph::exact
