// Michel accretion as the solver sets it up (radial_inflow.hpp): the flow and its shells.
#include "relsph/solver/radial_inflow.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <utility>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/scene.hpp"

namespace relsph::solver {

namespace {
constexpr double kLogUMin = -30.0;  // the brackets of the root in ln u = ln |u^r|
constexpr double kLogUMax = 8.0;
constexpr double kTableStep = 1.0e-3;  // of the table in ln r: cubic error ~ step^4
}  // namespace

MichelInflow::MichelInflow(double gamma, double K, double sonic_radius, double mass, double r_min,
                           double r_max)
    : gamma_(gamma), K_(K), r_c_(sonic_radius), mass_(mass) {
  const double m = 1.0 / (gamma - 1.0);
  const double uc2 = mass / (2.0 * sonic_radius);
  const double denominator = 1.0 - (m + 3.0) * uc2;
  if (!(gamma > 1.0 && gamma <= 2.0) || !(K > 0.0) || !(mass > 0.0) || !(denominator > 0.0) ||
      !(r_min > 0.0) || !(sonic_radius > r_min) || !(r_max > sonic_radius)) {
    std::ostringstream msg;
    msg << "Michel inflow: no transonic solution for Gamma = " << gamma << ", K = " << K
        << ", sonic radius " << sonic_radius << ", M = " << mass
        << " (needs 1 < Gamma <= 2, K > 0, M > 0 and a sonic radius above (m + 3) M / 2 = "
        << 0.5 * (m + 3.0) * mass << ", m = 1/(Gamma - 1)), on r in [" << r_min << ", " << r_max
        << "] (which must hold the sonic radius)";
    throw InputError(msg.str());
  }
  const double Tc = m / (m + 1.0) * uc2 / denominator;
  const double nc = std::pow(Tc / K, m);
  const double hc = 1.0 + (m + 1.0) * Tc;
  flux_ = nc * std::sqrt(uc2) * sonic_radius * sonic_radius;
  bernoulli_ = hc * hc * (1.0 - 1.5 * mass / sonic_radius);
  log_r_min_ = std::log(r_min);
  const double span = std::log(r_max) - log_r_min_;
  const auto cells = static_cast<std::size_t>(std::max(16.0, std::ceil(span / kTableStep)));
  dlog_r_ = span / static_cast<double>(cells);
  // Two points beyond each end, so that every interval has a centred four-point stencil.
  log_u_.resize(cells + 5);
  std::vector<double> r_dt_dr(log_u_.size());  // d(fall time)/d ln r = r / v^r at the nodes
  for (std::size_t k = 0; k < log_u_.size(); ++k) {
    const double r = std::exp(log_r_min_ + (static_cast<double>(k) - 2.0) * dlog_r_);
    const Radial q = solve(r);
    log_u_[k] = std::log(-q.ur);
    r_dt_dr[k] = r / q.vr();
  }
  // The fall time on the nodes 1 .. size - 2 (the interpolation's stencils reach no further):
  // each interval integrated over the cubic through its four nodes, then offset to 0 at r_c.
  fall_time_.assign(log_u_.size(), 0.0);
  for (std::size_t k = 1; k + 2 < log_u_.size(); ++k) {
    fall_time_[k + 1] =
        fall_time_[k] +
        dlog_r_ / 24.0 * (13.0 * (r_dt_dr[k] + r_dt_dr[k + 1]) - r_dt_dr[k - 1] - r_dt_dr[k + 2]);
  }
  // The end nodes, outside every stencil, by the trapezoid rule (for completeness).
  const std::size_t last = fall_time_.size() - 1;
  fall_time_[0] = fall_time_[1] - 0.5 * dlog_r_ * (r_dt_dr[0] + r_dt_dr[1]);
  fall_time_[last] = fall_time_[last - 1] + 0.5 * dlog_r_ * (r_dt_dr[last - 1] + r_dt_dr[last]);
  const double at_sonic = interpolate(fall_time_, sonic_radius);
  for (double& t : fall_time_) t -= at_sonic;
}

double MichelInflow::bernoulli_excess(double r, double u) const {
  const double n = flux_ / (u * r * r);
  const double T = K_ * std::pow(n, gamma_ - 1.0);
  const double h = 1.0 + gamma_ / (gamma_ - 1.0) * T;
  return h * h * (1.0 - 2.0 * mass_ / r + u * u) - bernoulli_;
}

MichelInflow::Radial MichelInflow::state(double r, double u) const {
  Radial q;
  q.n = flux_ / (u * r * r);
  q.P = K_ * std::pow(q.n, gamma_);
  q.ur = -u;
  const double b = 2.0 * mass_ / r;
  q.ut = (1.0 + (1.0 + b) * u * u) / (std::sqrt(1.0 - b + u * u) + b * u);
  return q;
}

MichelInflow::Radial MichelInflow::solve(double r) const {
  const auto G = [&](double s) { return bernoulli_excess(r, std::exp(s)); };
  double lo = kLogUMin;
  double hi = kLogUMax;
  const double f = 1.0 - 2.0 * mass_ / r;
  if (std::abs(r - r_c_) <= 1e-13 * r_c_) return state(r, std::sqrt(0.5 * mass_ / r_c_));
  if (f < 0.0) {
    // Inside the horizon G increases with u from u^2 = -f (where G = -B): one root.
    lo = 0.5 * std::log(-f) + 1e-15;
  } else {
    // G falls, then rises with ln u, its minimum where the flow is sonic (G' ∝ v^2 - c_s^2):
    // golden-section search for it, then the root on the branch of this side of r_c.
    double a = lo;
    double b = hi;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - g * (b - a);
    double d = a + g * (b - a);
    double Gc = G(c);
    double Gd = G(d);
    for (int k = 0; k < 200 && b - a > 1e-14; ++k) {
      if (Gc < Gd) {
        b = d;
        d = c;
        Gd = Gc;
        c = b - g * (b - a);
        Gc = G(c);
      } else {
        a = c;
        c = d;
        Gc = Gd;
        d = a + g * (b - a);
        Gd = G(d);
      }
    }
    const double s_min = 0.5 * (a + b);
    // At (or within round-off of) r_c the two roots merge into the minimum.
    if (!(G(s_min) < 0.0)) return state(r, std::exp(s_min));
    if (r > r_c_) {
      hi = s_min;  // subsonic: the small root
    } else {
      lo = s_min;  // supersonic: the large root
    }
  }
  double G_lo = G(lo);
  for (int k = 0; k < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(lo)); ++k) {
    const double mid = 0.5 * (lo + hi);
    const double Gm = G(mid);
    if ((Gm < 0.0) == (G_lo < 0.0)) {
      lo = mid;
      G_lo = Gm;
    } else {
      hi = mid;
    }
  }
  return state(r, std::exp(0.5 * (lo + hi)));
}

