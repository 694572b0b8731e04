#include "relsph/verification/norms.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "relsph/solver/errors.hpp"

namespace relsph::verification {

namespace {
double field_of(const SampledState& s, const std::string& f) {
  if (f == "N") return s.N();
  if (f == "n") return s.rho;
  if (f == "v") return s.vx;
  if (f == "vt") return s.vt;
  return s.p;
}
}  // namespace

solver::ParticleTable planar_view(const solver::ParticleTable& state,
                                  const solver::ProfileLine& line,
                                  std::vector<double>* transverse) {
  if (state.dimension == 1) return state;
  const auto d = static_cast<std::size_t>(state.dimension);
  solver::ParticleTable t = state;
  t.dimension = 1;
  t.x.resize(state.count);
  t.v.resize(state.count);
  t.S.resize(state.count);
  t.vt.resize(state.count);
  const std::array<double, 3> tangent = line.tangent();
  if (transverse) transverse->resize(state.count);
  for (std::size_t i = 0; i < state.count; ++i) {
    const double* xi = &state.x[i * d];
    double vn = 0.0;
    double vt = 0.0;
    double sn = 0.0;
    double along = 0.0;
    double r2 = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      vn += state.v[i * d + k] * line.normal[k];
      vt += state.v[i * d + k] * tangent[k];
      sn += state.S[i * d + k] * line.normal[k];
      along += (xi[k] - line.corner[k]) * line.normal[k];
    }
    for (std::size_t k = 0; k < d; ++k) {
      const double perp = xi[k] - line.corner[k] - along * line.normal[k];
      r2 += perp * perp;
    }
    t.x[i] = line.coordinate(xi, state.dimension);
    t.v[i] = vn;
    t.vt[i] = vt;
    t.S[i] = sn;
    if (transverse) (*transverse)[i] = std::sqrt(r2);
  }
  return t;
}

ErrorNorms l1_errors(const solver::ParticleTable& state, double time, const Reference& reference,
                     const NormOptions& options) {
  Weights weights;
  weights.volume.resize(state.count);
  for (std::size_t i = 0; i < state.count; ++i) weights.volume[i] = state.nu[i] / state.N[i];
  return l1_errors(state, weights, time, reference, options);
}

ErrorNorms l1_errors(const solver::ParticleTable& state, const Weights& weights, double time,
                     const Reference& reference, const NormOptions& options) {
  const bool cells = !weights.lo.empty();
  const auto d = static_cast<std::size_t>(state.dimension);
  const std::vector<double> jumps = reference.discontinuities(time);
  std::map<std::string, double> err;
  std::map<std::string, double> mag;
  double volume = 0.0;
  ErrorNorms out;
  for (std::size_t i = 0; i < state.count; ++i) {
    if (options.exclude_frozen && state.frozen[i]) continue;
    const double x = state.x[i * d];
    if (x < options.region_min || x > options.region_max) continue;
    const double vol = weights.volume[i];
    const double extent = options.dimension == 1 ? vol : std::pow(vol, 1.0 / options.dimension);
    const double xl = cells ? weights.lo[i] : x - 0.5 * extent;
    const double xr = cells ? weights.hi[i] : x + 0.5 * extent;
    bool average = options.average == "cell";
    if (options.average == "auto") {
      average = std::any_of(jumps.begin(), jumps.end(), [&](double j) { return j > xl && j < xr; });
    }
    const SampledState ref = average ? reference.average(xl, xr, time) : reference.at(x, time);
    if (average) ++out.particles_averaged;
    const double values[4] = {state.N[i], state.n[i], state.v[i * d], state.P[i]};
    for (std::size_t k = 0; k < all_fields().size(); ++k) {
      const std::string& f = all_fields()[k];
      const double q_ref = field_of(ref, f);
      err[f] += vol * std::abs(values[k] - q_ref);
      mag[f] += vol * std::abs(q_ref);
    }
    if (!state.vt.empty()) {  // planar views of 2-D/3-D runs: the velocity across the normal too
      err["vt"] += vol * std::abs(state.vt[i] - ref.vt);
      mag["vt"] += vol * std::abs(ref.vt);
    }
    volume += vol;
    ++out.particles_measured;
  }
  if (out.particles_measured == 0)
    throw solver::InputError("no particles inside the measured region");
  for (const auto& [f, e] : err) {
    out.l1[f] = e / volume;
    out.l1_relative[f] = mag[f] > 0.0 ? e / mag[f] : 0.0;
  }
  return out;
}

