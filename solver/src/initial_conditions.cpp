#include "relsph/solver/initial_conditions.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/kernels.hpp"

namespace relsph::solver {

namespace {

// 8-point Gauss–Legendre nodes and weights on [-1, 1].
constexpr double kNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
constexpr double kWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                0.2223810344533745, 0.1012285362903763};

double gauss_legendre(const std::function<double(double)>& f, double a, double b) {
  const double mid = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) sum += kWeights[i] * f(mid + half * kNodes[i]);
  return sum * half;
}

double lorentz_from_velocity(double v) { return 1.0 / std::sqrt((1.0 - v) * (1.0 + v)); }

// Fermi blend of a jump at x0 of width dx (dx = 0: sharp, left value at x < x0).
double blend(double left, double right, double x, double x0, double dx) {
  if (dx == 0.0) return x < x0 ? left : right;
  const double z = (x - x0) / dx;
  if (z > 700.0) return right;
  return (left - right) / (1.0 + std::exp(z)) + right;
}

}  // namespace

BaryonCumulative::BaryonCumulative(const std::function<double(double)>& density, double xmin,
                                   double xmax, const std::vector<double>& breaks, long cells)
    : density_(density) {
  std::vector<double> cuts{xmin};
  for (double b : breaks) {
    if (b > xmin && b < xmax) cuts.push_back(b);
  }
  cuts.push_back(xmax);
  std::sort(cuts.begin(), cuts.end());
  edges_.push_back(xmin);
  cumulative_.push_back(0.0);
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    const double a = cuts[s];
    const double b = cuts[s + 1];
    const long m = std::max(16L, static_cast<long>(std::ceil(cells * (b - a) / (xmax - xmin))));
    for (long j = 0; j < m; ++j) {
      const double lo = a + (b - a) * j / m;
      const double hi = j + 1 == m ? b : a + (b - a) * (j + 1) / m;
      cumulative_.push_back(cumulative_.back() + gauss_legendre(density_, lo, hi));
      edges_.push_back(hi);
    }
  }
}

double BaryonCumulative::integral(double a, double b) const {
  // Split at table edges so that every piece is smooth.
  double sum = 0.0;
  auto it = std::upper_bound(edges_.begin(), edges_.end(), a);
  double lo = a;
  while (lo < b) {
    const double hi = (it == edges_.end()) ? b : std::min(b, *it);
    if (hi > lo) sum += gauss_legendre(density_, lo, hi);
    lo = hi;
    if (it != edges_.end()) ++it;
  }
  return sum;
}

double BaryonCumulative::invert(double target) const {
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
  std::size_t j = static_cast<std::size_t>(std::max<long>(0, (it - cumulative_.begin()) - 1));
  j = std::min(j, edges_.size() - 2);
  double lo = edges_[j];
  double hi = edges_[j + 1];
  const double base = cumulative_[j];
  double x = lo + (hi - lo) * (target - base) / (cumulative_[j + 1] - base);
  for (int iter = 0; iter < 60; ++iter) {
    const double f = base + gauss_legendre(density_, edges_[j], x) - target;
    if (f > 0.0) {
      hi = x;
    } else {
      lo = x;
    }
    double next = x - f / density_(x);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x))) return next;
    x = next;
  }
  return x;
}

namespace {
InitialProfile make_flat_profile(const Scene& scene, long count);
}  // namespace

InitialProfile make_profile(const Scene& scene, long count) {
  // Set-ups given at points of the box (placement_multi_d.cpp) have no planar profile.
  if (scene.metric.flat() || scene.initial.type == "michel") return make_flat_profile(scene, count);
  return make_metric_profile(scene, make_flat_profile(scene, count));
}

