// relsph_exact: Python bindings of the exact reference solutions (exact/include/relsph/exact/).
//
// States are tuples (rho, p, vx[, vt]); sampled solutions are dicts of NumPy arrays with the
// shape of the coordinates given (floats for scalar coordinates), with the columns of
// `relsph exact`: rho, p, vx, vt, W, N (N = W rho). Invalid input and numerical failures raise
// relsph_exact.Error, a ValueError carrying the exact library's message (the one the relsph CLI
// prints).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "columns.hpp"
#include "relsph/exact/advection.hpp"
#include "relsph/exact/eos.hpp"
#include "relsph/exact/error.hpp"
#include "relsph/exact/noh.hpp"
#include "relsph/exact/simple_wave.hpp"
#include "relsph/exact/sr_riemann.hpp"
#include "relsph/exact/state.hpp"
#include "relsph/exact/vortex.hpp"
#include "relsph/exact/wall_shock.hpp"

namespace py = pybind11;
namespace ex = relsph::exact;
using namespace pybind11::literals;

namespace {

using relsph_python::Array;
using relsph_python::Columns;
using relsph_python::elementwise;

// ---- conversions -------------------------------------------------------------------------------

/// (rho, p, vx[, vt]) -> PrimitiveState; the values themselves are checked by the library.
ex::PrimitiveState to_state(const py::sequence& s, const std::string& side) {
  const std::size_t n = py::len(s);
  if (n < 3 || n > 4) {
    throw ex::Error(side + " state: expected (rho, p, vx[, vt]), got " + std::to_string(n) +
                    " values");
  }
  return {s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>(),
          n == 4 ? s[3].cast<double>() : 0.0};
}

py::tuple state_tuple(const ex::FlowState& f) { return py::make_tuple(f.rho, f.p, f.vx(), f.vt()); }

std::shared_ptr<const ex::Eos> make_eos(double gamma, const std::string& eos) {
  return std::shared_ptr<const ex::Eos>(ex::make_eos(eos, gamma));
}

void set_sample(Columns& c, std::size_t i, const ex::SampledState& s) {
  c.set(0, i, s.rho);
  c.set(1, i, s.p);
  c.set(2, i, s.vx);
  c.set(3, i, s.vt);
  c.set(4, i, s.W);
  c.set(5, i, s.N());
}

const std::vector<std::string> kSampleColumns = {"rho", "p", "vx", "vt", "W", "N"};

/// {rho, p, vx, vt, W, N} of `f(x_i)` for every coordinate of `x`.
py::dict sample_columns(const Array& x, const std::function<ex::SampledState(double)>& f) {
  Columns c(kSampleColumns, x);
  const double* xs = x.data();
  for (std::size_t i = 0; i < c.size(); ++i) set_sample(c, i, f(xs[i]));
  return c.dict();
}

py::dict sample_dict(const ex::SampledState& s) {
  return py::dict("rho"_a = s.rho, "p"_a = s.p, "vx"_a = s.vx, "vt"_a = s.vt, "W"_a = s.W,
                  "N"_a = s.N());
}

/// One value per coordinate: `f(x_i)`, an array of x's shape (a float for a scalar x).
py::object map_scalar(const Array& x, const std::function<double(double)>& f) {
  if (x.ndim() == 0) return py::float_(f(x.data()[0]));
  Array out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  const double* xs = x.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < x.size(); ++i) o[i] = f(xs[i]);
  return out;
}

/// Cell averages over cells centred on the points x (increasing, at least two): the edges are
/// halfway between neighbouring centres, the outer edges as far out as the inner ones.
py::dict cell_average_columns(const Array& x,
                              const std::function<ex::SampledState(double, double)>& average) {
  if (x.ndim() != 1 || x.size() < 2) {
    throw ex::Error("cell averages need a 1-D array of at least two increasing cell centres");
  }
  const double* xs = x.data();
  const std::size_t n = static_cast<std::size_t>(x.size());
  for (std::size_t i = 1; i < n; ++i) {
    if (!(xs[i] > xs[i - 1])) throw ex::Error("cell averages need increasing cell centres");
  }
  std::vector<double> edges(n + 1);
  for (std::size_t i = 1; i < n; ++i) edges[i] = 0.5 * (xs[i - 1] + xs[i]);
  edges[0] = xs[0] - (edges[1] - xs[0]);
  edges[n] = xs[n - 1] + (xs[n - 1] - edges[n - 1]);
  Columns c(kSampleColumns, x);
  for (std::size_t i = 0; i < n; ++i) set_sample(c, i, average(edges[i], edges[i + 1]));
  return c.dict();
}