MichelInflow::Radial MichelInflow::at(double r) const {
  return state(r, std::exp(interpolate(log_u_, r)));
}

double MichelInflow::fall_time(double r) const { return interpolate(fall_time_, r); }

double MichelInflow::interpolate(const std::vector<double>& table, double r) const {
  const double s = (std::log(r) - log_r_min_) / dlog_r_ + 2.0;  // index on the table
  const double last = static_cast<double>(log_u_.size()) - 3.0;
  if (!(s >= 2.0 - 1e-9 && s <= last + 1e-9)) {
    std::ostringstream msg;
    msg << "Michel inflow: r = " << r << " lies outside the tabulated range ["
        << std::exp(log_r_min_) << ", " << std::exp(log_r_min_ + (last - 2.0) * dlog_r_) << "]";
    throw InputError(msg.str());
  }
  const auto k = static_cast<std::size_t>(std::clamp(std::floor(s), 2.0, last - 1.0));
  const double t = s - static_cast<double>(k);  // in [0, 1] between nodes k and k + 1
  // Cubic Lagrange interpolation through the nodes k - 1 .. k + 2.
  const double w0 = -t * (t - 1.0) * (t - 2.0) / 6.0;
  const double w1 = (t + 1.0) * (t - 1.0) * (t - 2.0) / 2.0;
  const double w2 = -(t + 1.0) * t * (t - 2.0) / 2.0;
  const double w3 = (t + 1.0) * t * (t - 1.0) / 6.0;
  return w0 * table[k - 1] + w1 * table[k] + w2 * table[k + 1] + w3 * table[k + 2];
}

double MichelInflow::accretion_rate() const { return 4.0 * std::numbers::pi * flux_; }

