"""Tests of the Python module relsph_exact (python/relsph_exact.cpp).

Values are checked against published star states (SPEC.md §5, the digits of
tests/unit/exact/test_sr_riemann.cpp), closed forms, and the output of the relsph CLI
(`relsph exact ...`), which the module must reproduce bit for bit where it computes the same
thing. Run by ctest (python.relsph_exact) as

    PYTHONPATH=<build>/python RELSPH_CLI=<build>/relsph /usr/bin/python3 -m pytest tests/python
"""
import io
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import relsph_exact as rx

GAMMA53 = 5.0 / 3.0
GAMMA43 = 4.0 / 3.0
MILD_LEFT, MILD_RIGHT = (10.0, 40.0 / 3.0, 0.0), (1.0, 1e-6, 0.0)
BLAST_LEFT, BLAST_RIGHT = (1.0, 1000.0, 0.0), (1.0, 0.01, 0.0)
FIELDS = ("rho", "p", "vx", "vt", "W", "N")


# ---- the CLI ---------------------------------------------------------------------------------

def relsph_cli() -> Path:
    path = os.environ.get("RELSPH_CLI")
    cli = Path(path) if path else Path(rx.__file__).resolve().parent.parent / "relsph"
    assert cli.is_file(), f"no relsph executable at {cli} (set RELSPH_CLI)"
    return cli


def cli(*args: str) -> str:
    r = subprocess.run([str(relsph_cli()), *args], capture_output=True, text=True, check=False)
    assert r.returncode == 0, f"relsph {' '.join(args)}: {r.stderr}"
    return r.stdout


def cli_csv(*args: str) -> dict:
    data = np.genfromtxt(io.StringIO(cli(*args)), delimiter=",", names=True)
    return {name: data[name] for name in data.dtype.names}


def cli_error(*args: str) -> str:
    """The message of a refused CLI call (exit status 2), without the "relsph: " prefix."""
    r = subprocess.run([str(relsph_cli()), *args], capture_output=True, text=True, check=False)
    assert r.returncode == 2, f"relsph {' '.join(args)}: exit status {r.returncode}"
    line = r.stderr.strip()
    assert line.startswith("relsph: "), line
    return line[len("relsph: "):]


def state_arg(s) -> str:
    return ",".join(repr(float(v)) for v in s)


def assert_columns_equal(py: dict, ref: dict, fields=FIELDS) -> None:
    for f in fields:
        np.testing.assert_array_equal(py[f], ref[f], err_msg=f)


# ---- Riemann: star states ----------------------------------------------------------------------

def test_mild_shock_tube_star_state_matches_published_digits():
    s = rx.riemann_star(MILD_LEFT, MILD_RIGHT, GAMMA53)
    assert s["pattern"] == "RS" and s["vacuum"] is False
    assert abs(s["p_star"] / 1.447945 - 1) < 0.5e-6
    assert abs(s["v_star"] - 0.7140207) < 0.5e-7
    assert abs(s["rho_left_star"] - 2.639296) < 0.5e-6
    assert abs(s["rho_right_star"] - 5.070776) < 0.5e-6
    left, right = s["waves"]
    assert left["kind"] == "rarefaction" and right["kind"] == "shock"
    assert abs(right["speed"] - 0.828398) < 0.5e-6
    assert s["contact_speed"] == s["v_star"]


def test_strong_blast_star_state_matches_published_digits():
    s = rx.riemann_star(BLAST_LEFT, BLAST_RIGHT, GAMMA53)
    assert s["pattern"] == "RS"
    assert abs(s["p_star"] - 18.59708) < 0.5e-5
    assert abs(s["v_star"] - 0.9604096) < 0.5e-7
    assert abs(s["rho_left_star"] - 0.09155179) < 0.5e-8
    assert abs(s["rho_right_star"] - 10.41558) < 0.5e-5
    assert abs(s["waves"][1]["speed"] - 0.9868043) < 0.5e-7


def test_relativistic_sod_pressure_to_one_part_in_ten_to_the_nine():
    p = rx.riemann_star((1.0, 1.0, 0.0), (0.125, 0.1, 0.0), GAMMA53)["p_star"]
    assert abs(p / 0.3089099552 - 1) < 1e-9


