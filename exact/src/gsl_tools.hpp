#pragma once
// Thin, exception-safe wrappers around the GSL root finders, quadrature and ODE drivers used
// by the exact solvers. Private to the library.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "relsph/exact/error.hpp"

namespace relsph::exact::detail {

/// Disables GSL's abort-on-error handler once; every call site checks status codes instead.
void install_gsl_error_policy();

using ScalarFunction = std::function<double(double)>;

/// Brent's method on a bracket [lo, hi] with f(lo) f(hi) <= 0; converges to relative
/// tolerance epsrel (absolute epsabs). `what` names the quantity in error messages.
double find_root(const ScalarFunction& f, double lo, double hi, const std::string& what,
                 double epsrel = 4e-16, double epsabs = 0.0, int max_iter = 300);

/// Adaptive Gauss–Kronrod quadrature of f over [a, b] (QAG, 61 points).
double integrate(const ScalarFunction& f, double a, double b, const std::string& what,
                 double epsrel = 1e-13, double epsabs = 0.0);

/// f(x, out) writes `fields` values at x.
using VectorFunction = std::function<void(double x, double* out)>;

/// Integrals of several smooth functions sampled together over [a, b] (out[0..fields)),
/// by Gauss–Legendre rules of 10 and 20 points (GSL's tables), bisecting until the two agree
/// in every field k to epsrel (∫|f_k| + scale[k] (b − a)). scale (may be null: zeros) gives the
/// magnitude at which a field that passes through zero is judged, e.g. 1 (= c) for a velocity.
/// One evaluation of f serves every field: for a Riemann fan, one self-similar solve per node
/// instead of one per node and field. At most 16 fields.
void integrate_smooth_fields(const VectorFunction& f, int fields, double a, double b, double* out,
                             const std::string& what, double epsrel = 1e-12,
                             const double* scale = nullptr);

/// QAGS: like integrate() but robust to integrable endpoint singularities.
double integrate_singular(const ScalarFunction& f, double a, double b, const std::string& what,
                          double epsrel = 1e-12, double epsabs = 0.0);

/// Right-hand side dy/ds = rhs(s, y) of a small ODE system (dimension <= 4).
using OdeRhs = std::function<void(double s, const double* y, double* dyds)>;

/// Integrates y from s0 to s1 in place with the embedded Runge–Kutta Prince–Dormand (8,9)
/// method to relative tolerance epsrel.
void integrate_ode(const OdeRhs& rhs, int dim, double s0, double s1, double* y,
                   const std::string& what, double epsrel = 1e-13);

}  // namespace relsph::exact::detail
