// Test-particle scenes (initial.type = test_particle): the reference is the particle's exact
// trajectory, and the error measure its position error |x - x_exact| at the final time, in units
// of M (field "x"), and the Boyer–Lindquist radius error (field "r").
#include <cmath>
#include <memory>

#include "relsph/exact/geodesic.hpp"
#include "relsph/exact/kerr_schild.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/norms.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {

namespace {

class GeodesicReference final : public TrajectoryReference {
 public:
  explicit GeodesicReference(const solver::Scene& s)
      : metric_(s.metric.mass, s.metric.spin),
        geodesic_(metric_, vec(s.initial.position), vec(s.initial.velocity)) {}
  std::string name() const override {
    return "geodesic (GSL rk8pd at 1e-13, Kerr–Schild coordinates)";
  }
  std::array<double, 3> position(double t) const override { return geodesic_.at(t).x; }
  double radius(const std::array<double, 3>& x) const override { return metric_.radius(x); }

 private:
  static exact::Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
  exact::KerrSchild metric_;
  exact::Geodesic geodesic_;
};

}  // namespace

bool is_trajectory_reference(const std::string& reference) { return reference == "geodesic"; }

std::unique_ptr<TrajectoryReference> make_trajectory_reference(const solver::Scene& scene) {
  if (scene.reference == "geodesic") {
    if (scene.initial.type != "test_particle" || scene.metric.type != "kerr_schild") {
      throw solver::InputError(
          scene.file.string() +
          ": key 'verify.reference' = 'geodesic' needs initial.type = 'test_particle' and "
          "metric.type = 'kerr_schild'");
    }
    return std::make_unique<GeodesicReference>(scene);
  }
  throw solver::InputError(scene.file.string() + ": key 'verify.reference' = '" + scene.reference +
                           "' is not a trajectory reference (geodesic)");
}

ErrorNorms trajectory_errors(const solver::ParticleTable& state, double time,
                             const TrajectoryReference& reference) {
  ErrorNorms e;
  const auto d = static_cast<std::size_t>(state.dimension);
  const std::array<double, 3> exact = reference.position(time);
  double sum_x = 0.0, sum_r = 0.0;
  for (std::size_t i = 0; i < state.count; ++i) {
    std::array<double, 3> x{0.0, 0.0, 0.0};
    double dist2 = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      x[k] = state.x[i * d + k];
      dist2 += (x[k] - exact[k]) * (x[k] - exact[k]);
    }
    sum_x += std::sqrt(dist2);
    sum_r += std::abs(reference.radius(x) - reference.radius(exact));
  }
  const double n = static_cast<double>(state.count);
  e.l1["x"] = sum_x / n;
  e.l1["r"] = sum_r / n;
  const double scale = reference.radius(exact);
  e.l1_relative["x"] = e.l1["x"] / scale;
  e.l1_relative["r"] = e.l1["r"] / scale;
  e.particles_measured = static_cast<long>(state.count);
  return e;
}

}  // namespace relsph::verification
