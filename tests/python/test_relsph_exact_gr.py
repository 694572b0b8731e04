"""Tests of the general-relativistic references of the Python module relsph_exact
(python/bind_gr.cpp): Michel accretion, the flow through a periodic lapse, radial infall, Kerr
geodesics and the gauge-wave sine, against the tables of multid_gr_tests.md and closed forms.
Run by ctest (python.relsph_exact) with the special-relativistic ones in test_relsph_exact.py.
"""
import math

import numpy as np
import pytest

import relsph_exact as rx

GAMMA53 = 5.0 / 3.0
GAMMA43 = 4.0 / 3.0


# multid_gr_tests.md §B2 reference values (K = 1, r_c = 8, M = 1; Schwarzschild u^t).
MICHEL_TABLE = [
    (GAMMA43, 3, 1.301969080647e-3, -0.576050546168, 2.446734167346, -0.235436507102),
    (GAMMA43, 10, 3.380039783145e-4, -0.199701791490, 1.145562638458, -0.174326383198),
    (GAMMA53, 6, 1.671971583452e-2, -0.316787987532, 1.313696279720, -0.241142486602),
    (GAMMA53, 20, 4.401909420561e-3, -0.108292655817, 1.060937914489, -0.102072566489),
]


@pytest.mark.parametrize("gamma, r, rho, ur, ut, drdt", MICHEL_TABLE)
def test_michel_reproduces_the_document_table(gamma, r, rho, ur, ut, drdt):
    s = rx.MichelAccretion(gamma).at(float(r))
    # rho is printed to 13 significant digits: half a unit of the last one.
    assert s["n"] == pytest.approx(rho, abs=5e-13 * 10.0 ** math.floor(math.log10(rho)))
    assert s["ur"] == pytest.approx(ur, abs=5e-13)
    assert s["ut"] == pytest.approx(ut, abs=5e-13)
    assert s["drdt"] == pytest.approx(drdt, abs=5e-13)


def test_michel_critical_point_mass_flux_and_branch():
    m = rx.MichelAccretion(GAMMA43)
    assert m.critical_temperature == pytest.approx(0.075, abs=1e-16)
    assert m.critical_density == pytest.approx(4.21875e-4, rel=1e-14)
    assert m.bernoulli_constant == pytest.approx(1.373125, abs=1e-15)
    assert m.critical_sound_speed_squared == pytest.approx(1.0 / 13.0, abs=1e-16)
    r = np.array([2.5, 4.0, 8.0, 12.0, 40.0])
    s = m.at(r)
    assert s["n"].shape == r.shape
    # The mass flux -4 pi r^2 n u^r is the accretion rate at every radius.
    np.testing.assert_allclose(-4.0 * math.pi * r**2 * s["n"] * s["ur"], m.accretion_rate, rtol=1e-12)
    # Supersonic inside the sonic radius, subsonic outside.
    assert all(s["v2"][r < 8.0] > s["cs2"][r < 8.0])
    assert all(s["v2"][r > 8.0] < s["cs2"][r > 8.0])
    # The Kerr-Schild clock is finite through the horizon.
    inside = m.at(1.5)
    assert math.isfinite(inside["ut_ks"]) and inside["drdt_ks"] < 0.0
    with pytest.raises(ValueError):
        rx.MichelAccretion(2.5)


# multid_gr_tests.md B3, the flowing example (Gamma = 5/3, K = 1, n(0) = 1, u^x(0) = 0.3): x, n to
# 13 decimals, u^x to 10.
LAPSE_FLOW_TABLE = [
    (0.0, 1.0000000000000, 0.3000000000),
    (0.25, 0.7871341502869, 0.3795512601),
    (0.5, 1.0000000000000, 0.3674234614),
    (0.75, 1.2717415750602, 0.2871246634),
]


