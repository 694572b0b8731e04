// relsph_exact: the general-relativistic references (G = c = 1, lengths and times in units of
// the mass): Michel accretion, radial infall, Kerr geodesics, the flow through a periodic lapse
// and the gauge-wave sine (multid_gr_tests.md §B1-B4).
#include <pybind11/stl.h>

#include <array>
#include <vector>

#include "columns.hpp"
#include "relsph/exact/gauge_wave.hpp"
#include "relsph/exact/geodesic.hpp"
#include "relsph/exact/kerr_schild.hpp"
#include "relsph/exact/michel.hpp"
#include "relsph/exact/periodic_lapse.hpp"
#include "relsph/exact/radial_infall.hpp"

namespace relsph_python {

namespace ex = relsph::exact;
using namespace pybind11::literals;

void bind_general_relativity(py::module_& m) {
  py::class_<ex::MichelAccretion>(
      m, "MichelAccretion",
      "Michel's transonic accretion onto a Schwarzschild hole "
      "(multid_gr_tests.md B2): polytrope P = K n^gamma, sonic radius r_c")
      .def(py::init<double, double, double, double>(), "gamma"_a, "sonic_radius"_a = 8.0,
           "K"_a = 1.0, "mass"_a = 1.0)
      .def_property_readonly("critical_temperature", &ex::MichelAccretion::critical_temperature)
      .def_property_readonly("critical_density", &ex::MichelAccretion::critical_density)
      .def_property_readonly("critical_four_velocity", &ex::MichelAccretion::critical_four_velocity)
      .def_property_readonly("critical_sound_speed_squared",
                             &ex::MichelAccretion::critical_sound_speed_squared)
      .def_property_readonly("bernoulli_constant", &ex::MichelAccretion::bernoulli_constant)
      .def_property_readonly("mass_flux_constant", &ex::MichelAccretion::mass_flux_constant)
      .def_property_readonly(
          "accretion_rate", &ex::MichelAccretion::accretion_rate,
          "Mdot = -4 pi r^2 n u^r, the rest mass crossing any sphere per unit time")
      .def(
          "at",
          [](const ex::MichelAccretion& a, const Array& r) {
            Columns c(
                {"n", "P", "T", "h", "ur", "u_t", "ut", "ut_ks", "cs2", "v2", "drdt", "drdt_ks"},
                r);
            for (std::size_t i = 0; i < c.size(); ++i) {
              const ex::MichelState q = a.at(r.data()[i]);
              c.set_row(i, {q.n, q.P, q.T, q.h, q.ur, q.u_t, q.ut, q.ut_ks, q.cs2, q.v2,
                            q.schwarzschild_velocity(), q.kerr_schild_velocity()});
            }
            return c.dict();
          },
          "r"_a,
          "the transonic branch at radius r: rest density n, P, T = P/n, h, u^r, u_t, the "
          "Schwarzschild and Kerr-Schild u^t, c_s^2, the squared speed v2 and dr/dt in both times")
      .def("bernoulli_residual", &ex::MichelAccretion::bernoulli_residual, "r"_a, "T"_a);

  py::class_<ex::RadialInfall>(
      m, "RadialInfall",
      "A cold particle falling from rest at r0 > 2M into a Schwarzschild "
      "hole (multid_gr_tests.md B1): proper, Schwarzschild and Kerr-Schild time")
      .def(py::init<double, double>(), "r0"_a, "mass"_a = 1.0)
      .def_property_readonly("energy", &ex::RadialInfall::energy)
      .def(
          "proper_time",
          [](const ex::RadialInfall& f, const Array& r) {
            return elementwise(r, [&](double q) { return f.proper_time(q); });
          },
          "r"_a)
      .def(
          "schwarzschild_time",
          [](const ex::RadialInfall& f, const Array& r) {
            return elementwise(r, [&](double q) { return f.schwarzschild_time(q); });
          },
          "r"_a)
      .def(
          "kerr_schild_time",
          [](const ex::RadialInfall& f, const Array& r) {
            return elementwise(r, [&](double q) { return f.kerr_schild_time(q); });
          },
          "r"_a)
      .def(
          "kerr_schild_velocity",
          [](const ex::RadialInfall& f, const Array& r) {
            return elementwise(r, [&](double q) { return f.kerr_schild_velocity(q); });
          },
          "r"_a)
      .def(
          "radius_at_kerr_schild_time",
          [](const ex::RadialInfall& f, const Array& t) {
            return elementwise(t, [&](double q) { return f.radius_at_kerr_schild_time(q); });
          },
          "t"_a)
      .def(
          "radius_at_schwarzschild_time",
          [](const ex::RadialInfall& f, const Array& t) {
            return elementwise(t, [&](double q) { return f.radius_at_schwarzschild_time(q); });
          },
          "t"_a);

  py::class_<ex::Geodesic>(m, "Geodesic",
                           "A timelike geodesic of the Kerr metric in Kerr-Schild Cartesian "
                           "coordinates, integrated by GSL (rk8pd) to a relative tolerance epsrel")
      .def(py::init([](double mass, double spin, std::array<double, 3> x0, std::array<double, 3> v0,
                       double t0, double epsrel) {
             return ex::Geodesic(ex::KerrSchild(mass, spin), {x0[0], x0[1], x0[2]},
                                 {v0[0], v0[1], v0[2]}, t0, epsrel);
           }),
           "mass"_a, "spin"_a, "x0"_a, "v0"_a, "t0"_a = 0.0, "epsrel"_a = 1e-13,
           "x0: the position, v0: the coordinate velocity dx/dt at time t0")
      .def_property_readonly("energy", &ex::Geodesic::energy, "E = -u_t")
      .def_property_readonly("angular_momentum", &ex::Geodesic::angular_momentum, "L = u_phi")
      .def(
          "at",
          [](const ex::Geodesic& g, const Array& t) {
            Columns c({"x", "y", "z", "vx", "vy", "vz", "r", "energy", "angular_momentum"}, t);
            std::vector<double> times(t.data(), t.data() + t.size());
            const std::vector<ex::GeodesicPoint> points = g.trajectory(times);
            for (std::size_t i = 0; i < c.size(); ++i) {
              const ex::GeodesicPoint& q = points[i];
              c.set_row(i, {q.x[0], q.x[1], q.x[2], q.v[0], q.v[1], q.v[2], q.r, q.energy(),
                            q.angular_momentum()});
            }
            return c.dict();
          },
          "t"_a,
          "the particle at coordinate time(s) t: position, velocity, Boyer-Lindquist r, E and L");

  py::class_<ex::PeriodicLapseFlow>(
      m, "PeriodicLapseFlow",
      "Static (u0 = 0, h alpha = const) or stationary flow of a polytrope P = K n^gamma through "
      "ds^2 = -alpha^2 dt^2 + B dx^2, alpha = 1 + alpha_amplitude sin 2 pi x/L, B = 1 + "
      "b_amplitude cos 2 pi x/L, from n(0) = n0 and u^x(0) = u0 (multid_gr_tests.md B3)")
      .def(py::init([](double gamma, double K, double n0, double u0, double alpha_amplitude,
                       double b_amplitude, double period) {
             ex::LapseMetric metric;
             metric.alpha_amplitude = alpha_amplitude;
             metric.b_amplitude = b_amplitude;
             metric.period = period;
             return ex::PeriodicLapseFlow(gamma, K, n0, u0, metric);
           }),
           "gamma"_a = 5.0 / 3.0, "K"_a = 1.0, "n0"_a = 1.0, "u0"_a = 0.0,
           "alpha_amplitude"_a = 0.1, "b_amplitude"_a = 0.2, "period"_a = 1.0)
      .def_property_readonly("mass_flux", &ex::PeriodicLapseFlow::mass_flux,
                             "C1 = alpha sqrt(B) n u^x")
      .def_property_readonly("bernoulli_constant", &ex::PeriodicLapseFlow::bernoulli_constant,
                             "C2 = -h u_t")
      .def_property_readonly(
          "branch",
          [](const ex::PeriodicLapseFlow& f) {
            switch (f.branch()) {
              case ex::LapseBranch::Hydrostatic:
                return "hydrostatic";
              case ex::LapseBranch::Subsonic:
                return "subsonic";
              case ex::LapseBranch::Supersonic:
                return "supersonic";
            }
            return "unknown";
          },
          "hydrostatic, subsonic or supersonic (the branch of x = 0, kept everywhere)")
      .def("bernoulli_residual", &ex::PeriodicLapseFlow::bernoulli_residual, "x"_a, "n"_a,
           "F(n; x) / C2, the relative Bernoulli residual of density n at x")
      .def(
          "at",
          [](const ex::PeriodicLapseFlow& f, const Array& x) {
            Columns c(
                {"n", "P", "h", "ux", "ut", "vx", "alpha", "B", "cs2", "v2", "N_star", "Sx", "eps"},
                x);
            for (std::size_t i = 0; i < c.size(); ++i) {
              const ex::LapseFlowState q = f.at(x.data()[i]);
              c.set_row(i, {q.n, q.P, q.h, q.ux, q.ut, q.vx(), q.alpha, q.B, q.cs2, q.v2(),
                            q.N_star(), q.Sx(), q.canonical_energy()});
            }
            return c.dict();
          },
          "x"_a,
          "the state at position(s) x: rest density n, P, h, u^x, u^t, dx/dt, alpha, B, c_s^2, "
          "the squared speed relative to the static observer v2, and the SPH variables N*, S_x, "
          "eps-hat");

  py::class_<ex::GaugeWaveSolution>(
      m, "GaugeWaveSine",
      "The flat sine advection n = n_mean + n_amplitude sin 2 pi (X - V T), uniform P, "
      "mapped into gauge-wave coordinates, H = 1 - A sin 2 pi (x - t)/d "
      "(multid_gr_tests.md B4)")
      .def(py::init([](double amplitude, double wavelength, double n_mean, double n_amplitude,
                       double P, double V, double gamma) {
             return ex::GaugeWaveSolution::sine(ex::GaugeWave(amplitude, wavelength), n_mean,
                                                n_amplitude, P, V, gamma);
           }),
           "amplitude"_a = 0.1, "wavelength"_a = 1.0, "n_mean"_a = 1.0, "n_amplitude"_a = 0.5,
           "P"_a = 1.0, "V"_a = 0.5, "gamma"_a = 5.0 / 3.0)
      .def(
          "at",
          [](const ex::GaugeWaveSolution& g, double t, const Array& x) {
            Columns c({"n", "P", "h", "H", "ut", "ux", "vx", "N_star", "T", "X"}, x);
            for (std::size_t i = 0; i < c.size(); ++i) {
              const ex::GaugeWaveState q = g.at(t, x.data()[i]);
              c.set_row(i, {q.n, q.P, q.h, q.H, q.ut, q.ux, q.vx(), q.N_star(), q.T, q.X});
            }
            return c.dict();
          },
          "t"_a, "x"_a,
          "the state at gauge-wave time t and position(s) x: rest density n, P, h, H = sqrt(-g), "
          "u^t, u^x, "
          "dx/dt, N* = H u^t n and the Minkowski event (T, X) it came from");
}

}  // namespace relsph_python
