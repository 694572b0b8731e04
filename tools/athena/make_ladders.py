#!/usr/bin/env python3
"""Score the committed Athena++ CSV files with `relsph score`, check them against the
independent Python L1, and write verification/external/athena/athena_ladders.json.

usage: make_ladders.py --relsph BIN --timings TIMINGS.json [--provenance PROVENANCE.json]
                       [--report-root DIR]

TIMINGS.json: run_ladder.py's wall times (median of the repeats is the run's wall time).
PROVENANCE.json: the fields of the "provenance" object (Athena++ commit, configure line,
compiler, machine, ...), copied as they are; by default those of the existing
athena_ladders.json. --report-root DIR: also write relsph score's
report of each scene to DIR/SCENE. Needs PYTHONPATH=BUILD/python (relsph_exact).
"""
import json
import statistics
import sys
from pathlib import Path

import athena_ladders as al

SCENES = ["shocktube_mild", "blast_strong"]
RESOLUTIONS = [400, 800, 1600, 3200]


def option(args, name, default=None):
    if name in args:
        return args[args.index(name) + 1]
    return default


def main(argv):
    relsph = option(argv, "--relsph")
    timings = json.loads(Path(option(argv, "--timings")).read_text())
    if option(argv, "--provenance"):
        provenance = json.loads(Path(option(argv, "--provenance")).read_text())
    else:  # the provenance of the ladders file being rewritten
        provenance = json.loads((al.DATA / "athena_ladders.json").read_text())["provenance"]
    report_root = option(argv, "--report-root")
    out = {"format": "relsph external ladders, version 1",
           "code": "Athena++",
           "label": "Athena++ (HLLC+PLM, data file)",
           "provenance": provenance,
           "ladders": {}}
    worst = 0.0
    for name in SCENES:
        scene = al.SOURCE / "verification/scenes" / f"{name}.toml"
        files = [f"{name}_{n}.csv" for n in RESOLUTIONS]
        walls = [timings[f"{name}_{n}"]["median_wall_seconds"] for n in RESOLUTIONS]
        rdir = Path(report_root) / name if report_root else Path("/tmp") / f"athena_ladder_{name}"
        ext, _cmd, text = al.score(relsph, scene, [al.DATA / f for f in files], walls, rdir,
                                  report=bool(report_root))
        print(text)
        runs = []
        for n, f, w in zip(RESOLUTIONS, files, walls):
            r = next(r for r in ext["runs"] if r["resolution"] == n)
            ind = al.independent_l1(al.DATA / f, scene)
            diff = {k: al.relative_difference(ind[k], r["L1"][k]) for k in al.FIELDS}
            worst = max(worst, max(diff.values()))
            t = timings[f"{name}_{n}"]
            runs.append({"cells": n, "file": f, "L1": {k: r["L1"][k] for k in al.FIELDS},
                         "L1_relative": {k: r["L1_relative"][k] for k in al.FIELDS},
                         "L1_python": ind, "wall_seconds": w, "wall_seconds_runs": t["wall_seconds"],
                         "cpu_seconds": t.get("median_cpu_seconds"), "cpu_seconds_runs": t.get("cpu_seconds"),
                         "load_average_1min": t.get("load_average_1min"),
                         "cycles": t["cycles"], "athena_command": t["command"]})
            print(f"{name} {n}: L1(n) score {r['L1']['n']:.15e} python {ind['n']:.15e} "
                  f"(largest relative difference over N, n, v, P: {max(diff.values()):.3g})")
        score_command = (f"relsph score verification/scenes/{name}.toml "
                         + " ".join(f"--input verification/external/athena/{f}" for f in files)
                         + f" --columns {al.COLUMNS} --x-shift {al.X_SHIFT!r} --kind grid --label {al.LABEL}"
                         + " --wall-seconds " + ",".join(repr(w) for w in walls) + " --report DIR")
        out["ladders"][name] = {
            "scene_file": f"verification/scenes/{name}.toml",
            "scene_hash": ext["scene_hash"],
            "time": ext.get("time", None),
            "kind": "grid", "columns": al.COLUMNS, "x_shift": al.X_SHIFT,
            "runs": runs,
            "order": {k: ext["order"][k] for k in al.FIELDS},
            "pairwise_order": {k: ext["pairwise_order"][k] for k in al.FIELDS},
            "time_to_error": ext.get("time_to_error", {}),
            "score_command": score_command,
        }
    print(f"largest relative difference relsph score against Python: {worst:.3g}")
    if worst > 1e-9:
        sys.exit("make_ladders: relsph score and the Python L1 disagree beyond 1e-9")
    path = al.DATA / "athena_ladders.json"
    path.write_text(json.dumps(out, indent=1, allow_nan=False) + "\n")
    print(f"make_ladders: {path}")


if __name__ == "__main__":
    main(sys.argv[1:])