@pytest.mark.parametrize("left,right,gamma,eos", [
    (MILD_LEFT, MILD_RIGHT, GAMMA53, "ideal"),
    (BLAST_LEFT, (1.0, 0.01, 0.0, 0.99), GAMMA53, "ideal"),  # tangential velocity
    ((1.0, 1.0, 0.9), (1.0, 10.0, 0.0), GAMMA43, "ideal"),  # Mignone & Bodo 1: two shocks
    ((1.0, 0.01, -0.99), (1.0, 0.01, 0.99), GAMMA53, "ideal"),  # vacuum
    ((1.0, 1.0, 0.0), (0.125, 0.1, 0.0), GAMMA53, "taub-mathews"),
])
def test_star_is_the_cli_star_json(left, right, gamma, eos):
    ref = json.loads(cli("exact", "star", "--left", state_arg(left), "--right", state_arg(right),
                         "--gamma", repr(gamma), "--eos", eos))
    got = rx.riemann_star(left, right, gamma, eos=eos)
    # Through JSON: tuples become lists, as in the CLI's output.
    assert json.loads(json.dumps(got)) == ref


def test_solver_class_exposes_the_same_solution():
    rs = rx.RiemannSolver(MILD_LEFT, MILD_RIGHT, gamma=GAMMA53)
    assert rs.star == rx.riemann_star(MILD_LEFT, MILD_RIGHT, GAMMA53)
    assert rs.pattern == "RS" and not rs.vacuum
    assert rs.left_state == (10.0, 40.0 / 3.0, 0.0, 0.0)
    xi = rs.discontinuities()
    assert xi == sorted(xi) and len(xi) == 4  # fan head, fan tail, contact, shock
    assert xi[2] == rs.star["v_star"] and xi[3] == rs.right_wave["speed"]
    # Between the contact and the shock: the right star state.
    s = rs.sample(0.5 * (xi[2] + xi[3]))
    assert s["rho"] == rs.star["rho_right_star"] and s["p"] == rs.star["p_star"]
    assert s["N"] == s["W"] * s["rho"]


# ---- Riemann: profiles -----------------------------------------------------------------------

@pytest.mark.parametrize("left,right,gamma,t", [
    (MILD_LEFT, MILD_RIGHT, GAMMA53, 0.4),
    ((1.0, 1000.0, 0.0, 0.9), (1.0, 0.01, 0.0, 0.9), GAMMA53, 0.4),
    (MILD_LEFT, MILD_RIGHT, GAMMA53, 0.0),
])
def test_profile_is_the_cli_profile(left, right, gamma, t):
    ref = cli_csv("exact", "riemann", "--left", state_arg(left), "--right", state_arg(right),
                  "--gamma", repr(gamma), "--t", repr(t), "--points", "400")
    got = rx.riemann_profile(left, right, gamma, t, ref["x"])
    assert set(got) == set(FIELDS)
    assert got["rho"].shape == ref["x"].shape
    assert_columns_equal(got, ref)


def test_profile_with_other_discontinuity_position_is_the_cli_profile():
    ref = cli_csv("exact", "riemann", "--left", state_arg(MILD_LEFT), "--right",
                  state_arg(MILD_RIGHT), "--gamma", "5/3", "--t", "0.3", "--x0", "0.25",
                  "--xmin", "-1", "--xmax", "2", "--points", "300")
    got = rx.riemann_profile(MILD_LEFT, MILD_RIGHT, GAMMA53, 0.3, ref["x"], x0=0.25)
    assert_columns_equal(got, ref)


