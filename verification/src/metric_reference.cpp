// Exact references of the scenes on a curved background ([metric] in the scene; exact/ GR
// solutions, multid_gr_tests.md §B3-B4). The sampled state's W is N*/n = sqrt(-g) u^t here, so
// that W rho is the computing-frame density N* that the SPH summation gives, and vx is the
// coordinate velocity dx/dt: the norms then compare the fields the solver writes.
#include <array>
#include <cmath>
#include <memory>

#include "relsph/exact/advection.hpp"
#include "relsph/exact/eos.hpp"
#include "relsph/exact/gauge_wave.hpp"
#include "relsph/exact/periodic_lapse.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {

namespace {

/// Cell averages of a smooth reference by 8-point Gauss–Legendre quadrature, N averaged as N.
SampledState gauss_average(const Reference& ref, double x_l, double x_r, double t) {
  static constexpr std::array<double, 4> nodes{0.1834346424956498, 0.5255324099163290,
                                               0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<double, 4> weights{0.3626837833783620, 0.3137066458778873,
                                                 0.2223810344533745, 0.1012285362903763};
  const double mid = 0.5 * (x_l + x_r);
  const double half = 0.5 * (x_r - x_l);
  double rho = 0.0, p = 0.0, vx = 0.0, N = 0.0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    for (double sign : {-1.0, 1.0}) {
      const SampledState s = ref.at(mid + sign * half * nodes[k], t);
      rho += weights[k] * s.rho;
      p += weights[k] * s.p;
      vx += weights[k] * s.vx;
      N += weights[k] * s.N();
    }
  }
  SampledState out{0.5 * rho, 0.5 * p, 0.5 * vx, 0.0, 1.0};
  out.W = 0.5 * N / out.rho;
  return out;
}

class GaugeWaveReference final : public Reference {
 public:
  explicit GaugeWaveReference(const solver::Scene& s)
      : solution_(exact::GaugeWave(s.metric.amplitude, s.metric.wavelength), flat(s),
                  std::shared_ptr<const exact::Eos>(exact::make_eos(s.eos, s.gamma))),
        type_(s.initial.type) {}
  std::string name() const override {
    return type_ == "riemann" ? "Minkowski periodic Riemann problem in gauge-wave coordinates"
                              : "Minkowski advection in gauge-wave coordinates";
  }
  SampledState at(double x, double t) const override {
    const exact::GaugeWaveState q = solution_.at(t, x);
    return SampledState{q.n, q.P, q.vx(), 0.0, q.N_star() / q.n};
  }
  SampledState average(double x_l, double x_r, double t) const override {
    return gauss_average(*this, x_l, x_r, t);
  }

 private:
  static exact::FlatSolution flat(const solver::Scene& s) {
    const solver::InitialState& in = s.initial;
    if (in.type == "riemann") {
      // Two interfaces per period where the t = 0 slice has T = 0 (scene.cpp): the periodic
      // Riemann solution of the Minkowski chart.
      std::shared_ptr<const Reference> riemann = make_periodic_riemann_reference(s);
      return [riemann](double T, double X) { return riemann->at(X, T); };
    }
    const double w = 1.0 / std::sqrt((1.0 - in.v) * (1.0 + in.v));
    const double to_rest = in.density_frame == "lab" ? 1.0 / w : 1.0;
    auto adv = std::make_shared<exact::Advection>(exact::Advection::sine(
        in.mean * to_rest, in.amplitude * to_rest, in.P, in.v, s.line.min, s.line.max));
    return [adv](double T, double X) { return adv->at(X, T); };
  }
  exact::GaugeWaveSolution solution_;
  std::string type_;
};

class PeriodicLapseReference final : public Reference {
 public:
  explicit PeriodicLapseReference(const solver::Scene& s)
      : flow_(s.gamma, s.initial.K, s.initial.rho_ref, s.initial.ux,
              exact::LapseMetric{s.metric.lapse_amplitude, s.metric.radial_amplitude, 1.0}) {}
  std::string name() const override {
    return flow_.mass_flux() == 0.0 ? "hydrostatic state (h alpha = const)"
                                    : "stationary flow (Bernoulli)";
  }
  SampledState at(double x, double t) const override {
    (void)t;
    const exact::LapseFlowState q = flow_.at(x);
    return SampledState{q.n, q.P, q.vx(), 0.0, q.N_star() / q.n};
  }
  SampledState average(double x_l, double x_r, double t) const override {
    return gauss_average(*this, x_l, x_r, t);
  }

 private:
  exact::PeriodicLapseFlow flow_;
};

}  // namespace

std::unique_ptr<Reference> make_metric_reference(const solver::Scene& scene) {
  const std::string& ref = scene.reference;
  const auto refuse = [&](const std::string& why) {
    return solver::InputError(scene.file.string() + ": key 'verify.reference' = '" + ref +
                              "': " + why);
  };
  if (ref == "gauge_wave") {
    if (scene.metric.type != "gauge_wave" ||
        (scene.initial.type != "sine" && scene.initial.type != "riemann")) {
      throw refuse("needs metric.type = 'gauge_wave' and initial.type = 'sine' or 'riemann'");
    }
    return std::make_unique<GaugeWaveReference>(scene);
  }
  if (ref == "periodic_lapse") {
    if (scene.metric.type != "static_lapse" || scene.initial.type != "stationary") {
      throw refuse("needs metric.type = 'static_lapse' and initial.type = 'stationary'");
    }
    return std::make_unique<PeriodicLapseReference>(scene);
  }
  throw refuse("is not a reference for a curved metric (gauge_wave, periodic_lapse)");
}

}  // namespace relsph::verification
