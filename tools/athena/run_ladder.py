#!/usr/bin/env python3
"""Run Athena++ on the relsph scenes' ladders, time each run, convert the final tables to CSV.

usage: run_ladder.py ATHENA_BINARY OUT_DIR [--repeats 3] [--problems shocktube_mild,blast_strong]
                     [--resolutions 400,800,1600,3200]

For each problem P and resolution N: `ATHENA -i verification/external/athena/athinput.P
mesh/nx1=N` in a fresh directory OUT_DIR/P_N/run_K (K = 1..repeats), whole-process wall time
measured around the process (time.perf_counter), with its CPU time
(user + system, getrusage) and the 1-minute load average after it; the final table of the last run is converted
by tab_to_csv.py to OUT_DIR/P_N.csv. OUT_DIR/timings.json holds every wall and CPU time, their medians,
the load averages, the cycle count and the command line.
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SOURCE = HERE.parent.parent
INPUTS = SOURCE / "verification/external/athena"


def option(args, name, default):
    if name in args:
        k = args.index(name)
        value = args[k + 1]
        del args[k:k + 2]
        return value
    return default


def main(argv):
    args = list(argv)
    repeats = int(option(args, "--repeats", "3"))
    problems = option(args, "--problems", "shocktube_mild,blast_strong").split(",")
    resolutions = [int(n) for n in option(args, "--resolutions", "400,800,1600,3200").split(",")]
    if len(args) != 2:
        sys.exit("usage: run_ladder.py ATHENA_BINARY OUT_DIR [--repeats R] [--problems a,b] [--resolutions n,...]")
    athena, out = Path(args[0]).resolve(), Path(args[1]).resolve()
    out.mkdir(parents=True, exist_ok=True)
    timings = {}
    for p in problems:
        inp = INPUTS / f"athinput.{p}"
        for n in resolutions:
            walls, cpus, loads = [], [], []
            for k in range(1, repeats + 1):
                d = out / f"{p}_{n}" / f"run_{k}"
                d.mkdir(parents=True, exist_ok=True)
                for f in d.glob("*.tab"):
                    f.unlink()
                cmd = [str(athena), "-i", str(inp), f"mesh/nx1={n}"]
                with open(d / "stdout.txt", "w") as so:
                    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
                    t0 = time.perf_counter()
                    rc = subprocess.run(cmd, cwd=d, stdout=so, stderr=subprocess.STDOUT).returncode
                    walls.append(time.perf_counter() - t0)
                    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
                    cpus.append((c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime))
                    loads.append(os.getloadavg()[0])
                if rc != 0:
                    sys.exit(f"run_ladder: {' '.join(cmd)} in {d} exited {rc}")
            tabs = sorted(d.glob(f"{p}.block0.out1.*.tab"))
            if not tabs:
                sys.exit(f"run_ladder: no table in {d}")
            final = tabs[-1]
            csv = out / f"{p}_{n}.csv"
            subprocess.run([sys.executable, str(HERE / "tab_to_csv.py"), str(final), str(csv), "--time", "0.4"],
                           check=True)
            cycle = int(final.read_text().split("cycle=")[1].split()[0])
            timings[f"{p}_{n}"] = {"problem": p, "cells": n, "wall_seconds": walls,
                                   "median_wall_seconds": statistics.median(walls), "cpu_seconds": cpus,
                                   "median_cpu_seconds": statistics.median(cpus), "load_average_1min": loads,
                                   "cycles": cycle,
                                   "command": " ".join(["athena", "-i", f"athinput.{p}", f"mesh/nx1={n}"]),
                                   "table": final.name}
            print(f"{p} {n}: cycles {cycle}, wall {', '.join(f'{w:.3f}' for w in walls)} s, median "
                  f"{statistics.median(walls):.3f} s (cpu median {statistics.median(cpus):.3f} s, load {max(loads):.1f})", flush=True)
    (out / "timings.json").write_text(json.dumps(timings, indent=1) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
