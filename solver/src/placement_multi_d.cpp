// Particle placement in 2-D and 3-D (initial_conditions.hpp): lattices in the box, baryon
// numbers from the profile along the scene's normal, and the Riemann set-up of two equal-nu
// lattices, one per state, with a fixed number of transverse rows.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/point_state.hpp"
#include "relsph/solver/radial_inflow.hpp"

namespace relsph::solver {

namespace {

// Spacing factors of the lattices relative to the spacing a along x (one point per cell of
// volume prod(spacing)): square/cubic 1; hexagonal rows a sqrt(3)/2 apart, every other row
// shifted by a/2; close-packed (hcp) layers a sqrt(2/3) apart, shifted by (a/2, a sqrt(3)/6).
std::array<double, 3> spacing_factors(const std::string& lattice) {
  if (lattice == "hexagonal") return {1.0, std::sqrt(3.0) / 2.0, 1.0};
  if (lattice == "close_packed") return {1.0, std::sqrt(3.0) / 2.0, std::sqrt(2.0 / 3.0)};
  return {1.0, 1.0, 1.0};
}

// The offset along x (and y) of lattice row j (layer l) in units of the row spacings.
template <int D>
Vec<D> row_offset(const std::string& lattice, const std::array<double, 3>& spacing, long j,
                  long l) {
  Vec<D> o = Vec<D>::Zero();
  if (lattice == "hexagonal" || lattice == "close_packed") {
    o[0] = 0.5 * spacing[0] * static_cast<double>(j % 2);
  }
  if constexpr (D == 3) {
    if (lattice == "close_packed" && l % 2 == 1) {
      o[0] += 0.5 * spacing[0];
      o[1] = spacing[1] / 3.0;
    }
  }
  return o;
}

// Rows of a lattice with spacing `s` across [lo, hi]: an integer number, within round-off.
long rows_across(double lo, double hi, double s, const Scene& scene, const std::string& axis,
                 bool exact) {
  const double r = (hi - lo) / s;
  const long n = std::lround(r);
  if (exact && (n < 1 || std::abs(r - static_cast<double>(n)) > 1e-6 * std::max(1.0, r))) {
    std::ostringstream msg;
    msg << scene.origin << ": the " << scene.initial.lattice
        << " lattice does not fit the box along " << axis << ": its extent " << hi - lo << " is "
        << r << " row spacings (" << s
        << "), not a whole number; change the box or initial.particles";
    throw InputError(msg.str());
  }
  return n;
}

// A planar profile evaluated at points: v(s) along the normal, v_t(s) across it (in the x-y
// plane).
template <int D>
PointProfile<D> planar(const InitialProfile& profile, const ProfileLine& line) {
  Vec<D> normal;
  for (int d = 0; d < D; ++d) normal[d] = line.normal[static_cast<std::size_t>(d)];
  Vec<D> tangent;
  for (int d = 0; d < D; ++d) tangent[d] = line.tangent()[static_cast<std::size_t>(d)];
  return [=](const Vec<D>& x) {
    const double s = line.coordinate<D>(x);
    return PointState<D>{profile.lab_density(s), profile.pressure(s), profile.lorentz(s),
                         profile.velocity(s) * normal + profile.tangential(s) * tangent};
  };
}

// The boosted isentropic vortex (multid_gr_tests.md §A3, V1), written here independently of
// exact/. Rest frame: spatial four-velocity u' = (eps/2 pi) e^((1 - r^2)/2) (-y', x'),
// h = h_inf exp(-(eps^2/8 pi^2) e^(1 - r^2)), n = [(h - 1)(Gamma - 1)/(Gamma K)]^(1/(Gamma-1)),
// P = K n^Gamma; boosted with V: x'_par = gamma_b x_par, U^0 = gamma_b (u'^0 + |V| u'_par),
// U_par = gamma_b (u'_par + |V| u'^0). The centre's nearest periodic image is used.
template <int D>
PointProfile<D> vortex(const Scene& scene, const Domain& dom) {
  const InitialState& in = scene.initial;
  const double g = scene.gamma;
  const double k_adiabat = in.K;
  const double eps = in.strength;
  const double h_inf = 1.0 + g / (g - 1.0) * k_adiabat * std::pow(in.rho_ref, g - 1.0);
  Vec<D> boost;
  Vec<D> centre;
  for (int d = 0; d < D; ++d) {
    boost[d] = in.boost[static_cast<std::size_t>(d)];
    centre[d] = in.centre[static_cast<std::size_t>(d)];
  }
  const double speed = boost.norm();
  const double gamma_b = 1.0 / std::sqrt((1.0 - speed) * (1.0 + speed));
  const Vec<D> e = speed > 0.0 ? Vec<D>(boost / speed) : Vec<D>::UnitX();
  const double two_pi = 2.0 * std::numbers::pi;
  return [=](const Vec<D>& x) {
    Vec<D> d = x - centre;
    // The nearest periodic image, in a box periodic along x and y (as exact::BoostedVortex).
    if (dom.axis[0].periodic() && dom.axis[1].periodic()) {
      for (int k = 0; k < 2; ++k) {
        const double len = dom.axis[static_cast<std::size_t>(k)].length();
        d[k] -= len * std::round(d[k] / len);
      }
    }
    const double par = d.dot(e);
    const Vec<D> rest = d + (gamma_b - 1.0) * par * e;  // x'_par = gamma_b x_par
    const double r2 = rest.head(2).squaredNorm();
    const double f = eps / two_pi * std::exp(0.5 * (1.0 - r2));
    Vec<D> u = Vec<D>::Zero();
    u[0] = -f * rest[1];
    u[1] = f * rest[0];
    const double u0 = std::sqrt(1.0 + u.squaredNorm());
    // h - 1 = (h_inf - 1) + h_inf (e^-a - 1), without cancellation for a cold vortex.
    const double a = eps * eps / (2.0 * two_pi * two_pi) * std::exp(1.0 - r2);
    const double h_minus_1 = (h_inf - 1.0) + h_inf * std::expm1(-a);
    const double n = std::pow(h_minus_1 * (g - 1.0) / (g * k_adiabat), 1.0 / (g - 1.0));
    const double u_par = u.dot(e);
    const double big_u0 = gamma_b * (u0 + speed * u_par);
    const Vec<D> big_u = u + ((gamma_b - 1.0) * u_par + gamma_b * speed * u0) * e;
    return PointState<D>{big_u0 * n, k_adiabat * std::pow(n, g), big_u0, big_u / big_u0};
  };
}

// The relativistic Noh problem at t = 0 (multid_gr_tests.md §A4): gas of rest density
// initial.N and pressure initial.P moving towards the origin at speed initial.v.
template <int D>
PointProfile<D> noh(const Scene& scene) {
  const InitialState& in = scene.initial;
  const double w = 1.0 / std::sqrt((1.0 - in.v) * (1.0 + in.v));
  const double n = in.N;
  const double p = in.P;
  const double v = in.v;
  return [=](const Vec<D>& x) {
    const double r = x.norm();
    const Vec<D> dir = r > 0.0 ? Vec<D>(-x / r) : Vec<D>::Zero();
    if (r == 0.0) return PointState<D>{n, p, 1.0, Vec<D>::Zero()};  // at rest on the origin
    return PointState<D>{w * n, p, w, v * dir};
  };
}

// Gauss–Legendre nodes on [-1, 1] (3 points): cell averages of smooth profiles to O(dx^6).
constexpr double kNodes[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kWeights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

template <int D>
double cell_average(const PointProfile<D>& profile, const Vec<D>& centre,
                    const std::array<double, 3>& spacing) {
  double sum = 0.0;
  const int m = D == 2 ? 9 : 27;
  for (int c = 0; c < m; ++c) {
    Vec<D> x = centre;
    double w = 1.0;
    int rest = c;
    for (int d = 0; d < D; ++d) {
      const int k = rest % 3;
      rest /= 3;
      x[d] += 0.5 * spacing[static_cast<std::size_t>(d)] * kNodes[k];
      w *= 0.5 * kWeights[k];
    }
    sum += w * profile(x).N;
  }
  return sum;
}

}  // namespace

Domain domain_at_resolution(const Scene& scene, long count) {
  Domain dom = scene.domain;
  const InitialState& in = scene.initial;
  if (scene.dimension == 1 || in.rows.empty()) return dom;
  // Riemann lattices with a fixed number of transverse rows: the box across is rows times the
  // first state's row spacing, so it gets thinner as the resolution grows.
  const std::array<double, 3> f = spacing_factors(in.lattice);
  const double a = 1.0 / static_cast<double>(count);
  for (int d = 1; d < scene.dimension; ++d) {
    Axis& ax = dom.axis[static_cast<std::size_t>(d)];
    ax.max = ax.min + static_cast<double>(in.rows[static_cast<std::size_t>(d - 1)]) * a *
                          f[static_cast<std::size_t>(d)];
  }
  return dom;
}

template <int D>
ParticleSet<D> place_particles_multi_d(const Scene& scene, const InitialProfile& profile,
                                       long count) {
  const InitialState& in = scene.initial;
  const Domain dom = domain_at_resolution(scene, count);
  const ProfileLine& line = scene.line;
  const std::array<double, 3> f = spacing_factors(in.lattice);
  const PointProfile<D> state = in.type == "vortex"   ? vortex<D>(scene, dom)
                                : in.type == "noh"    ? noh<D>(scene)
                                : in.type == "michel" ? michel_point_profile<D>(scene)
                                                      : planar<D>(profile, line);
  const double a = 1.0 / static_cast<double>(count);  // spacing along x in the first state
  const char* axis_name[3] = {"x", "y", "z"};
  std::vector<Vec<D>> x;
  std::vector<double> nu;
  std::vector<std::array<double, 3>> cell;  // the lattice spacings of each particle (jitter)

  // Fills [x_lo, x_hi] x (transverse box) with a lattice of row spacings `s`, starting at the
  // face `from` (x_lo or x_hi) so that the rows are flush with a diaphragm there.
  const auto fill = [&](double x_lo, double x_hi, const std::array<double, 3>& s, bool from_upper,
                        bool exact_x) {
    std::array<long, 3> n{1, 1, 1};
    n[0] = exact_x ? rows_across(x_lo, x_hi, s[0], scene, "x", true)
                   : static_cast<long>(std::floor((x_hi - x_lo) / s[0] + 1e-9));
    for (int d = 1; d < D; ++d) {
      const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
      n[static_cast<std::size_t>(d)] =
          rows_across(ax.min, ax.max, s[static_cast<std::size_t>(d)], scene, axis_name[d], true);
    }
    if (in.lattice != "cubic") {
      for (int d = 1; d < D; ++d) {
        if (dom.axis[static_cast<std::size_t>(d)].periodic() &&
            n[static_cast<std::size_t>(d)] % 2 != 0) {
          throw InputError(scene.origin + ": the " + in.lattice +
                           " lattice needs an even number of rows along " + axis_name[d] +
                           " to be periodic, got " +
                           std::to_string(n[static_cast<std::size_t>(d)]));
        }
      }
    }
    for (long l = 0; l < (D == 3 ? n[2] : 1); ++l) {
      for (long j = 0; j < n[1]; ++j) {
        const Vec<D> o = row_offset<D>(in.lattice, s, j, l);
        for (long i = 0; i < n[0]; ++i) {
          Vec<D> p;
          const double along = (static_cast<double>(i) + 0.5) * s[0] + o[0];
          p[0] = from_upper ? x_hi - along : x_lo + along;
          p[1] = dom.axis[1].min + (static_cast<double>(j) + 0.5) * s[1] + (D > 1 ? o[1] : 0.0);
          if constexpr (D == 3) p[2] = dom.axis[2].min + (static_cast<double>(l) + 0.5) * s[2];
          x.push_back(p);
          cell.push_back(s);
        }
      }
    }
  };

  if (in.placement == "shells") {
    // The Michel inflow's shells (radial_inflow.hpp); the scene reader allows them in 3-D only.
    if constexpr (D == 3) {
      const ShellLayout layout = michel_shells(scene, count);
      x = michel_on_first_slice(scene, shell_points(layout, in.seed));
      nu.assign(x.size(), layout.nu);
    } else {
      throw InputError(scene.origin + ": key 'initial.placement' = 'shells' is 3-D only");
    }
    cell.assign(x.size(), {0.0, 0.0, 0.0});  // (jitter is refused for shells)
  } else if (in.placement == "uniform") {
    // One lattice over the box; nu = the cell average of N times the cell volume.
    std::array<double, 3> s{a * f[0], a * f[1], a * f[2]};
    fill(dom.axis[0].min, dom.axis[0].max, s, false, true);
    const double volume = D == 2 ? s[0] * s[1] : s[0] * s[1] * s[2];
    for (const Vec<D>& p : x) nu.push_back(volume * cell_average<D>(state, p, s));
  } else if (in.type == "riemann" && in.placement == "equal_nu") {
    if (line.normal[0] != 1.0) {
      throw InputError(scene.origin +
                       ": equal-nu Riemann lattices need the interface normal along x");
    }
    // The first state's lattice at spacing a; the second's with the same baryon number per
    // particle, its transverse rows rounded to fit the box, its spacing along x making up the
    // cell volume nu/N_R.
    const double n_left = in.left.N;
    const double n_right = in.right.N;
    const std::array<double, 3> s_left{a * f[0], a * f[1], a * f[2]};
    const double v_left = D == 2 ? s_left[0] * s_left[1] : s_left[0] * s_left[1] * s_left[2];
    const double nu_all = n_left * v_left;
    const double v_right = nu_all / n_right;
    const double a_ideal = std::pow(v_right / (v_left / std::pow(a, D)), 1.0 / D);
    std::array<double, 3> s_right{0.0, 0.0, 0.0};
    double transverse = 1.0;
    for (int d = 1; d < D; ++d) {
      const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
      long rows =
          std::max(1L, std::lround(ax.length() / (a_ideal * f[static_cast<std::size_t>(d)])));
      if (in.lattice != "cubic" && ax.periodic() && rows % 2 != 0) ++rows;
      s_right[static_cast<std::size_t>(d)] = ax.length() / static_cast<double>(rows);
      transverse *= s_right[static_cast<std::size_t>(d)];
    }
    s_right[0] = v_right / transverse;
    fill(dom.axis[0].min, in.x0, s_left, true, false);
    fill(in.x0, dom.axis[0].max, s_right, false, false);
    nu.assign(x.size(), nu_all);
  } else {
    throw InputError(scene.origin + ": key 'initial.placement' = '" + in.placement + "': in " +
                     std::to_string(D) + "-D, " + in.type +
                     " scenes support placement = 'uniform' (a lattice with nu from the profile)" +
                     (in.type == "riemann" ? " or 'equal_nu' (one lattice per state)" : ""));
  }

  // Particle noise (stress tests): every coordinate moved by up to `jitter` lattice spacings.
  if (in.jitter > 0.0) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(in.seed));
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (std::size_t k = 0; k < x.size(); ++k) {
      for (int d = 0; d < D; ++d)
        x[k][d] += in.jitter * cell[k][static_cast<std::size_t>(d)] * unit(rng);
    }
  }