namespace {
InitialProfile make_flat_profile(const Scene& scene, long count) {
  const InitialState& in = scene.initial;
  const double resolution = static_cast<double>(count > 0 ? count : in.particles);
  const double gamma_eos = scene.gamma;
  // The profile lives on the scene's line (in 1-D the x axis; scene.hpp, ProfileLine).
  const double xmin = scene.line.min;
  const double len = scene.line.length();
  InitialProfile p;
  if (in.type == "riemann") {
    const SideState l = in.left;
    const SideState r = in.right;
    const double x0 = in.x0;
    const double dx = in.smoothing * len / resolution;
    const auto side_density = [](const SideState& s, double x) {
      if (s.perturbation_amplitude == 0.0) return s.N;
      return s.N + s.perturbation_amplitude * std::sin(s.perturbation_wavenumber * x);
    };
    if (scene.dimension > 1 && scene.line.periodic && !in.waves.empty()) {
      // The Riemann problem made periodic (scene.cpp, profile_line): left state on [0, x0),
      // right state on [x0, period), so a second interface (right | left) sits at s = 0 = period.
      // Sharp, this is the 1-D blend below on [0, period). Smoothed, the left state's indicator
      // chi(s) = F((s - x0)/w) - F(s/w) (F the Fermi function, 1 on the left) is summed over the
      // images j = -1, 0, 1 of both interfaces, which makes it periodic up to e^(-period/w).
      // The width w is in lattice spacings along x (1/particles, placement_multi_d.cpp).
      const double period = len;
      const double w = in.smoothing / resolution;
      const auto fermi = [w](double z) {
        const double q = z / w;
        if (q > 700.0) return 0.0;
        return 1.0 / (1.0 + std::exp(q));
      };
      const auto left_weight = [=](double x) {
        const double s_line = x - xmin;  // in [0, period)
        if (w == 0.0) return s_line < x0 - xmin ? 1.0 : 0.0;
        double chi = 0.0;
        for (int j = -1; j <= 1; ++j) {
          const double shift = static_cast<double>(j) * period;
          chi += fermi(s_line - (x0 - xmin) - shift) - fermi(s_line - shift);
        }
        return chi;
      };
      const auto mix = [=](double a, double b, double x) {
        const double c = left_weight(x);
        return c == 1.0 ? a : c == 0.0 ? b : b + (a - b) * c;
      };
      p.lab_density = [=](double x) { return mix(side_density(l, x), side_density(r, x), x); };
      p.pressure = [=](double x) { return mix(l.P, r.P, x); };
      p.velocity = [=](double x) { return mix(l.v, r.v, x); };
      p.tangential = [=](double x) { return mix(l.vt, r.vt, x); };
      p.lorentz = [=](double x) {
        const double v = mix(l.v, r.v, x);
        const double vt = mix(l.vt, r.vt, x);
        return 1.0 / std::sqrt((1.0 - v) * (1.0 + v) - vt * vt);
      };
      if (w == 0.0) p.breaks = {x0};
      return p;
    }
    p.lab_density = [=](double x) {
      return blend(side_density(l, x), side_density(r, x), x, x0, dx);
    };
    p.pressure = [=](double x) { return blend(l.P, r.P, x, x0, dx); };
    p.velocity = [=](double x) { return blend(l.v, r.v, x, x0, dx); };
    p.tangential = [=](double x) { return blend(l.vt, r.vt, x, x0, dx); };
    p.lorentz = [=](double x) {
      const double v = blend(l.v, r.v, x, x0, dx);
      const double vt = blend(l.vt, r.vt, x, x0, dx);
      if (vt == 0.0) return lorentz_from_velocity(v);
      return 1.0 / std::sqrt((1.0 - v) * (1.0 + v) - vt * vt);
    };
    if (dx == 0.0) p.breaks = {x0};
  } else if (in.type == "sine" || in.type == "square") {
    const double v = in.v;
    const double w = lorentz_from_velocity(v);
    const double frame = in.density_frame == "rest" ? w : 1.0;  // N = W n for a rest-frame profile
    if (in.type == "sine") {
      const double mean = in.mean;
      const double amp = in.amplitude;
      p.lab_density = [=](double x) {
        return frame * (mean + amp * std::sin(2.0 * std::numbers::pi * (x - xmin) / len));
      };
    } else {
      const double inside = in.inside;
      const double outside = in.outside;
      const double lo = in.x_lo;
      const double hi = in.x_hi;
      p.lab_density = [=](double x) { return frame * ((x >= lo && x < hi) ? inside : outside); };
      p.breaks = {lo, hi};
    }
    const double pressure = in.P;
    p.pressure = [=](double) { return pressure; };
    p.velocity = [=](double) { return v; };
    p.lorentz = [=](double) { return w; };
  } else if (in.type == "wall_inflow") {
    const double w = in.lorentz;
    const double v = std::sqrt((w - 1.0) * (w + 1.0)) / w;
    const double n_lab = in.N;
    const double pressure = in.P;
    p.lab_density = [=](double) { return n_lab; };
    p.pressure = [=](double) { return pressure; };
    p.velocity = [=](double) { return v; };
    p.lorentz = [=](double) { return w; };
  } else if (in.type == "simple_wave" || in.type == "pulse") {
    // Isentrope p = K n^Gamma; invariant I(c) = (2/s) artanh(c/s), s = sqrt(Gamma - 1);
    // p/n as a function of c: c^2 (Gamma-1) / (Gamma (Gamma - 1 - c^2)).
    const double g = gamma_eos;
    const double s = std::sqrt(g - 1.0);
    const double k_adiabat = in.type == "pulse" ? in.K : in.p_ref / std::pow(in.rho_ref, g);
    const auto invariant_of_density = [=](double n) {
      const double theta = k_adiabat * std::pow(n, g - 1.0);
      const double cs = std::sqrt(g * theta / (1.0 + g / (g - 1.0) * theta));
      return 2.0 / s * std::atanh(cs / s);
    };
    const double j_minus = -invariant_of_density(in.rho_ref);  // reference gas at rest
    struct Local {
      double n, v;
    };
    std::function<Local(double)> local;
    if (in.type == "simple_wave") {
      const double v_max = in.v_max;
      local = [=](double x) {
        const double sn = std::sin(std::numbers::pi * (x - xmin) / len);
        const double v = v_max * sn * sn;
        const double cs = s * std::tanh(0.5 * s * (std::atanh(v) - j_minus));
        const double theta = cs * cs * (g - 1.0) / (g * (g - 1.0 - cs * cs));
        return Local{std::pow(theta / k_adiabat, 1.0 / (g - 1.0)), v};
      };
    } else {
      const double rho_ref = in.rho_ref;
      const double alpha = in.alpha;
      const double width = in.L;
      local = [=](double x) {
        const double q = x / width;
        const double f = std::abs(q) < 1.0 ? std::pow(q * q - 1.0, 4) : 0.0;
        const double n = rho_ref * (1.0 + alpha * f);
        return Local{n, std::tanh(j_minus + invariant_of_density(n))};
      };
    }
    p.lab_density = [=](double x) {
      const Local l = local(x);
      return l.n * lorentz_from_velocity(l.v);
    };
    p.pressure = [=](double x) { return k_adiabat * std::pow(local(x).n, g); };
    p.velocity = [=](double x) { return local(x).v; };
    p.lorentz = [=](double x) { return lorentz_from_velocity(local(x).v); };
  } else if (in.type == "vortex" || in.type == "noh" || in.type == "michel") {
    // Not planar: placement_multi_d.cpp evaluates these set-ups at points.
  } else if (in.type == "stationary") {
    // Only in a curved metric: metric_profiles.cpp.
  } else {
    throw InputError(scene.file.string() + ": unsupported initial.type '" + in.type + "'");
  }
  return p;
}
}  // namespace

