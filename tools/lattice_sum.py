#!/usr/bin/env python3
"""The SPH density sum over a stretched lattice: the error a fixed eta leaves at every resolution.

A model of the Michel scene's shells (README, "Michel accretion"): hexagonal layers (the Fibonacci
points of a shell are locally close to hexagonal) stacked with a spacing `aspect` times the side
of a square of the same area, either on top of each other (AA, the shells aligned) or shifted by
thirds of a cell (ABC). The kernels are the solver's M4 and Wendland C4 in 3-D
(solver/include/relsph/solver/kernels.hpp, support 2h), with h = eta (nu / N)^(1/3) iterated to
consistency as the solver does. The printed number is N V - 1, V the volume per particle: it does
not depend on the spacing, so on a lattice whose aspect varies along a flow it is an error that
no resolution removes at fixed eta, and its gradient is a force error of the same kind.

Run with Debian's interpreter: /usr/bin/python3 tools/lattice_sum.py
"""
import argparse

import numpy as np


def m4(q):
    w = np.where(q < 1.0, 1.0 - 1.5 * q**2 + 0.75 * q**3,
                 np.where(q < 2.0, 0.25 * (2.0 - q) ** 3, 0.0))
    return w / np.pi


def wendland_c4(q):
    s = 0.5 * q
    t = np.clip(1.0 - s, 0.0, None)
    return 495.0 / (256.0 * np.pi) * t**6 * (1.0 + 6.0 * s + 35.0 / 3.0 * s * s)


KERNELS = {"m4": m4, "wendland-c4": wendland_c4}
STACK_SHIFTS = {
    "AA": [(0.0, 0.0)],
    "ABC": [(0.0, 0.0), (0.5, np.sqrt(3.0) / 6.0), (1.0, np.sqrt(3.0) / 3.0)],
}


def lattice(aspect, stack, reach=8, layers=40):
    """Points of the stretched hexagonal lattice (side 1) about the origin, and the cell volume."""
    spacing = aspect * np.sqrt(np.sqrt(3.0) / 2.0)
    i, j = np.meshgrid(np.arange(-reach, reach + 1), np.arange(-reach, reach + 1))
    x0 = (i + 0.5 * j).ravel()
    y0 = (j * np.sqrt(3.0) / 2.0).ravel()
    shifts = STACK_SHIFTS[stack]
    points = []
    for k in range(-layers, layers + 1):
        dx, dy = shifts[k % len(shifts)]
        points.append(np.column_stack([x0 + dx, y0 + dy, np.full(x0.size, k * spacing)]))
    return np.vstack(points), np.sqrt(3.0) / 2.0 * spacing


def density_error(kernel, eta, aspect, stack):
    points, volume = lattice(aspect, stack)
    r = np.linalg.norm(points, axis=1)
    n = 1.0 / volume
    for _ in range(40):
        h = eta * (1.0 / n) ** (1.0 / 3.0)
        n = np.sum(kernel(r / h)) / h**3
    return n * volume - 1.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--eta", type=float, nargs="+", default=[1.2, 1.5, 1.8, 2.1, 2.4])
    parser.add_argument("--aspect", type=float, nargs="+", default=[0.4, 0.7, 1.0, 1.4, 2.0])
    args = parser.parse_args()
    print("kernel       stack  eta   " + "  ".join(f"aspect {a:<4g}" for a in args.aspect)
          + "   spread")
    for name, kernel in KERNELS.items():
        for stack in STACK_SHIFTS:
            for eta in args.eta:
                errors = [density_error(kernel, eta, a, stack) for a in args.aspect]
                print(f"{name:<12} {stack:<6} {eta:<5g} "
                      + "  ".join(f"{e:+.2e}   " for e in errors)
                      + f"  {max(errors) - min(errors):.1e}")


if __name__ == "__main__":
    main()
