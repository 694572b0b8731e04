#include "relsph/verification/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "relsph/exact/advection.hpp"
#include "relsph/exact/eos.hpp"
#include "relsph/exact/simple_wave.hpp"
#include "relsph/exact/sr_riemann.hpp"
#include "relsph/exact/wall_shock.hpp"
#include "relsph/solver/errors.hpp"

namespace relsph::verification {

namespace {

std::shared_ptr<const exact::Eos> eos_of(const solver::Scene& scene) {
  return exact::make_eos(scene.eos, scene.gamma);
}

// A computing-frame (N, P, v) state of a scene as the exact solvers' rest-frame state.
exact::FlowState flow_state(const solver::SideState& s) {
  if (s.vt == 0.0) {
    const double w = 1.0 / std::sqrt((1.0 - s.v) * (1.0 + s.v));
    return exact::FlowState{s.N / w, s.P, std::atanh(s.v), 0.0};
  }
  const double w = 1.0 / std::sqrt((1.0 - s.v) * (1.0 + s.v) - s.vt * s.vt);
  return exact::FlowState::from_primitive({s.N / w, s.P, s.v, s.vt});
}

class RiemannReference final : public Reference {
 public:
  explicit RiemannReference(const solver::Scene& s)
      : solver_(eos_of(s), flow_state(s.initial.left), flow_state(s.initial.right)),
        x0_(s.initial.x0) {}
  std::string name() const override { return "exact Riemann solution (" + solver_.pattern() + ")"; }
  SampledState at(double x, double t) const override {
    if (t <= 0.0) {
      return SampledState::from_flow(x < x0_ ? solver_.left_state() : solver_.right_state());
    }
    return solver_.sample((x - x0_) / t);
  }
  SampledState average(double x_l, double x_r, double t) const override {
    const auto a = solver_.cell_average(x_l, x_r, t, x0_);
    return SampledState{a.rho, a.p, a.vx, a.vt, a.W};
  }
  std::vector<double> discontinuities(double t) const override {
    std::vector<double> xs;
    for (const exact::Wave* w : {&solver_.left_wave(), &solver_.right_wave()}) {
      if (w->kind == exact::WaveKind::Shock) xs.push_back(x0_ + w->speed * t);
    }
    if (!solver_.vacuum()) xs.push_back(x0_ + solver_.star().vx * t);
    return xs;
  }

 private:
  exact::RiemannSolver solver_;
  double x0_;
};

// The Riemann problem made periodic (initial.waves; scene.cpp, profile_line): on the line
// [0, L) the left state fills [0, x0) and the right state [x0, L), so there are two interfaces,
// A at s = x0 (left | right) and B at s = L = 0 (right | left). Until the outermost waves of A
// and B meet, the solution is the superposition of two 1-D Riemann solutions (Marti & Mueller
// 2003, Living Rev. Relativ. 6, 7, §2.4; the exact solver of sr_riemann.hpp): A's, sampled at
// (s - x0)/t, and B's, the problem with the states swapped, sampled at (s - L)/t on an unwrapped
// coordinate s in [c2, L + c1). The cuts c1 (between B's right front and A's left front) and c2
// (between A's right front and B's left front) lie in undisturbed states, where both solutions
// agree; they are the midpoints between the fronts.
class PeriodicRiemannReference final : public Reference {
 public:
  explicit PeriodicRiemannReference(const solver::Scene& s)
      : a_(eos_of(s), flow_state(s.initial.left), flow_state(s.initial.right)),
        b_(eos_of(s), flow_state(s.initial.right), flow_state(s.initial.left)),
        x0_(s.initial.x0 - s.line.min),
        period_(s.line.length()),
        offset_(s.line.min) {
    const double meet = meeting_time();
    if (!(s.t_end < meet)) {
      throw solver::InputError(s.origin + ": key 'time.t_end' = " + std::to_string(s.t_end) +
                               ": the waves of the two interfaces of the periodic Riemann problem "
                               "meet at t = " +
                               std::to_string(meet) +
                               ", after which the 1-D exact solution no longer holds; choose "
                               "time.t_end < " +
                               std::to_string(meet) + " (or a longer period)");
    }
  }
  std::string name() const override {
    return "exact Riemann solutions at two interfaces per period (" + a_.pattern() + " | " +
           b_.pattern() + ")";
  }

