"""Fuzz test of the scene parser and the command line of relsph (issue 11: the harness must not
break when the solver does).

From the real scenes of verification/scenes, a fixed seed generates scene files and flag sets
that are each wrong in one way: wrong types, missing sections and required keys, huge and tiny
numbers, NaN and infinities, unphysical states (|v| >= 1, P < 0, N <= 0), bad fractions, keys of
another set-up or metric type, unknown keys and sections, malformed TOML, bad flags of every
subcommand. Every case must be refused with exit status 2 (no signal, no other status), with a
message that names the scene file (where there is one), the key or flag and the value, and must
leave no output behind (each run gets an output path in its own temporary directory, which must
hold nothing but the case's scene file afterwards).

Every case starts from a control: the scene reduced to a tiny resolution and, for SPH set-ups, a
short time. The controls themselves must run and exit 0, so each refusal is due to the one
mutation. Run with RELSPH_CLI=<relsph binary> (ctest sets it) and /usr/bin/python3 -m pytest.
"""

import copy
import math
import os
import random
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from scene_docs import is_table_array, load_scenes, spellings, to_toml

SEED = 20261219
ROOT = Path(__file__).resolve().parents[2]
SCENE_DIR = Path(os.environ.get("RELSPH_SCENE_DIR", ROOT / "verification" / "scenes"))
RELSPH = os.environ.get("RELSPH_CLI", str(ROOT / "build" / "release" / "relsph"))
TIMEOUT = 60  # seconds per case: a refused case takes milliseconds; a run that was not refused times out

# The keys each set-up type reads (solver/src/scene.cpp, check_initial_keys), and values of the
# right TOML type for them, to plant a key of another type.
OWN_KEYS = {
    "riemann": {"x0", "left", "right", "smoothing"},
    "sine": {"density", "P", "v", "mean", "amplitude"},
    "square": {"density", "P", "v", "inside", "outside", "x_lo", "x_hi"},
    "wall_inflow": {"N", "P", "lorentz"},
    "simple_wave": {"rho_ref", "p_ref", "v_max"},
    "pulse": {"rho_ref", "K", "alpha", "L"},
    "vortex": {"rho_ref", "K", "strength", "boost", "centre"},
    "noh": {"N", "P", "v", "geometry"},
    "stationary": {"rho_ref", "K", "ux"},
    "michel": {"K", "sonic_radius", "r_min", "r_max"},
    "test_particle": {"type", "particles", "position", "velocity"},
}
PLACEMENT_KEYS = {"type", "particles", "placement", "lattice", "waves", "rows", "nu_exponent", "jitter",
                  "seed", "thermal"}
FOREIGN_VALUES = {
    "x0": 0.4, "smoothing": 0.5, "density": "lab", "P": 0.7, "v": 0.25, "mean": 2.0, "amplitude": 0.1,
    "inside": 3.0, "outside": 1.5, "x_lo": 0.2, "x_hi": 0.6, "N": 1.25, "lorentz": 5.0, "rho_ref": 1.5,
    "p_ref": 0.75, "v_max": 0.3, "K": 50.0, "alpha": 0.5, "L": 0.2, "strength": 4.0, "geometry": "spherical",
    "ux": 0.125, "placement": "uniform", "jitter": 0.01, "seed": 7, "thermal": "entropy",
    "nu_exponent": 0.25, "sonic_radius": 6.0, "r_min": 3.0, "r_max": 15.0,
}
METRIC_KEYS = {"gauge_wave": {"amplitude": 0.05, "wavelength": 1.0},
               "static_lapse": {"lapse_amplitude": 0.05, "radial_amplitude": 0.1},
               "kerr_schild": {"mass": 1.0, "spin": 0.5}}


SCENES = load_scenes(SCENE_DIR)


class Case:
    def __init__(self, name, scene, *, doc=None, text=None, args=(), key=None, value=None, extra=(),
                 names_file=True):
        self.name = name
        self.scene = scene          # the scene it was made from
        self.doc = doc              # the mutated scene (dict), written as TOML ...
        self.text = text            # ... or the scene's text itself (malformed TOML)
        self.args = list(args)      # relsph arguments; "{scene}" stands for the scene file
        self.key = key              # the key or flag the message must name
        self.value = value          # the value it must name (None: absent, e.g. a missing key)
        self.extra = list(extra)    # further words the message must hold (e.g. the set-up type)
        self.names_file = names_file

    def __repr__(self):
        return self.name