// ---- Python callables as initial profiles ------------------------------------------------------

/// Wraps a Python callable for the library: a Python exception inside it (called from GSL
/// callbacks, which exceptions must not cross) is kept and re-raised once the library returns.
struct PyProfile {
  std::shared_ptr<std::optional<py::error_already_set>> error =
      std::make_shared<std::optional<py::error_already_set>>();

  std::function<double(double)> wrap(py::function f) const {
    auto err = error;
    return [f = std::move(f), err](double x) {
      if (err->has_value()) return std::numeric_limits<double>::quiet_NaN();
      py::gil_scoped_acquire gil;
      try {
        return f(x).cast<double>();
      } catch (py::error_already_set& e) {
        err->emplace(std::move(e));
        return std::numeric_limits<double>::quiet_NaN();
      }
    };
  }
  /// Runs `body`; a Python exception raised by the profile meanwhile wins over the library's.
  template <class Body>
  auto call(Body&& body) const -> decltype(body()) {
    try {
      auto result = body();
      rethrow();
      return result;
    } catch (const ex::Error&) {
      rethrow();
      throw;
    }
  }
  void rethrow() const {
    if (error->has_value()) {
      py::error_already_set e = std::move(**error);
      error->reset();
      throw e;
    }
  }
};

/// A solution class together with the Python profile it may call.
template <class T>
struct WithProfile {
  T value;
  PyProfile profile;
};

// ---- the Riemann problem -----------------------------------------------------------------------

py::dict wave_dict(const ex::Wave& w, const char* family) {
  py::dict d("family"_a = family);
  if (w.kind == ex::WaveKind::Shock) {
    d["kind"] = "shock";
    d["speed"] = w.speed;
  } else {
    d["kind"] = "rarefaction";
    d["head"] = w.head;
    d["tail"] = w.tail;
  }
  return d;
}

/// The keys of `relsph exact star` (app/exact_command.cpp).
py::dict star_dict(const ex::RiemannSolver& rs) {
  const ex::StarRegion& s = rs.star();
  py::dict d("pattern"_a = rs.pattern(), "vacuum"_a = rs.vacuum(), "p_star"_a = s.p,
             "v_star"_a = rs.vacuum() ? py::object(py::none()) : py::object(py::float_(s.vx)),
             "rho_left_star"_a = s.rho_left, "rho_right_star"_a = s.rho_right,
             "vt_left_star"_a = s.vt_left, "vt_right_star"_a = s.vt_right,
             "W_left_star"_a = s.W_left, "W_right_star"_a = s.W_right, "eos"_a = rs.eos().name());
  py::list waves;
  waves.append(wave_dict(rs.left_wave(), "left"));
  waves.append(wave_dict(rs.right_wave(), "right"));
  d["waves"] = waves;
  if (rs.vacuum()) {
    d["vacuum_edges"] = py::make_tuple(rs.vacuum_left_edge(), rs.vacuum_right_edge());
  } else {
    d["contact_speed"] = s.vx;
  }
  return d;
}

ex::RiemannSolver make_riemann(const py::sequence& left, const py::sequence& right, double gamma,
                               const std::string& eos) {
  return ex::RiemannSolver(make_eos(gamma, eos), to_state(left, "left"), to_state(right, "right"));
}

