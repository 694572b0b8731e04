#!/usr/bin/env python3
"""relsph score reproduces the Athena++ ladders documented in verification/external/athena.

For each scene of athena_ladders.json: `relsph score` on the committed CSV files (the columns,
shift and wall times recorded there) must give every L1 (N, n, v, P) at every resolution equal
to the recorded value to 1e-9 relative, and the fitted orders too; the L1 computed independently
in Python (relsph_exact.riemann_profile with cell averages, tools/athena/athena_ladders.py) must
equal them to 1e-9 relative when the module can be imported (required with --require-python).
A control perturbs one density value of a copy of the finest file by 1e-6 and checks that the
comparison detects it, so a comparison that always passes cannot go unnoticed.

usage: test_athena_ladders.py --relsph BIN --work DIR [--csv-dir DIR] [--require-python]
"""
import json
import shutil
import sys
from pathlib import Path

SOURCE = Path(__file__).resolve().parent.parent.parent
sys.path.insert(0, str(SOURCE / "tools/athena"))
import athena_ladders as al  # noqa: E402

TOL = 1e-9


def option(args, name, default=None):
    if name in args:
        return args[args.index(name) + 1]
    return default


def compare(name, got, want, failures):
    d = al.relative_difference(got, want)
    ok = d <= TOL
    if not ok:
        failures.append(f"{name}: {got!r} against {want!r} (relative difference {d:.3g} > {TOL:g})")
    return d


def main(argv):
    relsph = option(argv, "--relsph")
    work = option(argv, "--work")
    if not relsph or not work:
        sys.exit("usage: test_athena_ladders.py --relsph BIN --work DIR [--csv-dir DIR] [--require-python]")
    work = Path(work)
    csv_dir = Path(option(argv, "--csv-dir", str(al.DATA)))
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    ladders = json.loads((al.DATA / "athena_ladders.json").read_text())["ladders"]
    try:
        import relsph_exact  # noqa: F401
        python = True
    except ImportError as e:
        if "--require-python" in argv:
            sys.exit(f"FAIL: the relsph_exact module cannot be imported ({e}); PYTHONPATH=BUILD/python")
        print(f"note: relsph_exact not importable ({e}): no independent Python check")
        python = False
    failures = []
    worst_score = worst_python = 0.0
    if not ladders:
        failures.append("athena_ladders.json holds no ladder")
    for scene_name, ladder in ladders.items():
        scene = SOURCE / ladder["scene_file"]
        runs = ladder["runs"]
        csvs = [csv_dir / r["file"] for r in runs]
        ext, _cmd, _out = al.score(relsph, scene, csvs, [r["wall_seconds"] for r in runs], work / scene_name)
        scored = {r["resolution"]: r for r in ext["runs"]}
        for r in runs:
            got = scored.get(r["cells"])
            if got is None:
                failures.append(f"{scene_name}: relsph score has no run at {r['cells']} cells")
                continue
            for f in al.FIELDS:
                d = compare(f"{scene_name} {r['cells']} L1({f}) relsph score", got["L1"][f], r["L1"][f], failures)
                worst_score = max(worst_score, d)
                if python:
                    ind = al.independent_l1(csv_dir / r["file"], scene)
                    d = compare(f"{scene_name} {r['cells']} L1({f}) Python", ind[f], r["L1"][f], failures)
                    worst_python = max(worst_python, d)
            print(f"{scene_name} {r['cells']}: L1(n) relsph score {got['L1']['n']:.12e}, recorded {r['L1']['n']:.12e}")
        for f in al.FIELDS:
            compare(f"{scene_name} order({f})", ext["order"][f], ladder["order"][f], failures)
    print(f"largest relative difference from athena_ladders.json: relsph score {worst_score:.3g}"
          + (f", Python {worst_python:.3g}" if python else ""))

    # Control: one density value of the finest file of the first ladder, changed by 1e-6.
    scene_name, ladder = next(iter(ladders.items()))
    finest = ladder["runs"][-1]
    lines = (csv_dir / finest["file"]).read_text().splitlines()
    header = next(k for k, line in enumerate(lines) if not line.startswith("#"))
    names = lines[header].split(",")
    row = header + 1 + len(lines[header + 1:]) // 2
    cells = lines[row].split(",")
    cells[names.index("rho")] = repr(float(cells[names.index("rho")]) * (1.0 + 1e-6))
    lines[row] = ",".join(cells)
    perturbed = work / "control" / finest["file"]
    perturbed.parent.mkdir(parents=True)
    perturbed.write_text("\n".join(lines) + "\n")
    ext, _cmd, _out = al.score(relsph, SOURCE / ladder["scene_file"], [perturbed], None, work / "control_score")
    d = al.relative_difference(ext["runs"][0]["L1"]["n"], finest["L1"]["n"])
    if d <= TOL:
        failures.append(f"control: a density changed by 1e-6 moved L1(n) by only {d:.3g} relative")
    else:
        print(f"control: one density of {finest['file']} changed by 1e-6 moves L1(n) by {d:.3g} relative: detected")

    if failures:
        print("FAIL:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print("all L1 values and orders equal athena_ladders.json")


if __name__ == "__main__":
    main(sys.argv[1:])
