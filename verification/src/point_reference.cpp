// Genuinely multi-dimensional exact references, evaluated at a particle's position
// (reference.hpp, PointReference): the boosted vortex, the relativistic Noh problem and Michel
// accretion.
#include <cmath>
#include <optional>

#include "relsph/exact/michel.hpp"
#include "relsph/exact/noh.hpp"
#include "relsph/exact/vortex.hpp"
#include "relsph/solver/errors.hpp"
#include "relsph/verification/reference.hpp"

namespace relsph::verification {

namespace {

class VortexReference final : public PointReference {
 public:
  explicit VortexReference(const solver::Scene& s) : vortex_(make(s)) {}
  std::string name() const override { return "boosted isentropic vortex"; }
  PointSample at(const double* x, int dimension, double t) const override {
    (void)dimension;
    const exact::VortexState q = vortex_.at(x[0], x[1], t);
    return PointSample{q.n, q.P, q.W, {q.vx, q.vy, 0.0}};
  }

 private:
  static exact::BoostedVortex make(const solver::Scene& s) {
    const solver::InitialState& in = s.initial;
    const solver::Domain& d = s.domain;
    std::optional<exact::BoostedVortex::Box> box;
    if (d.axis[0].periodic() && d.axis[1].periodic()) {
      box = exact::BoostedVortex::Box{d.axis[0].min, d.axis[0].max, d.axis[1].min, d.axis[1].max};
    }
    return exact::BoostedVortex(s.gamma, in.K, in.rho_ref, in.strength, in.boost[0], in.boost[1],
                                in.centre[0], in.centre[1], box);
  }
  exact::BoostedVortex vortex_;
};

class NohReference final : public PointReference {
 public:
  explicit NohReference(const solver::Scene& s)
      : noh_(s.gamma, s.initial.N, s.initial.v,
             s.dimension == 2 ? exact::NohGeometry::Cylindrical : exact::NohGeometry::Spherical,
             s.initial.P) {}
  std::string name() const override { return "relativistic Noh problem"; }
  PointSample at(const double* x, int dimension, double t) const override {
    double r2 = 0.0;
    for (int d = 0; d < dimension; ++d) r2 += x[d] * x[d];
    const double r = std::sqrt(r2);
    const SampledState q = noh_.at_radius(r, t);
    PointSample out{q.rho, q.p, q.W, {0.0, 0.0, 0.0}};
    for (int d = 0; d < dimension; ++d)
      out.v[static_cast<std::size_t>(d)] = r > 0.0 ? q.vx * x[d] / r : 0.0;
    return out;
  }

 private:
  exact::RelativisticNoh noh_;
};

// Michel accretion in Kerr–Schild coordinates (exact/michel.hpp): W = u^t_KS, so that W rho is
// the computing-frame N* (sqrt(-g) = 1), and v the coordinate velocity dx/dt, radial.
class MichelReference final : public PointReference {
 public:
  explicit MichelReference(const solver::Scene& s)
      : michel_(s.gamma, s.initial.sonic_radius, s.initial.K, s.metric.mass) {}
  std::string name() const override { return "Michel accretion (Kerr-Schild coordinates)"; }
  PointSample at(const double* x, int dimension, double t) const override {
    (void)t;
    double r2 = 0.0;
    for (int d = 0; d < dimension; ++d) r2 += x[d] * x[d];
    const double r = std::sqrt(r2);
    const exact::MichelState q = michel_.at(r);
    PointSample out{q.n, q.P, q.ut_ks, {0.0, 0.0, 0.0}};
    for (int d = 0; d < dimension; ++d)
      out.v[static_cast<std::size_t>(d)] = q.kerr_schild_velocity() * x[d] / r;
    return out;
  }

 private:
  exact::MichelAccretion michel_;
};

}  // namespace

bool is_point_reference(const std::string& reference) {
  return reference == "vortex" || reference == "noh" || reference == "michel";
}

std::unique_ptr<PointReference> make_point_reference(const solver::Scene& scene) {
  const std::string& ref = scene.reference;
  if (ref == "vortex" && scene.initial.type == "vortex" && scene.dimension == 2) {
    return std::make_unique<VortexReference>(scene);
  }
  if (ref == "noh" && scene.initial.type == "noh") return std::make_unique<NohReference>(scene);
  if (ref == "michel" && scene.initial.type == "michel")
    return std::make_unique<MichelReference>(scene);
  throw solver::InputError(
      scene.file.string() + ": key 'verify.reference' = '" + ref +
      "' does not fit initial.type = '" + scene.initial.type + "' in " +
      std::to_string(scene.dimension) +
      "-D (vortex: 2-D vortex scenes; noh: noh scenes; michel: michel scenes)");
}

}  // namespace relsph::verification