namespace {
// The scene's flow in the hole's rest frame, tabulated from a step's travel inside the absorbing
// radius (particles are removed at the start of the step after they cross it, and near the
// singularity a step covers much of the radius) out to where the shells' particles can start:
// about a moving hole they move outwards by about |v^r| |V| r, less than |V| r_max where
// |v^r| < 1 far out (the bound is r0 / (1 - V.e); michel_on_first_slice stops with an error for
// a particle beyond the table).
std::pair<double, double> table_range(const Scene& scene) {
  const InitialState& in = scene.initial;
  const RadialZones& z = scene.domain.zones;
  return {0.1 * (z.absorb > 0.0 ? std::min(z.absorb, in.r_min) : in.r_min),
          in.r_max * (1.0 + std::sqrt(z.motion.speed2()))};
}

std::shared_ptr<const MichelInflow> rest_flow(const Scene& scene) {
  const auto [inner, outer] = table_range(scene);
  return std::make_shared<const MichelInflow>(
      scene.gamma, scene.initial.K, scene.initial.sonic_radius, scene.metric.mass, inner, outer);
}
}  // namespace

template <int D>
DrivenState<D> michel_state(const Scene& scene) {
  const auto flow = rest_flow(scene);
  const LorentzBoost boost = scene.domain.zones.motion;
  if (boost.identity()) {
    return [flow](double, const Vec<D>& x) {
      const double r = x.norm();
      const MichelInflow::Radial q = flow->at(r);
      return PointState<D>{q.N(), q.P, q.ut, Vec<D>(q.vr() * x / r)};
    };
  }
  return [flow, boost](double t, const Vec<D>& x) {
    std::array<double, 4> e{t, 0.0, 0.0, 0.0};
    for (int d = 0; d < D; ++d) e[static_cast<std::size_t>(d) + 1] = x[d];
    const std::array<double, 4> rest = boost.to_rest(e);
    const double r = std::sqrt(rest[1] * rest[1] + rest[2] * rest[2] + rest[3] * rest[3]);
    const MichelInflow::Radial q = flow->at(r);
    const double radial = q.ur / r;
    const std::array<double, 4> u =
        boost.to_computing<double>({q.ut, radial * rest[1], radial * rest[2], radial * rest[3]});
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = u[static_cast<std::size_t>(d) + 1] / u[0];
    return PointState<D>{u[0] * q.n, q.P, u[0], v};
  };
}

template <int D>
PointProfile<D> michel_point_profile(const Scene& scene) {
  const DrivenState<D> state = michel_state<D>(scene);
  return [state](const Vec<D>& x) { return state(0.0, x); };
}

template DrivenState<2> michel_state<2>(const Scene&);
template DrivenState<3> michel_state<3>(const Scene&);
template PointProfile<2> michel_point_profile<2>(const Scene&);
template PointProfile<3> michel_point_profile<3>(const Scene&);

