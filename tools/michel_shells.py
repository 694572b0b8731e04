#!/usr/bin/env python3
"""Where a Michel run's error lies: its mean over radial bins (a profile) against its scatter
within each bin (noise), for n, P and the radial four-velocity u^r, and the velocity across the
flow.

Reads `final.h5` files that `relsph run` or `relsph verify` wrote for a Michel scene about a hole at
rest (`metric.type = "kerr_schild"`, spin 0) and compares each SPH particle with the exact flow of
`exact/michel.hpp` through the Python module `relsph_exact` (build/release/python). At the
resolution R of the scene a bin of width about 8/R M holds about one shell (a fixed-width bin
can split one). Means and scatters are over particles, unweighted (the harness's L1 weights
each particle by its volume).

Run with Debian's interpreter:
    PYTHONPATH=build/release/python /usr/bin/python3 tools/michel_shells.py \
        --width 0.5 report/runs/michel_accretion_3d/14/final.h5
"""
import argparse
import tomllib

import h5py
import numpy as np
import relsph_exact


def radial_four_velocity(x, v, mass):
    """u^r = u^t (x.v)/r in Kerr-Schild coordinates of a hole at rest with spin 0 (g = eta + f l l,
    f = 2M/r, l = (1, x/r)), and the speed across the radius times u^t."""
    r = np.linalg.norm(x, axis=1)
    radial = (x * v).sum(axis=1) / r
    l_dot_v = 1.0 + radial
    norm = -1.0 + (v * v).sum(axis=1) + 2.0 * mass / r * l_dot_v**2
    ut = np.sqrt(-1.0 / norm)
    across = v - (radial / r)[:, None] * x
    return r, ut * radial, ut * np.linalg.norm(across, axis=1)


def report(path, lo, hi, width):
    with h5py.File(path, "r") as f:
        text = f.attrs.get("scene")
        if text is None:
            raise SystemExit(f"{path}: no 'scene' attribute (not written by relsph)")
        scene = tomllib.loads(text.decode() if isinstance(text, bytes) else str(text))
        metric = scene.get("metric", {})
        initial = scene.get("initial", {})
        if metric.get("type") != "kerr_schild" or metric.get("spin", 0.0) != 0.0 \
                or initial.get("type") != "michel":
            raise SystemExit(f"{path}: not a Michel scene about a hole at rest "
                             "(initial.type = michel, metric.type = kerr_schild, spin 0)")
        gamma = scene.get("physics", {}).get("gamma", 5.0 / 3.0)
        if isinstance(gamma, str):
            num, _, den = gamma.partition("/")
            gamma = float(num) / float(den or 1)
        mass = metric.get("mass", 1.0)
        # sonic_radius and K are required keys of a Michel scene; gamma and mass have defaults.
        flow = relsph_exact.MichelAccretion(gamma, initial["sonic_radius"], initial["K"], mass)
        p = f["particles"]
        live = p["frozen"][:] == 0
        x, v = p["x"][:][live], p["v"][:][live]
        n, pressure = p["n"][:][live], p["P"][:][live]
        time = f.attrs["time"]
    r, ur, across = radial_four_velocity(x, v, mass)
    exact = flow.at(r)
    dn = n / exact["n"] - 1.0
    dp = pressure / exact["P"] - 1.0
    du = ur / exact["ur"] - 1.0
    inside = (r >= lo) & (r < hi)
    print(f"{path}: t = {time:g}, {inside.sum()} SPH particles in [{lo:g}, {hi:g}) M; "
          f"mean |error| n {np.mean(abs(dn[inside])):.2e}, u^r {np.mean(abs(du[inside])):.2e}")
    print("  r bin            particles  n: mean, scatter       P: mean, scatter       "
          "u^r: mean, scatter     across/|u^r|")
    for a in np.arange(lo, hi - 1e-12, width):
        b = min(a + width, hi)
        m = (r >= a) & (r < b)
        if not m.any():
            continue
        print(f"  [{a:6.2f}, {b:6.2f})  {m.sum():9d}  {dn[m].mean():+.2e} ±{dn[m].std():.1e}"
              f"    {dp[m].mean():+.2e} ±{dp[m].std():.1e}    {du[m].mean():+.2e} ±{du[m].std():.1e}"
              f"    {np.mean(across[m] / abs(exact['ur'][m])):.1e}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="+")
    parser.add_argument("--region", type=float, nargs=2, default=[6.0, 12.0], metavar=("LO", "HI"))
    parser.add_argument("--width", type=float, default=0.5, help="bin width in M")
    args = parser.parse_args()
    for path in args.files:
        report(path, args.region[0], args.region[1], args.width)


if __name__ == "__main__":
    main()
