"""Athena++ ladders of relsph scenes: scoring with `relsph score` and an independent L1.

Used by make_ladders.py (writes verification/external/athena/athena_ladders.json) and by the
test tests/external/test_athena_ladders.py. Run with /usr/bin/python3; the independent L1 needs
the relsph_exact module (PYTHONPATH=BUILD/python).
"""
import json
import math
import subprocess
import tomllib
from fractions import Fraction
from pathlib import Path

import numpy as np

SOURCE = Path(__file__).resolve().parent.parent.parent
DATA = SOURCE / "verification/external/athena"
FIELDS = ["N", "n", "v", "P"]
# Athena++'s x1v on [-0.5, 0.5] is the scene's x - 0.5; the CSV's vx and W are computed from
# Athena++'s vel1 = u^x (tab_to_csv.py).
COLUMNS = "x=x1v,rho=rho,p=press,vx=vx,W=W"
X_SHIFT = 0.5
LABEL = "Athena++"


def read_scene(path):
    """The Riemann problem of a 1-D scene: left and right (rho, p, v), gamma, t_end, x0, domain."""
    s = tomllib.loads(Path(path).read_text())
    init = s["initial"]
    if init.get("type") != "riemann":
        raise ValueError(f"{path}: initial.type = {init.get('type')!r}, not 'riemann'")

    def state(side):
        st = init[side]
        v = float(st.get("v", 0.0))
        w = 1.0 / math.sqrt(1.0 - v * v)
        rho = float(st["n"]) if "n" in st else float(st["N"]) / w
        return (rho, float(st["P"]), v)

    g = s["physics"]["gamma"]
    gamma = float(Fraction(g)) if isinstance(g, str) else float(g)
    return {"left": state("left"), "right": state("right"), "gamma": gamma,
            "t_end": float(s["time"]["t_end"]), "x0": float(init.get("x0", 0.5)),
            "domain": (float(s["domain"]["xmin"]), float(s["domain"]["xmax"]))}


def read_csv(path):
    lines = [line for line in Path(path).read_text().splitlines() if line.strip() and not line.startswith("#")]
    names = lines[0].split(",")
    values = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    if values.ndim != 2 or values.shape[1] != len(names):
        raise ValueError(f"{path}: rows do not match the header {lines[0]!r}")
    return {k: values[:, i] for i, k in enumerate(names)}


def independent_l1(csv_path, scene_path, x_shift=X_SHIFT):
    """SPEC.md §6 L1 of N, n, v, P of one grid file against the exact cell averages of
    relsph_exact.riemann_profile (cell_average=True: edges halfway between centres, the end
    cells mirrored), weights = cell widths. Written from the definitions, not from relsph score."""
    import relsph_exact
    sc = read_scene(scene_path)
    d = read_csv(csv_path)
    x = d["x1v"] + x_shift
    ref = relsph_exact.riemann_profile(list(sc["left"]), list(sc["right"]), sc["gamma"], sc["t_end"], x,
                                       x0=sc["x0"], cell_average=True)
    edges = np.empty(len(x) + 1)
    edges[1:-1] = 0.5 * (x[:-1] + x[1:])
    edges[0] = max(sc["domain"][0], x[0] - (edges[1] - x[0]))
    edges[-1] = min(sc["domain"][1], x[-1] + (x[-1] - edges[-2]))
    dx = np.diff(edges)
    values = {"N": d["W"] * d["rho"], "n": d["rho"], "v": d["vx"], "P": d["press"]}
    refs = {"N": np.asarray(ref["N"]), "n": np.asarray(ref["rho"]), "v": np.asarray(ref["vx"]),
            "P": np.asarray(ref["p"])}
    return {f: float(np.sum(dx * np.abs(values[f] - refs[f])) / np.sum(dx)) for f in FIELDS}


def score(relsph, scene_path, csvs, walls, report_dir, label=LABEL, report=False):
    """Run `relsph score` on the files (one per resolution) and return metrics["external"]."""
    cmd = [str(relsph), "score", str(scene_path)]
    for c in csvs:
        cmd += ["--input", str(c)]
    cmd += ["--columns", COLUMNS, "--x-shift", repr(X_SHIFT), "--kind", "grid", "--label", label]
    if walls:
        cmd += ["--wall-seconds", ",".join(repr(float(w)) for w in walls)]
    cmd += ["--report", str(report_dir)]
    if not report:
        cmd += ["--no-report"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
    metrics = json.loads((Path(report_dir) / "metrics.json").read_text())
    return metrics["external"], cmd, p.stdout


def relative_difference(a, b):
    return abs(a - b) / max(abs(b), 1e-300)
