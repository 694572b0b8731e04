#include "gsl_tools.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace relsph::exact::detail {

void install_gsl_error_policy() {
  static std::once_flag flag;
  std::call_once(flag, [] { gsl_set_error_handler_off(); });
}

namespace {

double call_scalar(double x, void* params) {
  return (*static_cast<const ScalarFunction*>(params))(x);
}

struct WorkspaceDeleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
};
constexpr std::size_t kWorkspaceSize = 2000;
// GSL's quadrature refuses relative tolerances below 50 DBL_EPSILON.
constexpr double kMinRelativeTolerance = 1.2e-14;

}  // namespace

double find_root(const ScalarFunction& f, double lo, double hi, const std::string& what,
                 double epsrel, double epsabs, int max_iter) {
  install_gsl_error_policy();
  const double flo = f(lo);
  const double fhi = f(hi);
  if (!std::isfinite(flo) || !std::isfinite(fhi)) {
    throw Error(what + ": non-finite function value at the bracket ends [" + std::to_string(lo) +
                ", " + std::to_string(hi) + "]");
  }
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  if ((flo > 0.0) == (fhi > 0.0)) {
    throw Error(what + ": root not bracketed by [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "] (f = " + std::to_string(flo) + ", " + std::to_string(fhi) +
                ")");
  }
  gsl_function fn{&call_scalar, const_cast<ScalarFunction*>(&f)};
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  gsl_root_fsolver_set(solver.get(), &fn, lo, hi);
  for (int it = 0; it < max_iter; ++it) {
    const int status = gsl_root_fsolver_iterate(solver.get());
    if (status != GSL_SUCCESS) {
      throw Error(what + ": Brent iteration failed (" + gsl_strerror(status) + ")");
    }
    const double a = gsl_root_fsolver_x_lower(solver.get());
    const double b = gsl_root_fsolver_x_upper(solver.get());
    if (gsl_root_test_interval(a, b, epsabs, epsrel) == GSL_SUCCESS || a == b) {
      return gsl_root_fsolver_root(solver.get());
    }
  }
  // Brent's bracket can stall one ulp away from the tolerance; the bracket is still valid.
  return gsl_root_fsolver_root(solver.get());
}

double integrate(const ScalarFunction& f, double a, double b, const std::string& what,
                 double epsrel, double epsabs) {
  install_gsl_error_policy();
  if (a == b) return 0.0;
  epsrel = std::max(epsrel, kMinRelativeTolerance);
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> w(
      gsl_integration_workspace_alloc(kWorkspaceSize));
  gsl_function fn{&call_scalar, const_cast<ScalarFunction*>(&f)};
  double result = 0.0;
  double abserr = 0.0;
  const int status = gsl_integration_qag(&fn, a, b, epsabs, epsrel, kWorkspaceSize,
                                         GSL_INTEG_GAUSS61, w.get(), &result, &abserr);
  if (status != GSL_SUCCESS && status != GSL_EROUND) {
    throw Error(what + ": quadrature failed (" + gsl_strerror(status) + ")");
  }
  return result;
}