ShellLayout michel_shells(const Scene& scene, long count) {
  const InitialState& in = scene.initial;
  const auto flow = rest_flow(scene);
  const auto density = [&](double r) { return flow->at(r).N(); };
  // The baryons in [lo, hi]: 3-point Gauss–Legendre on 8 pieces (the profile is smooth).
  const auto baryons = [&](double lo, double hi) {
    constexpr double kNodes[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
    constexpr double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double sum = 0.0;
    const int pieces = 8;
    for (int k = 0; k < pieces; ++k) {
      const double l = lo + (hi - lo) * k / pieces;
      const double u = lo + (hi - lo) * (k + 1) / pieces;
      for (int q = 0; q < 3; ++q) {
        const double r = 0.5 * (l + u) + 0.5 * (u - l) * kNodes[q];
        sum += 0.5 * (u - l) * kWeights[q] * 4.0 * std::numbers::pi * r * r * density(r);
      }
    }
    return sum;
  };
  const double r_c = in.sonic_radius;
  const double a = r_c / static_cast<double>(count);
  ShellLayout layout;
  layout.nu = density(r_c) * a * a * a;
  layout.per_shell = std::lround(4.0 * std::numbers::pi * static_cast<double>(count * count));
  const double dM = static_cast<double>(layout.per_shell) * layout.nu;
  // The radius where the baryons counted from r_c (negative inside it) reach `target`.
  const auto radius_at = [&](double target) {
    double lo = in.r_min;
    double hi = in.r_max;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double enclosed = mid >= r_c ? baryons(r_c, mid) : -baryons(mid, r_c);
      (enclosed < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double below = -baryons(in.r_min, r_c);
  const double above = baryons(r_c, in.r_max);
  // Shell k sits at the middle of its baryons, (k + 1/2) dM from r_c.
  for (auto k = static_cast<long>(std::ceil(below / dM - 0.5));
       (static_cast<double>(k) + 0.5) * dM <= above; ++k)
    layout.radii.push_back(radius_at((static_cast<double>(k) + 0.5) * dM));
  return layout;
}

std::vector<Vec<3>> shell_points(const ShellLayout& layout, long seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double two_pi = 2.0 * std::numbers::pi;
  const long m = layout.per_shell;
  std::vector<Vec<3>> x;
  x.reserve(static_cast<std::size_t>(layout.particles()));
  for (const double radius : layout.radii) {
    // A uniformly random rotation (Shoemake's unit quaternion from three uniforms).
    const double u1 = unit(rng), u2 = unit(rng), u3 = unit(rng);
    const Eigen::Quaterniond q(
        std::sqrt(u1) * std::cos(two_pi * u3), std::sqrt(1.0 - u1) * std::sin(two_pi * u2),
        std::sqrt(1.0 - u1) * std::cos(two_pi * u2), std::sqrt(u1) * std::sin(two_pi * u3));
    const Eigen::Matrix3d turn = q.normalized().toRotationMatrix();
    for (long j = 0; j < m; ++j) {
      const double z = 1.0 - (2.0 * static_cast<double>(j) + 1.0) / static_cast<double>(m);
      const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = golden_angle * static_cast<double>(j);
      x.push_back(radius * (turn * Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z)));
    }
  }
  return x;
}

std::vector<Vec<3>> michel_on_first_slice(const Scene& scene, const std::vector<Vec<3>>& points) {
  const LorentzBoost& boost = scene.domain.zones.motion;
  if (boost.identity()) return points;
  const auto flow = rest_flow(scene);
  const auto [lo_table, hi_table] = table_range(scene);
  std::vector<Vec<3>> out;
  out.reserve(points.size());
  for (const Vec<3>& x0 : points) {
    const double r0 = x0.norm();
    const Vec<3> e = x0 / r0;
    const double ve =
        boost.velocity[0] * e[0] + boost.velocity[1] * e[1] + boost.velocity[2] * e[2];
    const double t0 = flow->fall_time(r0);
    // G(r) = fall_time(r) - fall_time(r0) + (V.e) r falls with r (G' = 1/v^r + V.e < 0), and
    // G(r0) = (V.e) r0: the root lies outwards for V.e > 0, inwards otherwise. Newton's method,
    // kept inside the bracket by bisection.
    const auto G = [&](double r) { return flow->fall_time(r) - t0 + ve * r; };
    double lo = ve > 0.0 ? r0 : lo_table;
    double hi = ve > 0.0 ? hi_table : r0;
    if (ve <= 0.0 && G(lo) < 0.0) continue;  // falls inside the table: long absorbed
    if (ve > 0.0 && G(hi) > 0.0) {
      std::ostringstream msg;
      msg << "Michel inflow about a moving hole: the particle at r = " << r0
          << " would start beyond r = " << hi_table << " on the slice t = 0";
      throw NumericalError(msg.str());
    }
    double r = r0;
    bool converged = false;
    for (int it = 0; it < 100 && !converged; ++it) {
      const double g = G(r);
      if (g == 0.0) {
        converged = true;
        break;
      }
      (g > 0.0 ? lo : hi) = r;
      double next = r - g / (1.0 / flow->at(r).vr() + ve);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      converged = std::abs(next - r) <= 1e-14 * r || hi - lo <= 1e-14 * r;
      r = next;
    }
    if (!converged) {
      std::ostringstream msg;
      msg << "Michel inflow about a moving hole: no start on the slice t = 0 found for the "
             "particle at r = "
          << r0;
      throw NumericalError(msg.str());
    }
    if (r < scene.domain.zones.absorb) continue;
    const std::array<double, 4> event =
        boost.to_computing<double>({-ve * r, r * e[0], r * e[1], r * e[2]});
    const Vec<3> x(event[1], event[2], event[3]);
    for (std::size_t d = 0; d < 3; ++d) {
      const Axis& ax = scene.domain.axis[d];
      if (x[static_cast<int>(d)] < ax.min || x[static_cast<int>(d)] > ax.max) {
        std::ostringstream msg;
        msg << scene.origin << ": a Michel particle starts at "
            << "xyz"[d] << " = " << x[static_cast<int>(d)] << ", outside the box [" << ax.min
            << ", " << ax.max << "] (domain."
            << "xyz"[d] << "min/"
            << "xyz"[d] << "max)";
        throw InputError(msg.str());
      }
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace relsph::solver