def test_cell_averages_match_the_cli():
    # The CLI's cells are [x_i - dx/2, x_i + dx/2]; the module's edges are the midpoints of the
    # centres given. With dx = 1/128 both are exact binary fractions: the same cells, bit for bit.
    ref = cli_csv("exact", "riemann", "--left", state_arg(BLAST_LEFT), "--right",
                  state_arg(BLAST_RIGHT), "--gamma", "5/3", "--t", "0.4", "--points", "128",
                  "--cell-average")
    got = rx.riemann_profile(BLAST_LEFT, BLAST_RIGHT, GAMMA53, 0.4, ref["x"], cell_average=True)
    assert_columns_equal(got, ref)
    # A cell that a discontinuity splits is not a point value: the shock at x = 0.5 + 0.4 V_s.
    x_shock = 0.5 + 0.4 * rx.riemann_star(BLAST_LEFT, BLAST_RIGHT, GAMMA53)["waves"][1]["speed"]
    i = int(np.argmin(np.abs(ref["x"] - x_shock)))
    points = rx.riemann_profile(BLAST_LEFT, BLAST_RIGHT, GAMMA53, 0.4, ref["x"])
    assert abs(got["rho"][i] - points["rho"][i]) > 1.0


def test_scalar_coordinates_give_floats_and_arrays_keep_their_shape():
    one = rx.riemann_profile(MILD_LEFT, MILD_RIGHT, GAMMA53, 0.4, 0.9)
    assert all(isinstance(one[f], float) for f in FIELDS)
    assert one["rho"] == 1.0 and one["p"] == 1e-6  # ahead of the shock at 0.5 + 0.4 * 0.828
    grid = np.linspace(0.0, 1.0, 12).reshape(3, 4)
    many = rx.riemann_profile(MILD_LEFT, MILD_RIGHT, GAMMA53, 0.4, grid)
    assert many["p"].shape == (3, 4)
    flat = rx.riemann_profile(MILD_LEFT, MILD_RIGHT, GAMMA53, 0.4, grid.ravel())
    np.testing.assert_array_equal(many["p"].ravel(), flat["p"])


# ---- errors ----------------------------------------------------------------------------------

@pytest.mark.parametrize("left,message", [
    ((1.0, 1.0, 1.0), "left state: |v| must be < 1, got vx = 1, vt = 0"),
    ((1.0, 1.0, 0.8, 0.6), "left state: |v| must be < 1, got vx = 0.8, vt = 0.6"),
    ((1.0, -1.0, 0.0), "left state: pressure p must be non-negative and finite, got -1"),
    ((0.0, 1.0, 0.0), "left state: density rho must be positive and finite, got 0"),
    ((1.0, 1.0), "left state: expected (rho, p, vx[, vt]), got 2 values"),
])
def test_invalid_states_raise_value_error_with_the_library_message(left, message):
    with pytest.raises(ValueError) as e:
        rx.riemann_star(left, (1.0, 1.0, 0.0), GAMMA53)
    assert str(e.value) == message
    assert isinstance(e.value, rx.Error)
    with pytest.raises(ValueError):
        rx.riemann_profile(left, (1.0, 1.0, 0.0), GAMMA53, 0.4, [0.5])


def test_invalid_eos_and_time_raise_value_error():
    with pytest.raises(ValueError, match=r"^ideal gas: Gamma must satisfy 1 < Gamma <= 2, got 2.5$"):
        rx.riemann_star(MILD_LEFT, MILD_RIGHT, 2.5)
    with pytest.raises(ValueError, match=r"^unknown EOS 'stiff' \(known: ideal, taub-mathews\)$"):
        rx.riemann_star(MILD_LEFT, MILD_RIGHT, GAMMA53, eos="stiff")
    with pytest.raises(ValueError, match="time t must be >= 0"):
        rx.riemann_profile(MILD_LEFT, MILD_RIGHT, GAMMA53, -0.1, [0.5])


@pytest.mark.parametrize("cli_args,call", [
    (("exact", "simple-wave", "--v-max", "1.5"),
     lambda: rx.SimpleWave.periodic_velocity_bump(GAMMA43, 1.0, 1.0, 1.5)),
    (("exact", "wall-shock", "--gamma", "2.5"),
     lambda: rx.WallShock.cold(2.5, 1.0 / 5e4, 5e4, 1.0)),
])
def test_errors_carry_the_message_the_cli_prints(cli_args, call):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == cli_error(*cli_args)


# ---- simple waves ----------------------------------------------------------------------------