namespace {
double point_field(const PointSample& s, const std::string& f) {
  if (f == "N") return s.N();
  if (f == "n") return s.rho;
  return s.p;
}
}  // namespace

ErrorNorms l1_errors_at_points(const solver::ParticleTable& state, double time,
                               const PointReference& reference, const NormOptions& options) {
  const auto d = static_cast<std::size_t>(state.dimension);
  std::map<std::string, double> err;
  std::map<std::string, double> mag;
  double volume = 0.0;
  ErrorNorms out;
  for (std::size_t i = 0; i < state.count; ++i) {
    if (options.exclude_frozen && state.frozen[i]) continue;
    const double r = reference.radius(&state.x[i * d], state.dimension, time);
    if (r < options.region_min || r > options.region_max) continue;
    const double vol = state.nu[i] / state.N[i];
    const PointSample ref = reference.at(&state.x[i * d], state.dimension, time);
    const double values[3] = {state.N[i], state.n[i], state.P[i]};
    const char* names[3] = {"N", "n", "P"};
    for (int k = 0; k < 3; ++k) {
      const double q_ref = point_field(ref, names[k]);
      err[names[k]] += vol * std::abs(values[k] - q_ref);
      mag[names[k]] += vol * std::abs(q_ref);
    }
    double dv2 = 0.0;
    double v2 = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      dv2 += (state.v[i * d + k] - ref.v[k]) * (state.v[i * d + k] - ref.v[k]);
      v2 += ref.v[k] * ref.v[k];
    }
    err["v"] += vol * std::sqrt(dv2);
    mag["v"] += vol * std::sqrt(v2);
    if (reference.radial()) {
      // u^r = r^2 n u^r / (r^2 n) from the radial flux (in the centre's rest frame).
      const double* x = &state.x[i * d];
      const double ur =
          reference.radial_flux(x, state.dimension, time, state.N[i], state.n[i], &state.v[i * d]) /
          (r * r * state.n[i]);
      const double ur_ref =
          reference.radial_flux(x, state.dimension, time, ref.N(), ref.rho, ref.v.data()) /
          (r * r * ref.rho);
      err["ur"] += vol * std::abs(ur - ur_ref);
      mag["ur"] += vol * std::abs(ur_ref);
    }
    volume += vol;
    ++out.particles_measured;
  }
  if (out.particles_measured == 0)
    throw solver::InputError("no particles inside the measured region");
  for (const auto& [f, e] : err) {
    out.l1[f] = e / volume;
    out.l1_relative[f] = mag[f] > 0.0 ? e / mag[f] : 0.0;
  }
  return out;
}

double plateau_deviation_at_points(const solver::ParticleTable& state, double time,
                                   const PointReference& reference, const std::string& field,
                                   double r_min, double r_max) {
  const auto d = static_cast<std::size_t>(state.dimension);
  double sum = 0.0;
  long count = 0;
  for (std::size_t i = 0; i < state.count; ++i) {
    const double r = reference.radius(&state.x[i * d], state.dimension, time);
    if (state.frozen[i] || r < r_min || r > r_max) continue;
    const double value = field == "N" ? state.N[i] : field == "n" ? state.n[i] : state.P[i];
    sum += std::abs(
        value / point_field(reference.at(&state.x[i * d], state.dimension, time), field) - 1.0);
    ++count;
  }
  if (count == 0) throw solver::InputError("plateau check: no particles with |x| in the region");
  return sum / count;
}