ParticleSet<1> place_particles_1d(const Scene& scene, const InitialProfile& profile, long count) {
  const double xmin = scene.domain.x().min;
  const double xmax = scene.domain.x().max;
  const auto n = static_cast<std::size_t>(count);
  ParticleSet<1> p;
  p.x.resize(n);
  p.nu.resize(n);
  const BaryonCumulative cumulative(profile.lab_density, xmin, xmax, profile.breaks, 8 * count);
  if (scene.initial.placement == "equal_nu") {
    const double nu = cumulative.total() / count;
    for (std::size_t a = 0; a < n; ++a) {
      p.x[a][0] = cumulative.invert((static_cast<double>(a) + 0.5) * nu);
      p.nu[a] = nu;
    }
  } else if (scene.initial.placement == "uniform") {
    const double dx = (xmax - xmin) / count;
    for (std::size_t a = 0; a < n; ++a) {
      const double lo = xmin + static_cast<double>(a) * dx;
      p.x[a][0] = lo + 0.5 * dx;
      p.nu[a] = cumulative.integral(lo, lo + dx);
    }
  } else {
    // Graded: particles equally spaced in m = ∫ N^(1 - alpha) dx, so that nu ∝ N^alpha and the
    // spacing ∝ N^(alpha - 1); alpha = 0 is equal nu, alpha = 1 uniform spacing.
    const double alpha = scene.initial.nu_exponent;
    const auto weight_fn = [&](double x) { return std::pow(profile.lab_density(x), 1.0 - alpha); };
    const BaryonCumulative weight(weight_fn, xmin, xmax, profile.breaks, 8 * count);
    const double dm = weight.total() / count;
    double edge = xmin;
    for (std::size_t a = 0; a < n; ++a) {
      const double next = a + 1 == n ? xmax : weight.invert((static_cast<double>(a) + 1.0) * dm);
      p.x[a][0] = weight.invert((static_cast<double>(a) + 0.5) * dm);
      p.nu[a] = cumulative.integral(edge, next);
      edge = next;
    }
  }
  // Particle noise (stress tests): each particle moved by up to `jitter` times the distance to
  // its neighbours, with a fixed seed; nu stays, so the density follows the new positions.
  if (scene.initial.jitter > 0.0) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(scene.initial.seed));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> moved(n);
    for (std::size_t a = 0; a < n; ++a) {
      const double left = a > 0 ? p.x[a][0] - p.x[a - 1][0] : p.x[a + 1][0] - p.x[a][0];
      const double right = a + 1 < n ? p.x[a + 1][0] - p.x[a][0] : left;
      moved[a] = p.x[a][0] + scene.initial.jitter * std::min(left, right) * unit(rng);
    }
    for (std::size_t a = 0; a < n; ++a) p.x[a][0] = moved[a];
  }
  p.n_real = n;
  p.resize(n, false, scene.dissipation == "switch");
  const double support = 2.0;  // every kernel of relsph has support 2h
  for (std::size_t a = 0; a < n; ++a) {
    const double x = p.x[a][0];
    const double w = profile.lorentz(x);
    p.gamma[a] = w;
    p.v[a][0] = profile.velocity(x);
    p.P[a] = profile.pressure(x);
    p.S[a][0] = 0.0;
    p.N[a] = profile.lab_density(x);
    p.h[a] = scene.eta * p.nu[a] / p.N[a];
    p.id[a] = static_cast<std::int64_t>(a);
    p.source[a] = a;
    const bool left_frozen = scene.domain.x().lower == BoundaryKind::Frozen &&
                             x - xmin < scene.frozen_supports * support * p.h[a];
    const bool right_frozen = scene.domain.x().upper == BoundaryKind::Frozen &&
                              xmax - x < scene.frozen_supports * support * p.h[a];
    p.frozen[a] = (left_frozen || right_frozen) ? 1 : 0;
    if (!p.K.empty()) p.K[a] = scene.K_initial;
    if (!(p.N[a] > 0.0) || !std::isfinite(p.N[a]) || !(p.P[a] >= 0.0) ||
        !(std::abs(p.v[a][0]) < 1.0)) {
      std::ostringstream msg;
      msg << scene.file.string() << ": unphysical initial state at x = " << x << ": N = " << p.N[a]
          << ", P = " << p.P[a] << ", v = " << p.v[a][0];
      throw InputError(msg.str());
    }
  }
  return p;
}

template <int D>
ParticleSet<D> place_particles(const Scene& scene, const InitialProfile& profile, long count) {
  if (count < 2) {
    std::ostringstream msg;
    msg << "particle number must be >= 2, got " << count;
    throw InputError(msg.str());
  }
  check_memory(scene, count);
  if constexpr (D == 1) {
    return place_particles_1d(scene, profile, count);
  } else {
    return place_particles_multi_d<D>(scene, profile, count);
  }
}

template ParticleSet<1> place_particles<1>(const Scene&, const InitialProfile&, long);
template ParticleSet<2> place_particles<2>(const Scene&, const InitialProfile&, long);
template ParticleSet<3> place_particles<3>(const Scene&, const InitialProfile&, long);

}  // namespace relsph::solver