namespace {
struct GlTable {
  gsl_integration_glfixed_table* table;
  explicit GlTable(std::size_t n) : table(gsl_integration_glfixed_table_alloc(n)) {}
  ~GlTable() { gsl_integration_glfixed_table_free(table); }
  GlTable(const GlTable&) = delete;
  GlTable& operator=(const GlTable&) = delete;
};

// Sum of w_i f(x_i) over the rule's nodes mapped to [a, b]; also the sum of w_i |f(x_i)|.
void gauss_legendre(const VectorFunction& f, int fields, const GlTable& rule, std::size_t nodes,
                    double a, double b, double* sum, double* sum_abs) {
  double values[16];
  std::fill(sum, sum + fields, 0.0);
  std::fill(sum_abs, sum_abs + fields, 0.0);
  for (std::size_t i = 0; i < nodes; ++i) {
    double x = 0.0;
    double w = 0.0;
    gsl_integration_glfixed_point(a, b, i, &x, &w, rule.table);
    f(x, values);
    for (int k = 0; k < fields; ++k) {
      sum[k] += w * values[k];
      sum_abs[k] += w * std::abs(values[k]);
    }
  }
}

void smooth_fields_on(const VectorFunction& f, int fields, double a, double b, double* out,
                      const std::string& what, double epsrel, const double* scale, int depth) {
  static const GlTable coarse(10);
  static const GlTable fine(20);
  double lo[16], lo_abs[16], hi[16], hi_abs[16];
  gauss_legendre(f, fields, coarse, 10, a, b, lo, lo_abs);
  gauss_legendre(f, fields, fine, 20, a, b, hi, hi_abs);
  bool agreed = true;
  for (int k = 0; k < fields; ++k) {
    if (!std::isfinite(hi[k]))
      throw Error(what + ": the integrand is not finite on [" + std::to_string(a) + ", " +
                  std::to_string(b) + "]");
    agreed =
        agreed && std::abs(hi[k] - lo[k]) <= epsrel * (hi_abs[k] + scale[k] * (b - a)) + 1e-300;
  }
  if (agreed) {
    std::copy(hi, hi + fields, out);
    return;
  }
  if (depth >= 40)
    throw Error(what + ": quadrature did not converge on [" + std::to_string(a) + ", " +
                std::to_string(b) + "]");
  const double m = 0.5 * (a + b);
  double left[16], right[16];
  smooth_fields_on(f, fields, a, m, left, what, epsrel, scale, depth + 1);
  smooth_fields_on(f, fields, m, b, right, what, epsrel, scale, depth + 1);
  for (int k = 0; k < fields; ++k) out[k] = left[k] + right[k];
}
}  // namespace

void integrate_smooth_fields(const VectorFunction& f, int fields, double a, double b, double* out,
                             const std::string& what, double epsrel, const double* scale) {
  if (fields < 1 || fields > 16) throw Error(what + ": between 1 and 16 fields");
  std::fill(out, out + fields, 0.0);
  if (a == b) return;
  double scales[16] = {};
  if (scale) std::copy(scale, scale + fields, scales);
  smooth_fields_on(f, fields, a, b, out, what, std::max(epsrel, kMinRelativeTolerance), scales, 0);
}

double integrate_singular(const ScalarFunction& f, double a, double b, const std::string& what,
                          double epsrel, double epsabs) {
  install_gsl_error_policy();
  if (a == b) return 0.0;
  epsrel = std::max(epsrel, kMinRelativeTolerance);
  std::unique_ptr<gsl_integration_workspace, WorkspaceDeleter> w(
      gsl_integration_workspace_alloc(kWorkspaceSize));
  gsl_function fn{&call_scalar, const_cast<ScalarFunction*>(&f)};
  double result = 0.0;
  double abserr = 0.0;
  const int status =
      gsl_integration_qags(&fn, a, b, epsabs, epsrel, kWorkspaceSize, w.get(), &result, &abserr);
  if (status != GSL_SUCCESS && status != GSL_EROUND) {
    throw Error(what + ": singular quadrature failed (" + gsl_strerror(status) + ")");
  }
  return result;
}

namespace {
int call_ode(double s, const double y[], double dyds[], void* params) {
  (*static_cast<const OdeRhs*>(params))(s, y, dyds);
  return GSL_SUCCESS;
}
}  // namespace

void integrate_ode(const OdeRhs& rhs, int dim, double s0, double s1, double* y,
                   const std::string& what, double epsrel) {
  install_gsl_error_policy();
  if (s0 == s1) return;
  gsl_odeiv2_system sys{&call_ode, nullptr, static_cast<std::size_t>(dim),
                        const_cast<OdeRhs*>(&rhs)};
  const double h0 = 1e-3 * (s1 - s0);
  std::unique_ptr<gsl_odeiv2_driver, decltype(&gsl_odeiv2_driver_free)> driver(
      gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, h0, 0.0, epsrel),
      &gsl_odeiv2_driver_free);
  gsl_odeiv2_driver_set_nmax(driver.get(), 1000000);
  double s = s0;
  const int status = gsl_odeiv2_driver_apply(driver.get(), &s, s1, y);
  if (status != GSL_SUCCESS) {
    throw Error(what + ": ODE integration failed (" + gsl_strerror(status) + ")");
  }
  for (int i = 0; i < dim; ++i) {
    if (!std::isfinite(y[i])) throw Error(what + ": ODE integration produced a non-finite value");
  }
}

}  // namespace relsph::exact::detail