def test_simple_wave_bump_is_the_cli_solution():
    w = rx.SimpleWave.periodic_velocity_bump(GAMMA43, 1.0, 1.0, 0.5)
    info = json.loads(cli("exact", "simple-wave", "--info"))
    assert w.breaking_time == info["breaking_time"] and w.j_minus == info["j_minus"]
    ref = cli_csv("exact", "simple-wave", "--t-fraction", "0.8", "--points", "200")
    assert_columns_equal(w.at(ref["x"], 0.8 * w.breaking_time), ref)
    ref_avg = cli_csv("exact", "simple-wave", "--t-fraction", "0.5", "--points", "64",
                      "--cell-average")  # dx = 1/64: the same cell edges as the CLI's
    assert_columns_equal(w.profile(ref_avg["x"], 0.5 * w.breaking_time, cell_average=True), ref_avg)
    with pytest.raises(ValueError, match="breaking"):
        w.at(0.5, w.breaking_time)


def test_simple_wave_pulse_is_the_cli_solution():
    w = rx.SimpleWave.isentropic_pulse(GAMMA53)
    info = json.loads(cli("exact", "simple-wave", "--profile", "pulse", "--gamma", "5/3", "--info"))
    assert w.breaking_time == info["breaking_time"]
    ref = cli_csv("exact", "simple-wave", "--profile", "pulse", "--gamma", "5/3", "--t", "0.8",
                  "--xmin", "-0.35", "--points", "300")
    assert_columns_equal(w.at(ref["x"], 0.8), ref)