def scalar_paths(table, prefix=""):
    """(path, value) of every scalar or array of scalars, descending into tables."""
    for k, v in table.items():
        path = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            yield from scalar_paths(v, path)
        elif not is_table_array(v):
            yield path, v


def get_parent(doc, path):
    parts = path.split(".")
    t = doc
    for p in parts[:-1]:
        t = t.setdefault(p, {})
    return t, parts[-1]


def mutated(scene, path, value):
    d = copy.deepcopy(SCENES[scene])
    t, k = get_parent(d, path)
    t[k] = value
    return d


def run_args():
    return ["run", "{scene}", "--out", "{out}"]


def generate():
    rng = random.Random(SEED)
    names = sorted(SCENES)
    cases = []

    def add(case):
        case.name = f"{len(cases):03d}-{case.name}"
        cases.append(case)

    # Wrong types: a key of the scene (any section: [verify] is validated by the run too) given a
    # value of another TOML type.
    for scene in names:
        paths = [(p, v) for p, v in scalar_paths(SCENES[scene]) if p not in ("scene.description",)]
        for path, v in rng.sample(paths, min(3, len(paths))):
            if isinstance(v, bool):
                bad = rng.choice(["yes", 1])
            elif isinstance(v, (int, float)):
                bad = rng.choice(["abc", True, [1.0, 2.0]] if path != "physics.gamma" else [True, [5, 3]])
            elif isinstance(v, str):
                bad = rng.choice([42, False, ["a"]]) if path != "physics.gamma" else False
            elif isinstance(v, list):
                bad = rng.choice(["x", 3.5, [True]]) if not v or not isinstance(v[0], str) else [1, 2]
            else:
                continue
            add(Case(f"type-{scene}-{path}", scene, doc=mutated(scene, path, bad), args=run_args(),
                     key=path, value=bad))
        # A section given as a value.
        section = rng.choice(["physics", "time", "domain", "initial"])
        d = copy.deepcopy(SCENES[scene])
        d = {section: 3, **{k: v for k, v in d.items() if k != section}}
        add(Case(f"type-section-{scene}-{section}", scene, doc=d, args=run_args(), key=section, value=3))

    # Missing sections and required keys.
    required = {"scene": "scene.name", "time": "time.t_end", "initial": "initial.type"}
    for scene in names:
        for section, key in required.items():
            d = copy.deepcopy(SCENES[scene])
            del d[section]
            add(Case(f"missing-{scene}-{section}", scene, doc=d, args=run_args(), key=key))
        t = SCENES[scene]["initial"]["type"]
        if t == "riemann":
            side = rng.choice(["left", "right"])
            d = copy.deepcopy(SCENES[scene])
            del d["initial"][side]
            add(Case(f"missing-{scene}-{side}", scene, doc=d, args=run_args(), key=f"initial.{side}.N"))
        elif t == "test_particle":
            d = copy.deepcopy(SCENES[scene])
            del d["time"]["dt"]
            add(Case(f"missing-{scene}-dt", scene, doc=d, args=run_args(), key="time.dt"))

    # NaN and infinities in any number of the scene.
    for scene in names:
        numeric = [(p, v) for p, v in scalar_paths(SCENES[scene])
                   if isinstance(v, (int, float)) and not isinstance(v, bool)]
        for path, _ in rng.sample(numeric, min(3, len(numeric))):
            bad = rng.choice([math.nan, math.inf, -math.inf])
            add(Case(f"nonfinite-{scene}-{path}", scene, doc=mutated(scene, path, bad), args=run_args(),
                     key=path, value=bad))

    # Huge and tiny numbers where the key has a range.
    ranged = [("physics.eta", [1e300, 1e-300, -1e300]), ("time.cfl", [1e300, -1e-300, 0.0]),
              ("physics.gamma", [1e300, 1e-300, 1.0 + 1e-17]), ("time.t_end", [-1e300, -1e-300, 0.0]),
              ("initial.particles", [99999999999, 10**18, -(10**18), 0]),
              ("initial.jitter", [1e300, -1e-300]), ("domain.xmax", [-1e300]),
              ("dissipation.decay", [-1e-300, 0.0]), ("time.max_steps", [0, -(2**62)]),
              ("physics.dimension", [4, -(2**62), 2**62])]
    for scene in names:
        if SCENES[scene]["initial"]["type"] == "test_particle":
            continue
        for key, values in rng.sample(ranged, 3):
            value = rng.choice(values)
            add(Case(f"range-{scene}-{key}", scene, doc=mutated(scene, key, value), args=run_args(),
                     key=key, value=value))
    for scene in [n for n in names if SCENES[n]["initial"]["type"] == "test_particle"]:
        for key, value in [("time.dt", 1e300), ("time.dt", -1e-300), ("initial.particles", 0),
                           ("initial.particles", 99999999999)]:
            add(Case(f"range-{scene}-{key}", scene, doc=mutated(scene, key, value), args=run_args(),
                     key=key, value=value))
    # Integers beyond 64 bits are malformed TOML: the message quotes the line.
    for scene in rng.sample(names, 4):
        d = SCENES[scene]
        text = to_toml(d).replace(f"particles = {d['initial']['particles']}\n",
                                  "particles = 99999999999999999999\n", 1)
        add(Case(f"int64-{scene}", scene, text=text, args=run_args(), key="particles",
                 value="99999999999999999999"))

    # Unphysical states.
    unphysical = {
        "riemann": [("initial.left.v", 1.0), ("initial.right.v", -1.5), ("initial.left.P", -1.0),
                    ("initial.right.N", 0.0), ("initial.left.N", -2.0)],
        "sine": [("initial.v", 1.0), ("initial.v", -1.0), ("initial.P", -0.5), ("initial.mean", -1.0)],
        "square": [("initial.v", 1.0), ("initial.P", -0.5), ("initial.inside", 0.0), ("initial.outside", -1.0)],
        "wall_inflow": [("initial.lorentz", 1.0), ("initial.lorentz", 0.5), ("initial.N", 0.0),
                        ("initial.P", -1e-3)],
        "simple_wave": [("initial.v_max", 1.0), ("initial.rho_ref", 0.0), ("initial.p_ref", -1.0)],
        "stationary": [("initial.rho_ref", 0.0), ("initial.K", -1.0)],
        "vortex": [("initial.boost", [0.8, 0.8]), ("initial.rho_ref", -1.0), ("initial.K", 0.0)],
        "noh": [("initial.v", 1.0), ("initial.v", 0.0), ("initial.N", 0.0), ("initial.P", -1.0)],
        "michel": [("initial.K", 0.0), ("initial.K", -1.0), ("initial.sonic_radius", 0.0),
                   ("initial.r_min", -1.0)],
        "test_particle": [("initial.velocity", None)],
    }
    for scene in names:
        t = SCENES[scene]["initial"]["type"]
        for key, value in unphysical[t]:
            if key == "initial.velocity":
                value = [1.0] + [0.0] * (SCENES[scene]["physics"].get("dimension", 1) - 1)
            add(Case(f"unphysical-{scene}-{key}", scene, doc=mutated(scene, key, value), args=run_args(),
                     key=key, value=value))
        if t == "riemann" and SCENES[scene]["physics"].get("dimension", 1) > 1:
            d = mutated(scene, "initial.left.v", 0.6)
            d["initial"]["left"]["vt"] = 0.8
            add(Case(f"unphysical-{scene}-vt", scene, doc=d, args=run_args(), key="initial.left.vt", value=0.8))

    # Bad fractions: Gamma as a string, fractions of a spacing, the vortex boost.
    for scene in names:
        bad = rng.choice(["5/0", "abc", "5/3x", "/3", "1/", "3", "0.5", "nan", "inf/1", "", "5//3"])
        add(Case(f"fraction-{scene}-gamma", scene, doc=mutated(scene, "physics.gamma", bad), args=run_args(),
                 key="physics.gamma", value=bad if bad else None))
        if SCENES[scene]["initial"]["type"] != "test_particle":
            key, value = rng.choice([("initial.jitter", 0.5), ("initial.jitter", -0.1),
                                     ("initial.nu_exponent", 1.5), ("initial.nu_exponent", -0.25)])
            add(Case(f"fraction-{scene}-{key}", scene, doc=mutated(scene, key, value), args=run_args(),
                     key=key, value=value))

    # Keys of another set-up type (and of another metric type).
    for scene in names:
        t = SCENES[scene]["initial"]["type"]
        allowed = OWN_KEYS[t] | (PLACEMENT_KEYS if t != "test_particle" else set())
        foreign = sorted(k for k in FOREIGN_VALUES if k not in allowed)
        for key in rng.sample(foreign, 3):
            value = FOREIGN_VALUES[key]
            add(Case(f"foreign-{scene}-{key}", scene, doc=mutated(scene, f"initial.{key}", value),
                     args=run_args(), key=f"initial.{key}", value=value, extra=["initial.type", t]))
        if t != "riemann":
            add(Case(f"foreign-{scene}-left", scene, doc=mutated(scene, "initial.left", {"N": 1.0, "P": 1.0}),
                     args=run_args(), key="initial.left", extra=["initial.type", t]))
        metric = SCENES[scene].get("metric", {}).get("type", "minkowski")
        other = rng.choice(sorted(m for m in METRIC_KEYS if m != metric))
        key, value = rng.choice(sorted(METRIC_KEYS[other].items()))
        add(Case(f"foreign-metric-{scene}-{key}", scene, doc=mutated(scene, f"metric.{key}", value),
                 args=run_args(), key=f"metric.{key}", value=value, extra=[other, metric]))
    # ... also given with --set, as issue 11 found it.
    for scene in [n for n in names if SCENES[n]["initial"]["type"] == "riemann"][:3]:
        add(Case(f"foreign-set-{scene}-lorentz", scene, doc=SCENES[scene],
                 args=run_args() + ["--set", "initial.lorentz=5"], key="initial.lorentz", value=5,
                 extra=["initial.type", "riemann"]))

    # Unknown keys and sections.
    for scene in names:
        section = rng.choice(["physics", "time", "domain", "initial", "dissipation", "scene"])
        key = rng.choice(["gama", "t_stop", "resolution", "foo", "Particles", "x_min"])
        value = rng.choice([1.5, "x", True, 7])
        d = mutated(scene, f"{section}.{key}", value)
        add(Case(f"unknown-{scene}-{section}.{key}", scene, doc=d, args=run_args(), key=f"{section}.{key}",
                 value=value))
        d = copy.deepcopy(SCENES[scene])
        d["physic"] = {"dimension": 1}
        add(Case(f"unknown-section-{scene}", scene, doc=d, args=run_args(), key="physic", value="{...}"))

    # Malformed TOML: the message gives the line, which names key and value.
    for scene in rng.sample(names, 4):
        text = to_toml(SCENES[scene]).replace("[time]\n", "[time]\ncfl == 0.3\n", 1)
        add(Case(f"toml-{scene}", scene, text=text, args=run_args(), key="cfl", value="0.3"))

    # Bad flags of `relsph run`, on the control scenes.
    # (flags, the flag or key to name, the value, whether relsph itself, not CLI11, refuses it
    # with the scene file in the message)
    run_flags = [(["--particles", "0"], "--particles", "0", True),
                 (["--particles", "-1"], "--particles", "-1", True),
                 (["--particles", "-1000"], "--particles", "-1000", True),
                 (["--particles", "99999999999"], "--particles", "99999999999", True),
                 (["--particles", "abc"], "--particles", "abc", True),
                 (["--particles", "1.5"], "--particles", "1.5", True),
                 (["--particles", "99999999999999999999"], "--particles", "99999999999999999999", True),
                 (["--particles"], "--particles", None, False),
                 (["--threads", "0"], "--threads", "0", False),
                 (["--threads", "many"], "--threads", "many", False),
                 (["--set", "time.t_end"], "time.t_end", None, True),
                 (["--set", "time.t_end=inf"], "time.t_end", "inf", True),
                 (["--set", "time.t_end=nan"], "time.t_end", "nan", True),
                 (["--set", "time.t_end=-1"], "time.t_end", "-1", True),
                 (["--set", "time.t_end=0"], "time.t_end", "0", True),
                 (["--set", "initial.particles=99999999999"], "initial.particles", "99999999999", True),
                 (["--set", "initial.particles=0"], "initial.particles", "0", True),
                 (["--set", "nosuch.key=1"], "nosuch.key", "1", True),
                 (["--set", "physics.gamma=\"7/0\""], "physics.gamma", "7/0", True),
                 (["--set", "physics.eta=[1, 2]"], "physics.eta", "1", True),
                 (["--bogus", "3"], "--bogus", None, False)]
    for flags, key, value, names_file in run_flags:
        for scene in rng.sample(names, 2):
            add(Case(f"flag-{scene}-{'_'.join(flags)}", scene, doc=SCENES[scene], args=run_args() + flags,
                     key=key, value=value, names_file=names_file))

    # Bad flags of the other subcommands (CLI11's parse errors): no scene file involved.
    other = [(["verify", "--jobs", "abc", "--report", "{out}"], "--jobs", "abc"),
             (["verify", "--tier", "medium", "--report", "{out}"], "--tier", "medium"),
             (["verify", "--suite", "nope", "--report", "{out}"], "--suite", "nope"),
             (["verify", "--frobnicate", "--report", "{out}"], "--frobnicate", None),
             (["exact", "riemann", "--left", "1,1,0", "--right", "1,1,0", "--points", "many", "--out", "{out}"],
              "--points", "many"),
             (["exact", "--nope"], "--nope", None),
             (["score", "--kind", "mesh", "--out", "{out}"], "--kind", "mesh"),
             (["report", "--bogus", "{out}"], "--bogus", None),
             (["frobnicate"], "frobnicate", None)]
    for args, key, value in other:
        add(Case(f"cli-{'_'.join(a for a in args if a != '{out}')}", None, args=args, key=key, value=value,
                 names_file=False))
    return cases