/// Profile at time t >= 0 with the discontinuity at x0 (t = 0: the initial states), point
/// values or cell averages; as `relsph exact riemann`.
py::dict riemann_profile(const ex::RiemannSolver& rs, double t, const Array& x, double x0,
                         bool cell_average) {
  if (!(t >= 0.0)) throw ex::Error("riemann profile: time t must be >= 0");
  if (cell_average) {
    return cell_average_columns(x, [&](double xl, double xr) {
      const auto a = rs.cell_average(xl, xr, t, x0);
      return ex::SampledState{a.rho, a.p, a.vx, a.vt, a.W};
    });
  }
  return sample_columns(x, [&](double xi) {
    if (t == 0.0) return ex::SampledState::from_flow(xi < x0 ? rs.left_state() : rs.right_state());
    return rs.sample((xi - x0) / t);
  });
}

ex::NohGeometry noh_geometry(const py::object& g) {
  if (py::isinstance<py::str>(g)) {
    const auto s = g.cast<std::string>();
    if (s == "planar") return ex::NohGeometry::Planar;
    if (s == "cylindrical") return ex::NohGeometry::Cylindrical;
    if (s == "spherical") return ex::NohGeometry::Spherical;
    throw ex::Error(
        "relativistic Noh: geometry must be 'planar', 'cylindrical' or 'spherical' "
        "(or alpha 0, 1, 2), got '" +
        s + "'");
  }
  // An integer alpha; the constructor checks its range.
  return static_cast<ex::NohGeometry>(g.cast<int>());
}

}  // namespace