def test_simple_wave_from_a_python_profile_keeps_j_minus_and_traces_characteristics():
    v_max = 0.5
    w = rx.SimpleWave.from_velocity(lambda x: v_max * math.sin(math.pi * x) ** 2, 1.0, 1.0,
                                    gamma=GAMMA43, periodic=True)
    ref = rx.SimpleWave.periodic_velocity_bump(GAMMA43, 1.0, 1.0, v_max)
    assert abs(w.j_minus - ref.j_minus) < 1e-15 * abs(ref.j_minus)
    assert abs(w.breaking_time / ref.breaking_time - 1) < 1e-9
    t = 0.5 * ref.breaking_time
    x = np.linspace(0.0, 1.0, 64, endpoint=False)
    a, b = w.at(x, t), ref.at(x, t)
    np.testing.assert_allclose(a["vx"], b["vx"], rtol=1e-12, atol=1e-15)
    # The state at (x, t) is the initial state at the foot of its C+ characteristic.
    x0 = w.foot_point(x, t)
    np.testing.assert_allclose(x0 + w.characteristic_speed(x0) * t, x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(w.initial(x0)["vx"], a["vx"], rtol=1e-12, atol=1e-15)


def test_an_exception_in_a_python_profile_propagates():
    def broken(x):
        raise ZeroDivisionError("profile broke")

    with pytest.raises(ZeroDivisionError, match="profile broke"):
        rx.SimpleWave.from_velocity(broken, 1.0, 1.0, periodic=True)
    with pytest.raises(ValueError, match=r"velocity profile gives \|v\| = 1.5 >= 1"):
        rx.SimpleWave.from_velocity(lambda x: 1.5, 1.0, 1.0, periodic=True)


# ---- wall shock ------------------------------------------------------------------------------

def test_cold_wall_shock_closed_form_and_cli():
    gamma, W, n1 = GAMMA43, 5e4, 1.0 / 5e4
    ws = rx.WallShock.cold(gamma, n1, W, 1.0)
    v1 = math.sqrt((W - 1) * (W + 1)) / W
    # SPEC.md §4: u2 = W - 1, n2/n1 = (Gamma W + 1)/(Gamma - 1), V_s = (Gamma - 1) W v1/(W + 1).
    assert abs(ws.n2 / (n1 * (gamma * W + 1) / (gamma - 1)) - 1) < 1e-15
    assert abs(ws.u2 - (W - 1)) < 1e-15 * W
    assert abs(ws.shock_speed - (gamma - 1) * W * v1 / (W + 1)) < 1e-15
    assert abs(ws.shock_speed - 1.0 / 3.0) < 1e-4 and abs(ws.lab_compression - 4.0) < 1e-4
    info = json.loads(cli("exact", "wall-shock", "--info"))
    assert (ws.shock_speed, ws.n2, ws.p2, ws.u2, ws.lab_compression) == (
        info["shock_speed"], info["n2"], info["p2"], info["u2"], info["lab_compression"])
    ref = cli_csv("exact", "wall-shock", "--t", "0.5", "--points", "200")
    assert_columns_equal(ws.sample(ref["x"], 0.5), ref)


def test_wall_shock_from_riemann_approaches_the_cold_closed_form():
    cold = rx.WallShock.cold(GAMMA43, 2.0, 10.0, 1.0)
    warm = rx.WallShock.from_riemann(2.0, 1e-10, 10.0, 1.0, gamma=GAMMA43)
    assert abs(warm.n2 / cold.n2 - 1) < 1e-8
    assert abs(warm.shock_speed / cold.shock_speed - 1) < 1e-8


# ---- advection -------------------------------------------------------------------------------

def test_sine_advection_closed_form_and_cli():
    v = 0.997
    adv = rx.Advection.sine(1.0, 0.5, 1.0, v)
    t = 1.0 / v
    x = np.linspace(0.0, 1.0, 101)
    s = adv.at(x, t)
    np.testing.assert_allclose(s["rho"], 1.0 + 0.5 * np.sin(2 * np.pi * (x - v * t)),
                               rtol=0, atol=1e-14)
    W = 1.0 / math.sqrt((1 - v) * (1 + v))
    np.testing.assert_allclose(s["W"], W, rtol=1e-15)
    np.testing.assert_allclose(s["N"], W * s["rho"], rtol=1e-15)
    assert np.all(s["p"] == 1.0) and np.all(s["vx"] == v)
    # Cell average of the sine: 1 + 0.5 (cos 2 pi a - cos 2 pi b) / (2 pi (b - a)).
    a, b = 0.1 - v * t, 0.15 - v * t
    avg = adv.cell_average(0.1, 0.15, t)["rho"]
    exact = 1.0 + 0.5 * (math.cos(2 * math.pi * a) - math.cos(2 * math.pi * b)) / (
        2 * math.pi * (b - a))
    assert abs(avg - exact) < 1e-12
    ref = cli_csv("exact", "advection", "--t", repr(t), "--points", "200")
    assert_columns_equal(adv.at(ref["x"], t), ref)


def test_square_advection_cell_averages_match_the_cli():
    adv = rx.Advection.square(4.0, 1.0, 0.25, 0.75, 1.0, 0.997)
    ref = cli_csv("exact", "advection", "--profile", "square", "--t", "0.3", "--points", "64",
                  "--cell-average")
    assert_columns_equal(adv.profile(ref["x"], 0.3, cell_average=True), ref)  # dx = 1/64
    # A Python profile with the same jumps gives the same averages (its own quadrature).
    custom = rx.Advection(lambda x: 4.0 if 0.25 <= x < 0.75 else 1.0, 1.0, 0.997,
                          jumps=[0.25, 0.75])
    np.testing.assert_allclose(custom.profile(ref["x"], 0.3, cell_average=True)["rho"],
                               ref["rho"], rtol=1e-12)


# ---- the boosted vortex ----------------------------------------------------------------------

def test_vortex_reproduces_the_document_example():
    # multid_gr_tests.md §A3: Gamma = 5/3, K = 1, n_inf = 1 (h_inf = 3.5), eps = 5.
    eps = 5.0
    v = rx.BoostedVortex(GAMMA53, 1.0, 1.0, eps)
    assert v.enthalpy_far == 3.5
    assert abs(v.enthalpy(0.0) - 1.48005) < 5e-6
    r = np.linspace(0.0, 4.0, 41)
    # h(r) = h_inf exp(-(eps^2 / 8 pi^2) exp(1 - r^2)), u r = (eps / 2 pi) r exp((1 - r^2)/2).
    np.testing.assert_allclose(v.enthalpy(r),
                               3.5 * np.exp(-eps ** 2 / (8 * np.pi ** 2) * np.exp(1 - r ** 2)),
                               rtol=1e-14)
    np.testing.assert_allclose(v.four_velocity_magnitude(r),
                               eps / (2 * np.pi) * r * np.exp((1 - r ** 2) / 2), rtol=1e-14,
                               atol=1e-300)
    s = v.at(np.array([1.0, 0.0, 0.6]), np.array([0.0, -1.0, 0.8]), 0.0)
    np.testing.assert_allclose(np.hypot(s["vx"], s["vy"]), 0.623, atol=5e-4)
    assert s["vy"][0] > 0 and s["vx"][1] > 0  # counter-clockwise
    np.testing.assert_allclose(s["P"], s["n"] ** GAMMA53, rtol=1e-14)
    np.testing.assert_allclose(s["N"], s["W"] * s["n"], rtol=1e-15)


def test_vortex_boost_and_broadcasting():
    v = rx.BoostedVortex(GAMMA53, 1.0, 1.0, 5.0, Vx=0.5, Vy=0.5, box=(-5.0, 5.0, -5.0, 5.0))
    assert abs(v.boost_lorentz_factor - math.sqrt(2.0)) < 1e-15
    xs = np.linspace(-4.0, 4.0, 9)
    grid = v.at(xs[:, None], xs[None, :], 0.0)  # broadcast to (9, 9)
    assert grid["n"].shape == (9, 9)
    assert grid["n"][2, 7] == v.at(xs[2], xs[7], 0.0)["n"]
    with pytest.raises(ValueError, match=r"box must be \(xmin, xmax, ymin, ymax\)"):
        rx.BoostedVortex(GAMMA53, 1.0, 1.0, 5.0, box=(0.0, 1.0))


# ---- the relativistic Noh problem ------------------------------------------------------------

@pytest.mark.parametrize("gamma,v1,W1,Vs,rho2", [
    # multid_gr_tests.md §A4 "Reference values" (rho0 = 1): planar, cylindrical, spherical.
    (GAMMA43, 0.9, 2.294157, 0.208930, (12.176629, 64.629526, 343.032178)),
    (GAMMA53, 0.99, 7.088812, 0.578406, (19.222030, 52.122477, 141.335362)),
])
def test_noh_reproduces_the_document_table(gamma, v1, W1, Vs, rho2):
    for alpha, geometry in enumerate(("planar", "cylindrical", "spherical")):
        noh = rx.RelativisticNoh(gamma, 1.0, v1, geometry)
        assert noh.alpha == alpha
        assert abs(noh.inflow_lorentz_factor - W1) < 5e-7
        assert abs(noh.shock_speed - Vs) < 5e-7
        assert abs(noh.post_shock_density - rho2[alpha]) < 5e-7
        t = 0.6
        r = np.array([0.5 * Vs * t, 2.0 * Vs * t, 1.0])
        s = noh.at_radius(r, t)
        assert s["rho"][0] == noh.post_shock_density and s["vx"][0] == 0.0
        assert s["p"][0] == noh.post_shock_pressure
        # Ahead of the shock: rho0 (1 + |v1| t / r)^alpha, moving inwards at |v1|.
        np.testing.assert_allclose(s["rho"][1:], (1 + v1 * t / r[1:]) ** alpha, rtol=1e-14)
        np.testing.assert_allclose(s["vx"][1:], -v1, rtol=1e-15)
    assert rx.RelativisticNoh(gamma, 1.0, v1, 2).alpha == 2


def test_noh_rejects_invalid_input():
    with pytest.raises(ValueError, match=r"the inflow speed \|v1\| must satisfy 0 < \|v1\| < 1, got 1$"):
        rx.RelativisticNoh(GAMMA43, 1.0, 1.0)
    with pytest.raises(ValueError, match="geometry must be 'planar', 'cylindrical' or 'spherical'"):
        rx.RelativisticNoh(GAMMA43, 1.0, 0.9, "conical")
    with pytest.raises(ValueError, match="geometry alpha must be 0, 1 or 2, got 3"):
        rx.RelativisticNoh(GAMMA43, 1.0, 0.9, 3)
    with pytest.raises(ValueError, match="needs r >= 0 and t >= 0"):
        rx.RelativisticNoh(GAMMA43, 1.0, 0.9).at_radius(-1.0, 0.5)


# ---- general relativity ---------------------------------------------------------------------------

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