  /// The first time the outermost waves of A and B meet (across either undisturbed state).
  double meeting_time() const {
    const double inf = std::numeric_limits<double>::infinity();
    const auto [a_lo, a_hi] = fronts(a_);
    const auto [b_lo, b_hi] = fronts(b_);
    // Right state between A (at x0) and B (at L): x0 + a_hi t = L + b_lo t.
    const double t_right = a_hi > b_lo ? (period_ - x0_) / (a_hi - b_lo) : inf;
    // Left state between B (at 0) and A (at x0): b_hi t = x0 + a_lo t.
    const double t_left = b_hi > a_lo ? x0_ / (b_hi - a_lo) : inf;
    return std::min(t_right, t_left);
  }

  SampledState at(double x, double t) const override {
    const auto [c1, c2] = cuts(t);
    const double s = unwrap(x - offset_, c1);
    if (s < c2) {
      if (t <= 0.0) return SampledState::from_flow(s < x0_ ? a_.left_state() : a_.right_state());
      return a_.sample((s - x0_) / t);
    }
    if (t <= 0.0) return SampledState::from_flow(s < period_ ? b_.left_state() : b_.right_state());
    return b_.sample((s - period_) / t);
  }

  SampledState average(double x_l, double x_r, double t) const override {
    // Split [x_l, x_r] at the cuts (and their images), average each piece with the solution
    // that holds there, and weight the pieces by their lengths (the conventions of
    // RiemannSolver::cell_average: W is the average Lorentz factor).
    const auto [c1, c2] = cuts(t);
    const double lo = x_l - offset_;
    const double hi = x_r - offset_;
    std::vector<double> edges{lo, hi};
    const double k_lo = std::floor((lo - c1) / period_) - 1.0;
    const double k_hi = std::ceil((hi - c1) / period_) + 1.0;
    for (double k = k_lo; k <= k_hi; k += 1.0) {
      for (double c : {c1 + k * period_, c2 + k * period_}) {
        if (c > lo && c < hi) edges.push_back(c);
      }
    }
    std::sort(edges.begin(), edges.end());
    double sums[5] = {0, 0, 0, 0, 0};
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const double a = edges[i];
      const double b = edges[i + 1];
      if (!(b > a)) continue;
      // The piece's image in [c1, c1 + L) decides which solution holds there.
      const double shift = unwrap(0.5 * (a + b), c1) - 0.5 * (a + b);
      const bool in_a = 0.5 * (a + b) + shift < c2;
      const exact::RiemannSolver& solver = in_a ? a_ : b_;
      const auto avg = solver.cell_average(a + shift, b + shift, t, in_a ? x0_ : period_);
      const double vals[5] = {avg.rho, avg.p, avg.vx, avg.vt, avg.W};
      for (int f = 0; f < 5; ++f) sums[f] += (b - a) * vals[f];
    }
    const double len = hi - lo;
    return SampledState{sums[0] / len, sums[1] / len, sums[2] / len, sums[3] / len, sums[4] / len};
  }

  std::vector<double> discontinuities(double t) const override {
    // Shocks and contacts of both solutions on [0, L), with their images one period away (the
    // planar view's particle intervals can reach across s = 0 and s = L).
    std::vector<double> base;
    const auto add = [&](const exact::RiemannSolver& r, double at) {
      for (const exact::Wave* w : {&r.left_wave(), &r.right_wave()}) {
        if (w->kind == exact::WaveKind::Shock) base.push_back(at + w->speed * t);
      }
      if (!r.vacuum()) base.push_back(at + r.star().vx * t);
    };
    add(a_, x0_);
    add(b_, period_);
    std::vector<double> xs;
    for (double x : base) {
      const double s = unwrap(x, 0.0);
      for (double k : {-1.0, 0.0, 1.0}) xs.push_back(offset_ + s + k * period_);
    }
    return xs;
  }

 private:
  // The outermost wave speeds of a solution: shock speed or rarefaction head, left and right.
  static std::pair<double, double> fronts(const exact::RiemannSolver& r) {
    const exact::Wave& l = r.left_wave();
    const exact::Wave& rw = r.right_wave();
    return {l.kind == exact::WaveKind::Shock ? l.speed : l.head,
            rw.kind == exact::WaveKind::Shock ? rw.speed : rw.head};
  }
  std::pair<double, double> cuts(double t) const {
    const auto [a_lo, a_hi] = fronts(a_);
    const auto [b_lo, b_hi] = fronts(b_);
    return {0.5 * (b_hi * t + x0_ + a_lo * t), 0.5 * (x0_ + a_hi * t + period_ + b_lo * t)};
  }
  // The image of s in [c, c + L).
  double unwrap(double s, double c) const {
    double u = std::fmod(s - c, period_);
    if (u < 0.0) u += period_;
    if (u >= period_) u -= period_;
    return c + u;
  }