double plateau_deviation(const solver::ParticleTable& state, double time,
                         const Reference& reference, const std::string& field, double x_min,
                         double x_max) {
  const auto d = static_cast<std::size_t>(state.dimension);
  const auto k = static_cast<std::size_t>(
      std::find(all_fields().begin(), all_fields().end(), field) - all_fields().begin());
  double sum = 0.0;
  long count = 0;
  for (std::size_t i = 0; i < state.count; ++i) {
    const double x = state.x[i * d];
    if (state.frozen[i] || x < x_min || x > x_max) continue;
    const double values[4] = {state.N[i], state.n[i], state.v[i * d], state.P[i]};
    sum += values[k] / field_of(reference.at(x, time), field) - 1.0;
    ++count;
  }
  if (count == 0)
    throw solver::InputError("plateau check: no particles in [" + std::to_string(x_min) + ", " +
                             std::to_string(x_max) + "]");
  return sum / count;
}

namespace {
double field_value(const solver::ParticleTable& state, std::size_t i, std::size_t k) {
  const auto d = static_cast<std::size_t>(state.dimension);
  const double values[4] = {state.N[i], state.n[i], state.v[i * d], state.P[i]};
  return values[k];
}

// First crossing of `level` in the sequence (x_i, q_i), x increasing; NaN when there is none.
double first_crossing(const std::vector<std::pair<double, double>>& xq, double level) {
  for (std::size_t i = 0; i + 1 < xq.size(); ++i) {
    const double a = xq[i].second - level;
    const double b = xq[i + 1].second - level;
    if (a == 0.0) return xq[i].first;
    if (a * b < 0.0) return xq[i].first + (xq[i + 1].first - xq[i].first) * a / (a - b);
  }
  return std::nan("");
}
}  // namespace

namespace {
// The reference's front in [x_min, x_max]: level halfway between the end values, and the one
// position where the reference crosses it (sampled at 20 000 points). Throws unless there is a
// jump and exactly one crossing.
std::pair<double, double> exact_front(const Reference& reference, double time,
                                      const std::string& field, double x_min, double x_max) {
  std::ostringstream window_text;
  window_text << "[" << x_min << ", " << x_max << "]";
  const std::string window = window_text.str();
  const double q_lo = field_of(reference.at(x_min, time), field);
  const double q_hi = field_of(reference.at(x_max, time), field);
  if (!(std::abs(q_hi - q_lo) > 1e-12 * std::max(std::abs(q_lo), std::abs(q_hi)))) {
    throw solver::InputError("the reference's " + field + " has no jump across " + window);
  }
  const double level = 0.5 * (q_lo + q_hi);
  constexpr int samples = 20000;
  std::vector<std::pair<double, double>> exact;
  exact.reserve(samples);
  int crossings = 0;
  for (int j = 0; j < samples; ++j) {
    const double x = x_min + (x_max - x_min) * (j + 0.5) / samples;
    exact.emplace_back(x, field_of(reference.at(x, time), field));
    if (j > 0 && (exact[j - 1].second - level) * (exact[j].second - level) < 0.0) ++crossings;
  }
  if (crossings != 1) {
    throw solver::InputError("the reference's " + field + " crosses " + std::to_string(level) +
                             " " + std::to_string(crossings) + " times in " + window +
                             " (a front window needs exactly one)");
  }
  return {level, first_crossing(exact, level)};
}
}  // namespace

void check_front_window(const Reference& reference, double time, const std::string& field,
                        double x_min, double x_max) {
  exact_front(reference, time, field, x_min, x_max);
}

FrontPosition front_position(const solver::ParticleTable& state, double time,
                             const Reference& reference, const std::string& field, double x_min,
                             double x_max) {
  const auto d = static_cast<std::size_t>(state.dimension);
  const auto k = static_cast<std::size_t>(
      std::find(all_fields().begin(), all_fields().end(), field) - all_fields().begin());
  FrontPosition out;
  std::tie(out.level, out.exact) = exact_front(reference, time, field, x_min, x_max);
  std::vector<std::pair<double, double>> particles;
  for (std::size_t i = 0; i < state.count; ++i) {
    const double x = state.x[i * d];
    if (!state.frozen[i] && x >= x_min && x <= x_max)
      particles.emplace_back(x, field_value(state, i, k));
  }
  std::sort(particles.begin(), particles.end());
  out.sph = first_crossing(particles, out.level);
  for (std::size_t i = 0; i + 1 < particles.size(); ++i) {
    if ((particles[i].second - out.level) * (particles[i + 1].second - out.level) < 0.0)
      ++out.sph_crossings;
  }
  return out;
}

