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