  const std::size_t n = x.size();
  ParticleSet<D> p;
  p.n_real = n;
  p.resize(n, false, scene.dissipation == "switch");
  const double support = 2.0;  // every kernel of relsph has support 2h
  for (std::size_t k = 0; k < n; ++k) {
    const PointState<D> q = state(x[k]);
    p.x[k] = x[k];
    p.nu[k] = nu[k];
    p.gamma[k] = q.W;
    p.v[k] = q.v;
    p.S[k] = Vec<D>::Zero();
    p.P[k] = q.P;
    p.N[k] = q.N;
    p.h[k] = scene.eta * std::pow(p.nu[k] / p.N[k], 1.0 / D);
    p.id[k] = static_cast<std::int64_t>(k);
    p.source[k] = k;
    bool frozen = false;
    for (int d = 0; d < D; ++d) {
      const Axis& ax = dom.axis[static_cast<std::size_t>(d)];
      const double zone = scene.frozen_supports * support * p.h[k];
      frozen = frozen || (ax.lower == BoundaryKind::Frozen && x[k][d] - ax.min < zone) ||
               (ax.upper == BoundaryKind::Frozen && ax.max - x[k][d] < zone);
    }
    if (dom.zones.active()) frozen = frozen || dom.zones.driven(x[k].norm());
    p.frozen[k] = frozen ? 1 : 0;
    if (!p.K.empty()) p.K[k] = scene.K_initial;
    if (!(p.N[k] > 0.0) || !std::isfinite(p.N[k]) || !(p.P[k] >= 0.0) || !(p.v[k].norm() < 1.0) ||
        !(p.nu[k] > 0.0)) {
      std::ostringstream msg;
      msg << scene.origin << ": unphysical initial state at x = " << x[k].transpose()
          << ": N = " << p.N[k] << ", P = " << p.P[k] << ", |v| = " << p.v[k].norm()
          << ", nu = " << p.nu[k];
      throw InputError(msg.str());
    }
  }
  return p;
}

template ParticleSet<2> place_particles_multi_d<2>(const Scene&, const InitialProfile&, long);
template ParticleSet<3> place_particles_multi_d<3>(const Scene&, const InitialProfile&, long);

}  // namespace relsph::solver
