#!/usr/bin/env python3
"""The exact curves of the report's figure shocktube_mild_profiles.png (Marti & Mueller 2003,
problem 1: Gamma = 5/3, (n, P, v) = (10, 40/3, 0) | (1, 1e-6, 0) at x0 = 0.5, t = 0.4) computed
with the Python module relsph_exact, in the report's panels N, v, P, u.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/shocktube_mild_exact.py \
        [--report REPORT_DIR] [--out shocktube_mild_exact.png]

With --report (a directory written by `relsph verify`, e.g. --suite standard --tier quick
--scenes shocktube_mild), the SPH particles of its finest run are drawn too, and the exact curve
is compared with the report's own reference profile (profiles/shocktube_mild_reference.csv).
"""
import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import relsph_exact  # noqa: E402

GAMMA = 5.0 / 3.0
LEFT, RIGHT = (10.0, 40.0 / 3.0, 0.0), (1.0, 1e-6, 0.0)
T = 0.4


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--report", type=Path, help="a relsph verify report directory")
    ap.add_argument("--out", type=Path, default=Path("shocktube_mild_exact.png"))
    args = ap.parse_args()

    # The report's reference grid: 4000 points on [0, 1] (verification/src/profiles.cpp).
    x = (np.arange(4000) + 0.5) / 4000
    s = relsph_exact.riemann_profile(LEFT, RIGHT, GAMMA, T, x, x0=0.5)
    exact = {"N": s["N"], "v": s["vx"], "P": s["p"], "u": s["p"] / ((GAMMA - 1.0) * s["rho"])}
    star = relsph_exact.riemann_star(LEFT, RIGHT, GAMMA)
    print(f"p* = {star['p_star']:.7f}, v* = {star['v_star']:.7f}, "
          f"shock speed = {star['waves'][1]['speed']:.6f}")

    particles = None
    if args.report:
        metrics = json.loads((args.report / "metrics.json").read_text())
        scene = metrics["scenes"].get("shocktube_mild")
        if scene is None:
            sys.exit(f"{args.report}/metrics.json has no scene shocktube_mild")
        ref = np.genfromtxt(args.report / scene["reference_profile"], delimiter=",", names=True)
        for field, mine in (("N", exact["N"]), ("v", exact["v"]), ("P", exact["P"])):
            # The report writes 12 significant digits.
            dev = np.max(np.abs(mine - ref[field]) / np.maximum(np.abs(ref[field]), 1e-300))
            print(f"{field}: largest relative difference to the report's reference {dev:.1e}")
            if dev > 1e-11:
                sys.exit(f"{field} differs from the report's reference profile by {dev:.1e}")
        runs = [r for r in scene["runs"] if "profile" in r and "error" not in r]
        if runs:
            particles = (runs[-1]["particles"],
                         np.genfromtxt(args.report / runs[-1]["profile"], delimiter=",", names=True))

    labels = {"N": "computing-frame density $N$", "v": "velocity $v$", "P": "pressure $P$",
              "u": "specific internal energy $u$"}
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    for ax, field in zip(axes.flat, ("N", "v", "P", "u")):
        if particles is not None:
            n, d = particles
            live = d["frozen"] == 0
            ax.plot(d["x"][live], d[field][live], ".", ms=1.8, color="tab:blue",
                    label=f"SPH, {n} particles")
        ax.plot(x, exact[field], "k-", lw=0.9, label="exact (relsph_exact)")
        ax.set_xlabel("$x$")
        ax.set_ylabel(labels[field])
        if field in ("P", "u"):
            ax.set_yscale("log")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"shocktube_mild (Marti & Mueller problem 1) at t = {T}", fontsize=11)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