CASES = generate()


def substitute(args, scene_file, out):
    return [a.replace("{scene}", str(scene_file)).replace("{out}", str(out)) for a in args]


def run_case(case, tmp):
    scene_file = tmp / "scene.toml"
    if case.text is not None:
        scene_file.write_text(case.text)
    elif case.doc is not None:
        scene_file.write_text(to_toml(case.doc))
    out = tmp / "out"
    args = substitute(case.args, scene_file, out)
    try:
        proc = subprocess.run([RELSPH] + args, cwd=tmp, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{case.name}: relsph {' '.join(args)} was not refused: still running after {TIMEOUT} s")
    return proc, scene_file, out, args


@pytest.fixture
def tmp():
    d = Path(tempfile.mkdtemp(prefix="relsph-fuzz-"))
    yield d
    shutil.rmtree(d, ignore_errors=True)


def test_corpus_size():
    assert len(CASES) >= 200, len(CASES)
    assert len({c.name for c in CASES}) == len(CASES)


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_control_runs(scene, tmp):
    """The unmutated control of each scene runs to its end: the refusals are the mutations'."""
    scene_file = tmp / "scene.toml"
    scene_file.write_text(to_toml(SCENES[scene]))
    proc = subprocess.run([RELSPH, "run", str(scene_file), "--out", str(tmp / "out")], cwd=tmp,
                          capture_output=True, text=True, timeout=TIMEOUT)
    assert proc.returncode == 0, proc.stderr
    assert (tmp / "out" / "summary.json").exists()


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_bad_input(case, tmp):
    proc, scene_file, out, args = run_case(case, tmp)
    where = f"relsph {' '.join(args)}\nstderr: {proc.stderr}\nstdout: {proc.stdout[-500:]}"
    assert proc.returncode >= 0, f"killed by signal {-proc.returncode}: {where}"
    assert proc.returncode == 2, f"exit status {proc.returncode}, not 2: {where}"
    message = proc.stderr
    if case.names_file:
        assert str(scene_file) in message, f"the message does not name the file: {where}"
    assert case.key in message, f"the message does not name '{case.key}': {where}"
    if case.value is not None:
        assert any(s in message for s in spellings(case.value)), \
            f"the message does not name the value {spellings(case.value)}: {where}"
    for word in case.extra:
        assert word in message, f"the message does not name '{word}': {where}"
    left = sorted(str(p.relative_to(tmp)) for p in tmp.rglob("*") if p != scene_file)
    assert not out.exists() and not left, f"output left behind: {left}: {where}"
