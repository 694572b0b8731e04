"""What the report's parts share: reading metrics.json's values and other codes' ladders.

Part of the verification report (make_report.py); numbers only, no figures. Run with Debian's
interpreter (/usr/bin/python3: numpy).
"""
import json
import math
import sys
from pathlib import Path

import numpy as np

FIELDS = ["N", "n", "v", "P"]
LABELS = {"N": "computing-frame density $N$", "n": "rest-frame density $n$",
          "v": "velocity $v$", "P": "pressure $P$", "u": "specific energy $u$"}


def gate_verdict(gate, passed, failed, expected):
    """A gate's verdict; a declared expected failure (a scene beyond a stability limit) is not a FAIL."""
    if gate.get("pass") is True:
        return passed
    return expected if gate.get("expected_failure") else failed


def load_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def num(x):
    """A metrics value as a float: null, a string, a missing value or a bool give NaN."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return float("nan")
    return float(x)


def finite(x):
    return math.isfinite(num(x))


def failed(run):
    return "error" in run or run.get("failed") is True


def measured_runs(scene):
    return [r for r in scene.get("runs", []) if isinstance(r.get("L1"), dict) and not failed(r)]


def orders(scene):
    return scene.get("order") or {}


def tte_text(tte):
    """The time to a target error, or why there is none."""
    if not tte:
        return "–"
    target = fmt(tte.get("target"))
    if not finite(tte.get("wall_seconds")):
        return f"not reached ({target})"
    return f"{num(tte['wall_seconds']):.3g} s to {target}" + (" (extrap.)" if tte.get("extrapolated") else "")


def seconds(x, digits=2):
    return f"{num(x):.{digits}f}" if finite(x) else "–"


def fmt(x):
    if not finite(x):
        return "–"
    return f"{num(x):.3g}"


def gate_value(x):
    return x if isinstance(x, str) else fmt(x)


def failed_runs(metrics):
    """(scene, particles, error) of every failed run."""
    out = []
    for name, scene in metrics.get("scenes", {}).items():
        for r in scene.get("runs", []):
            if failed(r):
                out.append((name, r.get("particles"), str(r.get("error", "failed"))))
    return out


# ---- other codes' ladders (data files) -----------------------------------------------------------

DATA_DIR = Path(__file__).resolve().parent.parent  # the source tree, or <prefix>/share/relsph
DEFAULT_EXTERNAL = [DATA_DIR / "verification/external/athena/athena_ladders.json"]


def load_external(paths):
    """Other codes' ladders: a list of (file, data) from the files that exist; a file that cannot
    be read is reported on stderr and left out (the report never fails on it)."""
    out = []
    for path in paths:
        path = Path(path)
        if not path.is_file():
            continue
        try:
            data = json.loads(path.read_text())
            if not isinstance(data.get("ladders"), dict):
                raise ValueError("no object 'ladders'")
        except (OSError, ValueError) as e:
            print(f"make_report: {path}: not used ({e})", file=sys.stderr)
            continue
        out.append((path, data))
    return out


def external_points(external, scene_name):
    """[(label, file, data, ladder, [(wall, L1(n), cells)])] for one scene, finite points only."""
    out = []
    for path, data in external:
        ladder = data["ladders"].get(scene_name)
        if not isinstance(ladder, dict):
            continue
        pts = [(num(r.get("wall_seconds")), num((r.get("L1") or {}).get("n")), r.get("cells"))
               for r in ladder.get("runs", [])]
        pts = [p for p in pts if math.isfinite(p[0]) and math.isfinite(p[1]) and p[0] > 0 and p[1] > 0]
        if pts:
            out.append((data.get("label", data.get("code", path.stem)), path, data, ladder, pts))
    return out