  exact::RiemannSolver a_;  // interface A at s = x0: left | right
  exact::RiemannSolver b_;  // interface B at s = L (= 0): right | left
  double x0_;               // A's position on the line, from its start
  double period_;
  double offset_;  // the line's start (0 for initial.waves)
};

class AdvectionReference final : public Reference {
 public:
  explicit AdvectionReference(const solver::Scene& s) : adv_(make(s)), s_(s) {}
  std::string name() const override { return "rigid advection"; }
  SampledState at(double x, double t) const override { return adv_.at(x, t); }
  SampledState average(double x_l, double x_r, double t) const override {
    return adv_.cell_average(x_l, x_r, t);
  }
  std::vector<double> discontinuities(double t) const override {
    if (s_.initial.type != "square") return {};
    const double len = s_.line.length();
    std::vector<double> xs;
    for (double j : {s_.initial.x_lo, s_.initial.x_hi}) {
      double x = j + s_.initial.v * t;
      x = s_.line.min + std::fmod(x - s_.line.min, len);
      if (x < s_.line.min) x += len;
      xs.push_back(x);
      xs.push_back(x - len);
      xs.push_back(x + len);
    }
    return xs;
  }

 private:
  static exact::Advection make(const solver::Scene& s) {
    const solver::InitialState& in = s.initial;
    const double w = 1.0 / std::sqrt((1.0 - in.v) * (1.0 + in.v));
    const double to_rest = in.density_frame == "lab" ? 1.0 / w : 1.0;
    if (in.type == "sine") {
      return exact::Advection::sine(in.mean * to_rest, in.amplitude * to_rest, in.P, in.v,
                                    s.line.min, s.line.max);
    }
    return exact::Advection::square(in.inside * to_rest, in.outside * to_rest, in.x_lo, in.x_hi,
                                    in.P, in.v, s.line.min, s.line.max);
  }
  exact::Advection adv_;
  solver::Scene s_;
};

class WallShockReference final : public Reference {
 public:
  explicit WallShockReference(const solver::Scene& s) : ws_(make(s)), x_wall_(s.line.max) {}
  std::string name() const override { return "wall shock"; }
  SampledState at(double x, double t) const override { return ws_.sample(x, t); }
  SampledState average(double x_l, double x_r, double t) const override {
    const double xs = x_wall_ - ws_.shock_speed() * t;
    const SampledState up = ws_.sample(xs - 1.0, t);
    const SampledState down = ws_.sample(x_wall_, t);
    const double f = std::clamp((xs - x_l) / (x_r - x_l), 0.0, 1.0);  // upstream fraction
    SampledState a;
    a.rho = f * up.rho + (1 - f) * down.rho;
    a.p = f * up.p + (1 - f) * down.p;
    a.vx = f * up.vx + (1 - f) * down.vx;
    a.W = f * up.W + (1 - f) * down.W;
    // N = W rho is averaged as such, not formed from the averages.
    a.W = (f * up.N() + (1 - f) * down.N()) / a.rho;
    return a;
  }
  std::vector<double> discontinuities(double t) const override {
    return {x_wall_ - ws_.shock_speed() * t};
  }

 private:
  static exact::WallShock make(const solver::Scene& s) {
    const solver::InitialState& in = s.initial;
    const double n1 = in.N / in.lorentz;
    if (in.P == 0.0 && s.eos == "ideal") {
      return exact::WallShock::cold(s.gamma, n1, in.lorentz, s.line.max);
    }
    return exact::WallShock::from_riemann(
        eos_of(s), exact::FlowState::with_lorentz_factor(n1, in.P, in.lorentz, +1), s.line.max);
  }
  exact::WallShock ws_;
  double x_wall_;
};

class SimpleWaveReference final : public Reference {
 public:
  explicit SimpleWaveReference(const solver::Scene& s) : wave_(make(s)) {}
  std::string name() const override { return "simple wave (characteristics)"; }
  SampledState at(double x, double t) const override { return wave_.at(x, t); }
  SampledState average(double x_l, double x_r, double t) const override {
    return wave_.cell_average(x_l, x_r, t);
  }

 private:
  static exact::SimpleWave make(const solver::Scene& s) {
    const solver::InitialState& in = s.initial;
    if (in.type == "pulse") {
      return exact::SimpleWave::isentropic_pulse(s.gamma, {in.rho_ref, in.K, in.alpha, in.L});
    }
    return exact::SimpleWave::periodic_velocity_bump(s.gamma, in.rho_ref, in.p_ref, in.v_max,
                                                     s.line.min, s.line.max);
  }
  exact::SimpleWave wave_;
};

}  // namespace

