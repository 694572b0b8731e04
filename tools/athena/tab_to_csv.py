#!/usr/bin/env python3
"""Convert Athena++ 1-D formatted-table output (file_type = tab, variable = prim) to CSV for
`relsph score`.

Athena++'s special-relativistic primitive velocities are the spatial components of the
four-velocity, u^i = W v^i (src/eos/adiabatic_hydro_sr.cpp of Athena++); the column `vel1` is
therefore copied as it is and two columns are added: `vx` = u/sqrt(1 + u^2), the three-velocity
dx/dt that relsph measures, and `W` = sqrt(1 + u^2), the Lorentz factor (with vel2 = vel3 = 0).

usage: tab_to_csv.py IN.tab OUT.csv [--time T]

The header line of the CSV names the columns: x1v, rho, press, vel1, vx, W. Two comment lines
(starting with '#') before it give the source file and its time; `relsph score` skips them.
With --time T the file's time must equal T to the 6 digits Athena++ prints (exit 2 otherwise).
"""
import math
import re
import sys
from pathlib import Path


def fail(msg):
    print(f"tab_to_csv: {msg}", file=sys.stderr)
    sys.exit(2)


def read_tab(path):
    lines = Path(path).read_text().splitlines()
    if len(lines) < 3 or not lines[0].startswith("# Athena++ data at time="):
        fail(f"{path}: not an Athena++ formatted table (first line: {lines[0] if lines else ''!r})")
    m = re.search(r"time=(\S+)\s+cycle=(\d+)\s+variables=(\S+)", lines[0])
    if not m:
        fail(f"{path}: line 1: no time, cycle and variables in {lines[0]!r}")
    time, cycle, variables = float(m.group(1)), int(m.group(2)), m.group(3)
    names = lines[1].lstrip("#").split()
    for need in ("x1v", "rho", "press", "vel1", "vel2", "vel3"):
        if need not in names:
            fail(f"{path}: line 2: no column {need!r} (columns: {' '.join(names)})")
    rows = []
    for k, line in enumerate(lines[2:], start=3):
        if not line.strip() or line.startswith("#"):
            continue
        fields = line.split()
        if len(fields) != len(names):
            fail(f"{path}: line {k}: {len(fields)} values for {len(names)} columns")
        row = dict(zip(names, fields))
        vals = {}
        for c in ("x1v", "rho", "press", "vel1", "vel2", "vel3"):
            try:
                vals[c] = float(row[c])
            except ValueError:
                fail(f"{path}: line {k}: column {c}: {row[c]!r} is not a number")
            if not math.isfinite(vals[c]):
                fail(f"{path}: line {k}: column {c}: {row[c]!r} is not finite")
        if vals["vel2"] != 0.0 or vals["vel3"] != 0.0:
            fail(f"{path}: line {k}: vel2 = {row['vel2']}, vel3 = {row['vel3']}: a 1-D problem has none")
        rows.append(vals)
    if not rows:
        fail(f"{path}: no data rows")
    return time, cycle, variables, rows


def main(argv):
    args = list(argv)
    want_time = None
    if "--time" in args:
        k = args.index("--time")
        if k + 1 >= len(args):
            fail("--time needs a value")
        try:
            want_time = float(args[k + 1])
        except ValueError:
            fail(f"--time: {args[k + 1]!r} is not a number")
        del args[k:k + 2]
    if len(args) != 2:
        fail("usage: tab_to_csv.py IN.tab OUT.csv [--time T]")
    src, dst = args
    time, cycle, variables, rows = read_tab(src)
    if variables != "prim":
        fail(f"{src}: variables={variables}, need variables=prim")
    if want_time is not None and abs(time - want_time) > 5e-7 * max(1.0, abs(want_time)):
        fail(f"{src}: time={time:g}, expected {want_time:g}")
    out = [f"# Athena++ {Path(src).name}: time={time:.6e} cycle={cycle} variables={variables}",
           "# vel1 is u^x = W v^x as Athena++ writes it; vx = vel1/sqrt(1+vel1^2), W = sqrt(1+vel1^2)",
           "x1v,rho,press,vel1,vx,W"]
    for r in rows:
        u = r["vel1"]
        w = math.sqrt(1.0 + u * u)
        out.append(",".join(repr(v) for v in (r["x1v"], r["rho"], r["press"], u, u / w, w)))
    tmp = Path(str(dst) + ".tmp")
    tmp.write_text("\n".join(out) + "\n")
    tmp.replace(dst)
    print(f"tab_to_csv: {dst}: {len(rows)} cells, t = {time:.6e}, cycle {cycle}")


if __name__ == "__main__":
    main(sys.argv[1:])
