// Genuinely multi-dimensional exact references, evaluated at a particle's position
// (reference.hpp, PointReference): the boosted vortex, the relativistic Noh problem and Michel
// accretion.
#include <Eigen/Core>
#include <array>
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
// the computing-frame N* (sqrt(-g) = 1), and v the coordinate velocity dx/dt, radial. About a
// hole moving with velocity V (metric.type = boosted_kerr_schild) the rest-frame flow is carried
// through the Lorentz matrix L(V) (rest frame to computing frame; L(-V) back): the event
// x' = L(-V) x gives r, n, P there, and u = L(V) u'. (The solver boosts with its own formulas,
// solver/lorentz_boost.hpp; this matrix is written from the textbook form independently.)
class MichelReference final : public PointReference {
 public:
  explicit MichelReference(const solver::Scene& s)
      : michel_(s.gamma, s.initial.sonic_radius, s.initial.K, s.metric.mass),
        moving_(s.metric.type == "boosted_kerr_schild"),
        to_computing_(lorentz(s.metric.velocity, 1.0)),
        to_rest_(lorentz(s.metric.velocity, -1.0)) {}
  std::string name() const override {
    return moving_ ? "Michel accretion about a moving hole (boosted Kerr-Schild coordinates)"
                   : "Michel accretion (Kerr-Schild coordinates)";
  }
  PointSample at(const double* x, int dimension, double t) const override {
    if (!moving_) {
      const double r = radius(x, dimension, t);
      const exact::MichelState q = michel_.at(r);
      PointSample out{q.n, q.P, q.ut_ks, {0.0, 0.0, 0.0}};
      for (int d = 0; d < dimension; ++d)
        out.v[static_cast<std::size_t>(d)] = q.kerr_schild_velocity() * x[d] / r;
      return out;
    }
    const Eigen::Vector4d rest = to_rest_ * event(x, dimension, t);
    const double r = rest.tail<3>().norm();
    const exact::MichelState q = michel_.at(r);
    Eigen::Vector4d u_rest;
    u_rest << q.ut_ks, q.ur * rest.tail<3>() / r;
    const Eigen::Vector4d u = to_computing_ * u_rest;
    PointSample out{q.n, q.P, u[0], {0.0, 0.0, 0.0}};
    for (int d = 0; d < dimension; ++d) out.v[static_cast<std::size_t>(d)] = u[d + 1] / u[0];
    return out;
  }
  bool radial() const override { return true; }
  double radius(const double* x, int dimension, double t) const override {
    if (!moving_) return PointReference::radius(x, dimension, t);
    return (to_rest_ * event(x, dimension, t)).tail<3>().norm();
  }
  double radial_flux(const double* x, int dimension, double t, double N, double n,
                     const double* v) const override {
    if (!moving_) return PointReference::radial_flux(x, dimension, t, N, n, v);
    // The current n u^mu = (N*, N* v) (sqrt(-g) = 1), taken to the rest frame.
    Eigen::Vector4d current(N, 0.0, 0.0, 0.0);
    for (int d = 0; d < dimension; ++d) current[d + 1] = N * v[d];
    const Eigen::Vector4d rest_current = to_rest_ * current;
    const Eigen::Vector3d rest_x = (to_rest_ * event(x, dimension, t)).tail<3>();
    const double r = rest_x.norm();
    (void)n;
    return r * rest_current.tail<3>().dot(rest_x);
  }

 private:
  static Eigen::Vector4d event(const double* x, int dimension, double t) {
    Eigen::Vector4d e(t, 0.0, 0.0, 0.0);
    for (int d = 0; d < dimension; ++d) e[d + 1] = x[d];
    return e;
  }
  // L^0_0 = gamma, L^0_i = L^i_0 = gamma V_i, L^i_j = delta_ij + (gamma - 1) V_i V_j / V^2, for the
  // velocity sign * V.
  static Eigen::Matrix4d lorentz(const std::array<double, 3>& velocity, double sign) {
    const Eigen::Vector3d V = sign * Eigen::Vector3d(velocity[0], velocity[1], velocity[2]);
    const double v2 = V.squaredNorm();
    Eigen::Matrix4d L = Eigen::Matrix4d::Identity();
    if (v2 == 0.0) return L;
    const double gamma = 1.0 / std::sqrt(1.0 - v2);
    L(0, 0) = gamma;
    L.block<1, 3>(0, 1) = gamma * V.transpose();
    L.block<3, 1>(1, 0) = gamma * V;
    L.block<3, 3>(1, 1) += (gamma - 1.0) / v2 * V * V.transpose();
    return L;
  }

  exact::MichelAccretion michel_;
  bool moving_;
  Eigen::Matrix4d to_computing_;
  Eigen::Matrix4d to_rest_;
};

}  // namespace

bool is_point_reference(const std::string& reference) {
  return reference == "vortex" || reference == "noh" || reference == "michel";
}

bool is_radial_reference(const std::string& reference) { return reference == "michel"; }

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