TimeToError time_to_error(const std::vector<double>& resolution, const std::vector<double>& wall,
                          const std::vector<double>& error, double target) {
  TimeToError out;
  const std::size_t m = error.size();
  if (m < 2) throw solver::InputError("time to error needs at least two runs");
  for (std::size_t k = 0; k < m; ++k) {
    if (!(std::isfinite(error[k]) && error[k] > 0.0 && std::isfinite(wall[k]) && wall[k] > 0.0)) {
      out.note = "a run of the ladder has no finite positive error or wall time";
      return out;
    }
  }
  // Bracketing pair (errors fall along the ladder), else the nearest end pair.
  std::size_t i = m - 2;
  bool found = false;
  for (std::size_t k = 0; k + 1 < m; ++k) {
    if ((error[k] - target) * (error[k + 1] - target) <= 0.0) {
      i = k;
      found = true;
      break;
    }
  }
  if (!found && target > error.front()) i = 0;
  out.extrapolated = !found;
  if (!found && !(error[i + 1] < error[i])) {
    out.note = "the errors do not fall along the ladder's end pair";
    return out;
  }
  // (Equal errors can only bracket a target equal to both: the first run reaches it.)
  const double f = error[i + 1] == error[i]
                       ? 0.0
                       : std::log(target / error[i]) / std::log(error[i + 1] / error[i]);
  const double particles =
      std::exp(std::log(resolution[i]) + f * std::log(resolution[i + 1] / resolution[i]));
  // At most one doubling beyond either end of the ladder (a broken build must not print 1e87).
  constexpr double kSlack = 1.0 + 1e-9;
  if (!found && (particles > 2.0 * resolution.back() * kSlack ||
                 particles < 0.5 * resolution.front() / kSlack)) {
    out.note = "more than one doubling of the resolution beyond the ladder";
    return out;
  }
  out.reached = true;
  out.particles = particles;
  out.wall_seconds = std::exp(std::log(wall[i]) + f * std::log(wall[i + 1] / wall[i]));
  return out;
}

nlohmann::json times_to_error_json(const std::map<std::string, double>& targets,
                                   const std::vector<double>& resolution,
                                   const std::vector<double>& wall,
                                   const std::map<std::string, std::vector<double>>& errors) {
  using nlohmann::json;
  json out = json::object();
  for (const auto& [field, target] : targets) {
    const auto e = errors.find(field);
    const TimeToError t = time_to_error(
        resolution, wall, e == errors.end() ? std::vector<double>{} : e->second, target);
    out[field] = {{"target", target},
                  {"wall_seconds", t.reached ? json(t.wall_seconds) : json(nullptr)},
                  {"particles", t.reached ? json(t.particles) : json(nullptr)},
                  {"extrapolated", t.extrapolated},
                  {"reached", t.reached}};
    if (!t.reached) out[field]["note"] = t.note;
  }
  return out;
}

double fitted_order(const std::vector<double>& resolution, const std::vector<double>& error) {
  const std::size_t m = resolution.size();
  if (m < 2) return 0.0;
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double lx = std::log(resolution[i]);
    const double ly = std::log(error[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  return -slope;
}

std::vector<double> pairwise_orders(const std::vector<double>& resolution,
                                    const std::vector<double>& error) {
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < resolution.size(); ++i) {
    out.push_back(-std::log(error[i + 1] / error[i]) / std::log(resolution[i + 1] / resolution[i]));
  }
  return out;
}

}  // namespace relsph::verification
