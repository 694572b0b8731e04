// Uses the installed relsph::exact target: the star state of Marti & Mueller's problem 1
// (SPEC.md §5, scene 3; Gamma = 5/3, left (10, 40/3, 0), right (1, 1e-6, 0)) against the
// published digits p* = 1.447945, v* = 0.7140207, and one sample of the profile (in the star
// region between the contact and the shock: the right star density 5.070776).
#include <cmath>
#include <cstdio>
#include <memory>

#include "relsph/exact/sr_riemann.hpp"

int main() {
  namespace ex = relsph::exact;
  const ex::RiemannSolver rs(std::make_shared<ex::IdealGas>(5.0 / 3.0),
                             ex::PrimitiveState{10.0, 40.0 / 3.0, 0.0},
                             ex::PrimitiveState{1.0, 1e-6, 0.0});
  const double p = rs.star().p;
  const double v = rs.star().vx;
  // xi = 0.78 lies between the contact (0.714) and the shock (0.828).
  const double rho = rs.sample(0.78).rho;
  std::printf("pattern %s, p* = %.7f, v* = %.7f, rho(xi = 0.78) = %.6f\n", rs.pattern().c_str(), p,
              v, rho);
  const bool ok = rs.pattern() == "RS" && std::abs(p - 1.447945) < 0.5e-6 * 1.447945 &&
                  std::abs(v - 0.7140207) < 0.5e-7 && std::abs(rho - 5.070776) < 0.5e-6;
  if (!ok) std::printf("FAILED: expected p* = 1.447945, v* = 0.7140207, rho = 5.070776\n");
  return ok ? 0 : 1;
}