std::unique_ptr<Reference> make_periodic_riemann_reference(const solver::Scene& scene) {
  return std::make_unique<PeriodicRiemannReference>(scene);
}

std::unique_ptr<Reference> make_exact_reference(const solver::Scene& scene) {
  const std::string& ref = scene.reference;
  const std::string& type = scene.initial.type;
  if (!scene.metric.flat()) return make_metric_reference(scene);
  const auto mismatch = [&] {
    return solver::InputError(scene.file.string() + ": key 'verify.reference' = '" + ref +
                              "' does not fit initial.type = '" + type + "'");
  };
  if (ref == "riemann") {
    if (type != "riemann") throw mismatch();
    if (scene.initial.left.perturbation_amplitude != 0.0 ||
        scene.initial.right.perturbation_amplitude != 0.0) {
      throw solver::InputError(scene.file.string() +
                               ": a perturbed Riemann problem has no exact solution; use "
                               "verify.reference = 'self'");
    }
    if (scene.dimension > 1 && !scene.initial.waves.empty()) {
      return std::make_unique<PeriodicRiemannReference>(scene);
    }
    return std::make_unique<RiemannReference>(scene);
  }
  if (ref == "advection") {
    if (type != "sine" && type != "square") throw mismatch();
    return std::make_unique<AdvectionReference>(scene);
  }
  if (ref == "wall_shock") {
    if (type != "wall_inflow") throw mismatch();
    return std::make_unique<WallShockReference>(scene);
  }
  if (ref == "simple_wave") {
    if (type != "simple_wave" && type != "pulse") throw mismatch();
    return std::make_unique<SimpleWaveReference>(scene);
  }
  throw solver::InputError(scene.file.string() + ": key 'verify.reference' = '" + ref +
                           "' is not an exact reference (riemann, advection, wall_shock, "
                           "simple_wave); 'self' needs a finest run");
}

SampledRunReference::SampledRunReference(const solver::ParticleTable& finest) {
  std::vector<std::size_t> idx(finest.count);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  const auto d = static_cast<std::size_t>(finest.dimension);
  std::sort(idx.begin(), idx.end(),
            [&](std::size_t a, std::size_t b) { return finest.x[a * d] < finest.x[b * d]; });
  for (std::size_t i : idx) {
    x_.push_back(finest.x[i * d]);
    N_.push_back(finest.N[i]);
    n_.push_back(finest.n[i]);
    v_.push_back(finest.v[i * d]);
    P_.push_back(finest.P[i]);
  }
}

SampledState SampledRunReference::at(double x, double t) const {
  (void)t;
  const auto it = std::lower_bound(x_.begin(), x_.end(), x);
  std::size_t j = static_cast<std::size_t>(it - x_.begin());
  j = std::clamp<std::size_t>(j, 1, x_.size() - 1);
  const double f = std::clamp((x - x_[j - 1]) / (x_[j] - x_[j - 1]), 0.0, 1.0);
  const auto lerp = [&](const std::vector<double>& q) { return q[j - 1] + f * (q[j] - q[j - 1]); };
  SampledState s;
  s.rho = lerp(n_);
  s.p = lerp(P_);
  s.vx = lerp(v_);
  s.W = lerp(N_) / s.rho;
  return s;
}

SampledState SampledRunReference::average(double x_l, double x_r, double t) const {
  // Piecewise-linear data: the trapezoid rule on each sub-interval between data points is exact.
  std::vector<double> cuts{x_l};
  for (auto it = std::upper_bound(x_.begin(), x_.end(), x_l); it != x_.end() && *it < x_r; ++it) {
    cuts.push_back(*it);
  }
  cuts.push_back(x_r);
  double sums[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i];
    const double b = cuts[i + 1];
    const SampledState sa = at(a, t);
    const SampledState sb = at(b, t);
    sums[0] += 0.5 * (b - a) * (sa.rho + sb.rho);
    sums[1] += 0.5 * (b - a) * (sa.p + sb.p);
    sums[2] += 0.5 * (b - a) * (sa.vx + sb.vx);
    sums[3] += 0.5 * (b - a) * (sa.N() + sb.N());
  }
  const double len = x_r - x_l;
  SampledState s;
  s.rho = sums[0] / len;
  s.p = sums[1] / len;
  s.vx = sums[2] / len;
  s.W = sums[3] / sums[0];
  return s;
}

}  // namespace relsph::verification