def test_periodic_lapse_flow_reproduces_the_document_table():
    f = rx.PeriodicLapseFlow(u0=0.3)
    assert f.branch == "subsonic"
    assert f.mass_flux == pytest.approx(0.32863353, abs=5e-9)
    assert f.bernoulli_constant == pytest.approx(3.68415526, abs=5e-9)
    x = np.array([row[0] for row in LAPSE_FLOW_TABLE])
    s = f.at(x)
    np.testing.assert_allclose(s["n"], [row[1] for row in LAPSE_FLOW_TABLE], rtol=0, atol=5e-14)
    np.testing.assert_allclose(s["ux"], [row[2] for row in LAPSE_FLOW_TABLE], rtol=0, atol=5e-11)
    # Both constants of the motion along the whole period, from the state's own fields.
    xs = np.linspace(0.0, 1.0, 37)
    q = f.at(xs)
    np.testing.assert_allclose(q["alpha"] * np.sqrt(q["B"]) * q["n"] * q["ux"], f.mass_flux, rtol=1e-13)
    np.testing.assert_allclose(q["h"] * q["alpha"] ** 2 * q["ut"], f.bernoulli_constant, rtol=1e-13)
    assert all(q["v2"] < q["cs2"])
    assert max(abs(f.bernoulli_residual(float(xi), float(ni))) for xi, ni in zip(xs, q["n"])) < 1e-13
    # The SPH variables (notation of the document): S_x = h B u^x, N* = alpha sqrt(B) u^t n.
    np.testing.assert_allclose(q["Sx"], q["h"] * q["B"] * q["ux"], rtol=1e-15)
    np.testing.assert_allclose(q["N_star"], q["alpha"] * np.sqrt(q["B"]) * q["ut"] * q["n"], rtol=1e-14)


def test_periodic_lapse_hydrostatic_state_is_tolman():
    f = rx.PeriodicLapseFlow()
    assert f.branch == "hydrostatic"
    x = np.linspace(0.0, 1.0, 21)
    s = f.at(x)
    alpha = 1.0 + 0.1 * np.sin(2.0 * np.pi * x)
    gamma = 5.0 / 3.0
    h0 = 1.0 + gamma / (gamma - 1.0)  # n0 = K = 1
    n = (((h0 * 1.0 / alpha) - 1.0) * (gamma - 1.0) / gamma) ** (1.0 / (gamma - 1.0))
    np.testing.assert_allclose(s["n"], n, rtol=1e-13)
    np.testing.assert_allclose(s["h"] * s["alpha"], h0, rtol=1e-14)
    np.testing.assert_allclose(s["ux"], 0.0, atol=1e-300)
    np.testing.assert_allclose(s["eps"], s["alpha"] * (1.0 + s["P"] / ((gamma - 1.0) * s["n"])), rtol=1e-14)
    with pytest.raises(ValueError):
        rx.PeriodicLapseFlow(alpha_amplitude=1.5)


def _radial_infall_closed_form(r0, r):
    """The cycloid closed forms (M = 1; tests/unit/exact/test_radial_infall.cpp, with e = 2 eta):
    r = r0 cos^2 eta, proper and Schwarzschild time from rest at r0,
    tau = sqrt(r0^3/8) (2 eta + sin 2 eta),
    t/2 = ln|(q + tan eta)/(q - tan eta)| + q (2 eta + (r0/4)(2 eta + sin 2 eta)), q = sqrt(r0/2 - 1)."""
    eta = math.acos(math.sqrt(r / r0))
    tau = math.sqrt(r0**3 / 8.0) * (2.0 * eta + math.sin(2.0 * eta))
    q = math.sqrt(r0 / 2.0 - 1.0)
    t = 2.0 * (math.log(abs((q + math.tan(eta)) / (q - math.tan(eta))))
               + q * (2.0 * eta + (r0 / 4.0) * (2.0 * eta + math.sin(2.0 * eta))))
    return tau, t


@pytest.mark.parametrize("r", [9.0, 6.0, 3.0, 2.2])
def test_radial_infall_matches_the_closed_forms(r):
    f = rx.RadialInfall(10.0)
    tau, t = _radial_infall_closed_form(10.0, r)
    assert f.proper_time(r) == pytest.approx(tau, rel=1e-12)
    assert f.schwarzschild_time(r) == pytest.approx(t, rel=1e-11)
    assert f.kerr_schild_time(r) == pytest.approx(t + 2.0 * math.log((r - 2.0) / 8.0), rel=1e-11)
    assert f.radius_at_kerr_schild_time(f.kerr_schild_time(r)) == pytest.approx(r, rel=1e-12)
    assert f.energy == pytest.approx(math.sqrt(1.0 - 2.0 / 10.0), abs=1e-15)