PYBIND11_MODULE(relsph_exact, m) {
  m.doc() =
      "Exact reference solutions of special-relativistic hydrodynamics (the relsph::exact "
      "library): the Riemann problem with tangential velocities, simple waves, the wall shock, "
      "advection, the boosted isentropic vortex and the relativistic Noh problem. Units c = 1.";
  m.attr("__version__") = RELSPH_VERSION;
  py::register_exception<ex::Error>(m, "Error", PyExc_ValueError);

  // ---- Riemann ---------------------------------------------------------------------------------
  py::class_<ex::RiemannSolver>(m, "RiemannSolver",
                                "Exact SR Riemann solver (Marti & Mueller 1994; Pons, Marti & "
                                "Mueller 2000). States are (rho, p, vx[, vt]).")
      .def(py::init(&make_riemann), "left"_a, "right"_a, "gamma"_a = 5.0 / 3.0, "eos"_a = "ideal",
           "eos: 'ideal' (adiabatic index gamma) or 'taub-mathews'")
      .def_property_readonly("star", &star_dict,
                             "star state and waves: the keys of `relsph exact star`")
      .def_property_readonly("pattern", &ex::RiemannSolver::pattern,
                             "'SS', 'SR', 'RS', 'RR' (left wave, right wave), 'RVR' with vacuum")
      .def_property_readonly("vacuum", &ex::RiemannSolver::vacuum)
      .def_property_readonly(
          "left_wave",
          [](const ex::RiemannSolver& rs) { return wave_dict(rs.left_wave(), "left"); })
      .def_property_readonly(
          "right_wave",
          [](const ex::RiemannSolver& rs) { return wave_dict(rs.right_wave(), "right"); })
      .def_property_readonly(
          "left_state", [](const ex::RiemannSolver& rs) { return state_tuple(rs.left_state()); })
      .def_property_readonly(
          "right_state", [](const ex::RiemannSolver& rs) { return state_tuple(rs.right_state()); })
      .def("discontinuities", &ex::RiemannSolver::discontinuities,
           "similarity coordinates xi of every edge of the solution, increasing")
      .def(
          "sample",
          [](const ex::RiemannSolver& rs, const Array& xi) {
            return sample_columns(xi, [&](double v) { return rs.sample(v); });
          },
          "xi"_a, "the solution at the similarity coordinates xi = (x - x0)/t")
      .def("profile", &riemann_profile, "t"_a, "x"_a, "x0"_a = 0.5, "cell_average"_a = false,
           "the solution at time t at the points x (cell_average: averages over the cells "
           "centred on x, edges halfway between neighbouring points)")
      .def(
          "cell_average",
          [](const ex::RiemannSolver& rs, double xl, double xr, double t, double x0) {
            const auto a = rs.cell_average(xl, xr, t, x0);
            return sample_dict({a.rho, a.p, a.vx, a.vt, a.W});
          },
          "x_l"_a, "x_r"_a, "t"_a, "x0"_a = 0.5,
          "exact averages of rho, p, vx, vt, W and N over [x_l, x_r] (N: the average of W rho)");

  m.def(
      "riemann_star",
      [](const py::sequence& left, const py::sequence& right, double gamma,
         const std::string& eos) { return star_dict(make_riemann(left, right, gamma, eos)); },
      "left"_a, "right"_a, "gamma"_a = 5.0 / 3.0, "eos"_a = "ideal",
      "Star state and waves of the Riemann problem, as `relsph exact star`: p_star, v_star, "
      "rho_left_star, rho_right_star, vt_*_star, W_*_star, pattern, vacuum, waves, eos and "
      "contact_speed (or vacuum_edges).");
  m.def(
      "riemann_profile",
      [](const py::sequence& left, const py::sequence& right, double gamma, double t,
         const Array& x, double x0, bool cell_average, const std::string& eos) {
        return riemann_profile(make_riemann(left, right, gamma, eos), t, x, x0, cell_average);
      },
      "left"_a, "right"_a, "gamma"_a, "t"_a, "x"_a, "x0"_a = 0.5, "cell_average"_a = false,
      "eos"_a = "ideal",
      "The Riemann solution at time t at the points x, as `relsph exact riemann`: a dict of "
      "arrays rho, p, vx, vt, W, N. cell_average: exact averages over the cells centred on x.");

  // ---- simple waves ----------------------------------------------------------------------------
  using SW = WithProfile<ex::SimpleWave>;
  py::class_<SW>(m, "SimpleWave",
                 "Relativistic simple wave with uniform J- = artanh(v) - I(rho, p), traced along "
                 "C+ characteristics until they cross at breaking_time.")
      .def_static(
          "periodic_velocity_bump",
          [](double gamma, double rho_ref, double p_ref, double v_max, double xmin, double xmax) {
            return SW{
                ex::SimpleWave::periodic_velocity_bump(gamma, rho_ref, p_ref, v_max, xmin, xmax),
                {}};
          },
          "gamma"_a, "rho_ref"_a, "p_ref"_a, "v_max"_a, "xmin"_a = 0.0, "xmax"_a = 1.0,
          "v0 = v_max sin^2(pi (x - xmin)/(xmax - xmin)) on [xmin, xmax) (periodic), at rest "
          "with (rho_ref, p_ref) where v = 0 (scene simple_wave)")
      .def_static(
          "isentropic_pulse",
          [](double gamma, double rho_ref, double K, double alpha, double L) {
            return SW{
                ex::SimpleWave::isentropic_pulse(gamma, ex::IsentropicPulse{rho_ref, K, alpha, L}),
                {}};
          },
          "gamma"_a, "rho_ref"_a = 1.0, "K"_a = 100.0, "alpha"_a = 1.0, "L"_a = 0.3,
          "Zhang & MacFadyen (2006): rho0 = rho_ref (1 + alpha ((x/L)^2 - 1)^4) for |x| < L, "
          "p = K rho^gamma")
      .def_static(
          "from_velocity",
          [](py::function v0, double rho_ref, double p_ref, double v_ref, double gamma,
             const std::string& eos, bool periodic, double xmin, double xmax) {
            PyProfile prof;
            auto fn = prof.wrap(std::move(v0));
            return prof.call([&] {
              return SW{ex::SimpleWave::from_velocity(make_eos(gamma, eos), rho_ref, p_ref, v_ref,
                                                      fn, {periodic, xmin, xmax}),
                        prof};
            });
          },
          "v0"_a, "rho_ref"_a, "p_ref"_a, "v_ref"_a = 0.0, "gamma"_a = 4.0 / 3.0, "eos"_a = "ideal",
          "periodic"_a = false, "xmin"_a = 0.0, "xmax"_a = 1.0,
          "velocity profile v0(x); J- is fixed by (rho_ref, p_ref) moving at v_ref")
      .def_static(
          "from_density",
          [](py::function rho0, double rho_ref, double p_ref, double v_ref, double gamma,
             const std::string& eos, bool periodic, double xmin, double xmax) {
            PyProfile prof;
            auto fn = prof.wrap(std::move(rho0));
            return prof.call([&] {
              return SW{ex::SimpleWave::from_density(make_eos(gamma, eos), rho_ref, p_ref, v_ref,
                                                     fn, {periodic, xmin, xmax}),
                        prof};
            });
          },
          "rho0"_a, "rho_ref"_a, "p_ref"_a, "v_ref"_a = 0.0, "gamma"_a = 4.0 / 3.0,
          "eos"_a = "ideal", "periodic"_a = false, "xmin"_a = 0.0, "xmax"_a = 1.0,
          "density profile rho0(x) on the isentrope through (rho_ref, p_ref)")
      .def_property_readonly("j_minus", [](const SW& w) { return w.value.j_minus(); })
      .def_property_readonly("breaking_time", [](const SW& w) { return w.value.breaking_time(); })
      .def(
          "initial",
          [](const SW& w, const Array& x0) {
            return w.profile.call([&] {
              return sample_columns(
                  x0, [&](double x) { return ex::SampledState::from_flow(w.value.initial(x)); });
            });
          },
          "x0"_a, "the initial state at x0")
      .def(
          "characteristic_speed",
          [](const SW& w, const Array& x0) {
            return w.profile.call([&] {
              return map_scalar(x0, [&](double x) { return w.value.characteristic_speed(x); });
            });
          },
          "x0"_a, "lambda+ of the initial state at x0")
      .def(
          "foot_point",
          [](const SW& w, const Array& x, double t) {
            return w.profile.call(
                [&] { return map_scalar(x, [&](double y) { return w.value.foot_point(y, t); }); });
          },
          "x"_a, "t"_a, "the foot x0 of the C+ characteristic through (x, t)")
      .def(
          "at",
          [](const SW& w, const Array& x, double t) {
            return w.profile.call(
                [&] { return sample_columns(x, [&](double y) { return w.value.at(y, t); }); });
          },
          "x"_a, "t"_a, "the exact state at (x, t), t < breaking_time")
      .def(
          "cell_average",
          [](const SW& w, double xl, double xr, double t) {
            return w.profile.call([&] { return sample_dict(w.value.cell_average(xl, xr, t)); });
          },
          "x_l"_a, "x_r"_a, "t"_a)
      .def(
          "profile",
          [](const SW& w, const Array& x, double t, bool cell_average) {
            return w.profile.call([&] {
              if (cell_average) {
                return cell_average_columns(
                    x, [&](double xl, double xr) { return w.value.cell_average(xl, xr, t); });
              }
              return sample_columns(x, [&](double y) { return w.value.at(y, t); });
            });
          },
          "x"_a, "t"_a, "cell_average"_a = false,
          "point values at x, or averages over the cells centred on x");

  // ---- wall shock ------------------------------------------------------------------------------
  py::class_<ex::WallShock>(m, "WallShock",
                            "Gas streaming towards +x into a reflecting wall at x_wall; the "
                            "shock starts there at t = 0 and leaves the gas at rest.")
      .def_static("cold", &ex::WallShock::cold, "gamma"_a, "n1"_a, "W"_a, "x_wall"_a = 1.0,
                  "cold inflow of rest density n1 and Lorentz factor W (ideal gas, closed form)")
      .def_static(
          "from_riemann",
          [](double n1, double p1, double W, double x_wall, double gamma, const std::string& eos) {
            return ex::WallShock::from_riemann(
                make_eos(gamma, eos), ex::FlowState::with_lorentz_factor(n1, p1, W, +1), x_wall);
          },
          "n1"_a, "p1"_a, "W"_a, "x_wall"_a = 1.0, "gamma"_a = 4.0 / 3.0, "eos"_a = "ideal",
          "any inflow (n1, p1, W): the Riemann problem against its mirror image")
      .def_property_readonly("shock_speed", &ex::WallShock::shock_speed)
      .def_property_readonly("n2", &ex::WallShock::n2)
      .def_property_readonly("p2", &ex::WallShock::p2)
      .def_property_readonly("u2", &ex::WallShock::u2)
      .def_property_readonly("lab_compression", &ex::WallShock::lab_compression)
      .def_property_readonly("inflow",
                             [](const ex::WallShock& w) { return state_tuple(w.inflow()); })
      .def(
          "sample",
          [](const ex::WallShock& w, const Array& x, double t) {
            return sample_columns(x, [&](double y) { return w.sample(y, t); });
          },
          "x"_a, "t"_a);

  // ---- advection -------------------------------------------------------------------------------
  using Adv = WithProfile<ex::Advection>;
  py::class_<Adv>(m, "Advection",
                  "rho(x, t) = rho0(x - v t) on a periodic interval, p and v uniform")
      .def(py::init([](py::function rho0, double p, double v, double xmin, double xmax,
                       std::vector<double> jumps) {
             PyProfile prof;
             auto fn = prof.wrap(std::move(rho0));
             return prof.call([&] {
               return Adv{ex::Advection(fn, p, v, xmin, xmax, std::move(jumps)), prof};
             });
           }),
           "rho0"_a, "p"_a, "v"_a, "xmin"_a = 0.0, "xmax"_a = 1.0,
           "jumps"_a = std::vector<double>{},
           "rest-frame density profile rho0(x) on [xmin, xmax); jumps: its discontinuities")
      .def_static(
          "sine",
          [](double rho_mean, double amplitude, double p, double v, double xmin, double xmax) {
            return Adv{ex::Advection::sine(rho_mean, amplitude, p, v, xmin, xmax), {}};
          },
          "rho_mean"_a, "amplitude"_a, "p"_a, "v"_a, "xmin"_a = 0.0, "xmax"_a = 1.0,
          "rho0 = rho_mean + amplitude sin(2 pi (x - xmin)/(xmax - xmin))")
      .def_static(
          "square",
          [](double rho_in, double rho_out, double x_lo, double x_hi, double p, double v,
             double xmin, double xmax) {
            return Adv{ex::Advection::square(rho_in, rho_out, x_lo, x_hi, p, v, xmin, xmax), {}};
          },
          "rho_in"_a, "rho_out"_a, "x_lo"_a, "x_hi"_a, "p"_a, "v"_a, "xmin"_a = 0.0, "xmax"_a = 1.0,
          "rho0 = rho_in on [x_lo, x_hi), rho_out elsewhere")
      .def_property_readonly("velocity", [](const Adv& a) { return a.value.velocity(); })
      .def(
          "at",
          [](const Adv& a, const Array& x, double t) {
            return a.profile.call(
                [&] { return sample_columns(x, [&](double y) { return a.value.at(y, t); }); });
          },
          "x"_a, "t"_a)
      .def(
          "cell_average",
          [](const Adv& a, double xl, double xr, double t) {
            return a.profile.call([&] { return sample_dict(a.value.cell_average(xl, xr, t)); });
          },
          "x_l"_a, "x_r"_a, "t"_a)
      .def(
          "profile",
          [](const Adv& a, const Array& x, double t, bool cell_average) {
            return a.profile.call([&] {
              if (cell_average) {
                return cell_average_columns(
                    x, [&](double xl, double xr) { return a.value.cell_average(xl, xr, t); });
              }
              return sample_columns(x, [&](double y) { return a.value.at(y, t); });
            });
          },
          "x"_a, "t"_a, "cell_average"_a = false);

  // ---- boosted vortex --------------------------------------------------------------------------
  py::class_<ex::BoostedVortex>(m, "BoostedVortex",
                                "Boosted relativistic isentropic vortex in 2-D "
                                "(multid_gr_tests.md A3, V1)")
      .def(py::init([](double gamma, double K, double n_inf, double eps, double Vx, double Vy,
                       double xc, double yc, std::optional<std::vector<double>> box) {
             std::optional<ex::BoostedVortex::Box> b;
             if (box) {
               if (box->size() != 4) {
                 throw ex::Error("vortex: box must be (xmin, xmax, ymin, ymax)");
               }
               b = ex::BoostedVortex::Box{(*box)[0], (*box)[1], (*box)[2], (*box)[3]};
             }
             return ex::BoostedVortex(gamma, K, n_inf, eps, Vx, Vy, xc, yc, b);
           }),
           "gamma"_a, "K"_a, "n_inf"_a, "eps"_a, "Vx"_a = 0.0, "Vy"_a = 0.0, "xc"_a = 0.0,
           "yc"_a = 0.0, "box"_a = py::none(),
           "box: (xmin, xmax, ymin, ymax) of a periodic box (the nearest image of the centre)")
      .def(
          "at",
          [](const ex::BoostedVortex& v, const py::object& x, const py::object& y, double t) {
            const py::sequence xy = py::module_::import("numpy").attr("broadcast_arrays")(
                Array::ensure(x), Array::ensure(y));
            const Array xs = Array::ensure(xy[0]);
            const Array ys = Array::ensure(xy[1]);
            Columns c({"n", "P", "h", "vx", "vy", "W", "N"}, xs);
            for (std::size_t i = 0; i < c.size(); ++i) {
              const ex::VortexState s = v.at(xs.data()[i], ys.data()[i], t);
              c.set_row(i, {s.n, s.P, s.h, s.vx, s.vy, s.W, s.N()});
            }
            return c.dict();
          },
          "x"_a, "y"_a, "t"_a, "n, P, h, vx, vy, W, N at (x, y, t) (x and y broadcast)")
      .def(
          "four_velocity_magnitude",
          [](const ex::BoostedVortex& v, const Array& r) {
            return map_scalar(r, [&](double q) { return v.four_velocity_magnitude(q); });
          },
          "r"_a, "rest frame: |u'| = u(r) r")
      .def(
          "enthalpy",
          [](const ex::BoostedVortex& v, const Array& r) {
            return map_scalar(r, [&](double q) { return v.enthalpy(q); });
          },
          "r"_a, "rest frame: h(r)")
      .def(
          "density",
          [](const ex::BoostedVortex& v, const Array& r) {
            return map_scalar(r, [&](double q) { return v.density(q); });
          },
          "r"_a, "rest frame: n(r)")
      .def_property_readonly("enthalpy_far", &ex::BoostedVortex::enthalpy_far)
      .def_property_readonly("boost_lorentz_factor", &ex::BoostedVortex::boost_lorentz_factor);

  // ---- relativistic Noh ------------------------------------------------------------------------
  py::class_<ex::RelativisticNoh>(m, "RelativisticNoh",
                                  "Relativistic Noh problem (Marti & Mueller, Living Rev. 2003, "
                                  "6.1): cold gas streaming at |v1| towards a plane, axis or "
                                  "centre")
      .def(
          py::init([](double gamma, double rho0, double v1, const py::object& geometry, double p1) {
            return ex::RelativisticNoh(gamma, rho0, v1, noh_geometry(geometry), p1);
          }),
          "gamma"_a, "rho0"_a, "v1"_a, "geometry"_a = "planar", "p1"_a = 0.0,
          "geometry: 'planar', 'cylindrical', 'spherical' (or alpha 0, 1, 2); v1 = |v1|")
      .def_property_readonly("gamma", &ex::RelativisticNoh::gamma)
      .def_property_readonly("alpha", &ex::RelativisticNoh::alpha)
      .def_property_readonly("inflow_speed", &ex::RelativisticNoh::inflow_speed)
      .def_property_readonly("inflow_lorentz_factor", &ex::RelativisticNoh::inflow_lorentz_factor)
      .def_property_readonly("shock_speed", &ex::RelativisticNoh::shock_speed)
      .def_property_readonly("compression_ratio", &ex::RelativisticNoh::compression_ratio)
      .def_property_readonly("post_shock_density", &ex::RelativisticNoh::post_shock_density)
      .def_property_readonly("post_shock_pressure", &ex::RelativisticNoh::post_shock_pressure)
      .def(
          "pre_shock_density",
          [](const ex::RelativisticNoh& n, const Array& r, double t) {
            return map_scalar(r, [&](double q) { return n.pre_shock_density(q, t); });
          },
          "r"_a, "t"_a)
      .def(
          "at_radius",
          [](const ex::RelativisticNoh& n, const Array& r, double t) {
            return sample_columns(r, [&](double q) { return n.at_radius(q, t); });
          },
          "r"_a, "t"_a, "rho, p, vx (radial velocity), vt, W, N at distance r and time t");

  relsph_python::bind_general_relativity(m);
}