def test_radial_infall_vectorises_and_crosses_the_horizon():
    f = rx.RadialInfall(10.0)
    r = np.array([5.0, 2.0, 1.0])
    t = f.kerr_schild_time(r)
    assert t.shape == (3,) and np.all(np.diff(t) > 0.0) and np.all(np.isfinite(t))
    with pytest.raises(ValueError):
        rx.RadialInfall(1.5)


def test_geodesic_circular_orbit_returns_after_one_period_and_conserves_e_and_l():
    r = 10.0
    omega = math.sqrt(1.0 / r**3)  # Schwarzschild: the same in Kerr-Schild time on a circle
    g = rx.Geodesic(1.0, 0.0, (r, 0.0, 0.0), (0.0, omega * r, 0.0))
    period = 2.0 * math.pi / omega
    p = g.at(np.array([0.25 * period, period]))
    assert p["x"][0] == pytest.approx(0.0, abs=1e-8)
    assert p["y"][0] == pytest.approx(r, rel=1e-10)
    assert p["x"][1] == pytest.approx(r, rel=1e-10)
    assert p["y"][1] == pytest.approx(0.0, abs=1e-8)
    np.testing.assert_allclose(p["r"], r, rtol=1e-10)
    np.testing.assert_allclose(p["energy"], g.energy, rtol=1e-12)
    np.testing.assert_allclose(p["angular_momentum"], g.angular_momentum, rtol=1e-11)


def test_geodesic_phantom_orbit_constants_and_bad_input():
    g = rx.Geodesic(1.0, 0.0, (90.0, 0.0, 0.0), (0.0, 0.0521157, 0.0))
    assert g.energy == pytest.approx(0.9902027012403, abs=5e-14)
    assert g.angular_momentum == pytest.approx(4.750015523045, abs=5e-13)
    assert isinstance(g.at(10.0)["x"], float)
    with pytest.raises(ValueError):
        rx.Geodesic(1.0, 0.0, (10.0, 0.0, 0.0), (0.0, 1.0, 0.0))  # not timelike
    with pytest.raises(ValueError):
        rx.Geodesic(1.0, 1.5, (10.0, 0.0, 0.0), (0.0, 0.1, 0.0))  # |a| > M


def test_geodesic_refuses_an_unbounded_time_span():
    g = rx.Geodesic(1.0, 0.0, (10.0, 0.0, 0.0), (0.0, math.sqrt(1.0 / 10.0**3) * 10.0, 0.0))
    with pytest.raises(ValueError, match="max number of iterations"):
        g.at(1e15)


# multid_gr_tests.md §B4 "Values at t = 0.3" (A = 0.1, d = 1, Gamma = 5/3): x, v^x, Theta = u^t, N*, n.
GAUGE_WAVE_TABLE = [
    (0.0, 0.533290064410, 1.129630229643, 0.703434959491, 0.568632426718),
    (0.25, 0.511325650894, 1.146047383331, 1.526928587925, 1.292405795329),
    (0.5, 0.461596056592, 1.185040695586, 1.521848581650, 1.419189219017),
    (0.75, 0.488136920728, 1.163905540843, 0.866514934674, 0.768228623709),
]


def test_gauge_wave_sine_reproduces_the_document_table():
    x = np.array([row[0] for row in GAUGE_WAVE_TABLE])
    s = rx.GaugeWaveSine().at(0.3, x)
    for k, name in enumerate(["vx", "ut", "N_star", "n"], start=1):
        np.testing.assert_allclose(s[name], [row[k] for row in GAUGE_WAVE_TABLE], rtol=0, atol=5e-13)
    # The flat solution at the Minkowski event: n(X, T) of the sine, P uniform.
    np.testing.assert_allclose(s["n"], 1.0 + 0.5 * np.sin(2.0 * np.pi * (s["X"] - 0.5 * s["T"])), atol=1e-13)
    np.testing.assert_allclose(s["P"], 1.0, atol=1e-15)
    with pytest.raises(ValueError):
        rx.GaugeWaveSine(amplitude=1.5)
