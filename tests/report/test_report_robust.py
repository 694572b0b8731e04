#!/usr/bin/env python3
"""The report script renders any metrics.json the harness can write.

A real quick ladder of one scene (relsph verify, metrics.json and profiles, no report), then
copies of it broken as a harness can leave them: a failed run (an error, no L1, no wall time),
NaN and null values (JSON NaN literals and nulls), a scene without orders, a time to error that
was not reached (wall_seconds null), a gate without a value; and a scene whose every run failed.
reports/make_report.py must exit 0 on each and write report.md and report.html that name the
failure. On the intact copy, with the Athena++ ladders file given, the work-precision figure and
the report carry the Athena++ points.

usage: test_report_robust.py --relsph BIN --work DIR [--external FILE]
"""
import json
import shutil
import subprocess
import sys
from pathlib import Path

SOURCE = Path(__file__).resolve().parent.parent.parent
SCRIPT = SOURCE / "reports/make_report.py"
SCENE = "shocktube_mild"
ERROR = "numerical failure (test): particle 17 has N = nan"


def option(args, name, default=None):
    if name in args:
        k = args.index(name)
        return args[k + 1]
    return default


def check(cond, what):
    if not cond:
        print(f"FAIL: {what}")
        sys.exit(1)
    print(f"ok: {what}")


def render(report_dir, extra=()):
    p = subprocess.run([sys.executable, str(SCRIPT), str(report_dir), *extra], capture_output=True, text=True)
    print(p.stdout.strip())
    if p.returncode != 0:
        print(p.stderr)
    return p


def copy_run(base, name):
    d = base.parent / name
    if d.exists():
        shutil.rmtree(d)
    shutil.copytree(base, d)
    return d


def main(argv):
    relsph = option(argv, "--relsph")
    work = Path(option(argv, "--work"))
    external = option(argv, "--external")
    if not relsph or not option(argv, "--work"):
        sys.exit("usage: test_report_robust.py --relsph BIN --work DIR [--external FILE]")
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    base = work / "base"
    p = subprocess.run([relsph, "verify", "--suite", "standard", "--tier", "quick", "--scenes", SCENE, "--jobs", "2",
                        "--no-progress", "--no-report", "--report", str(base)], capture_output=True, text=True)
    # Exit 1 (a failed gate) still writes the metrics; anything else is an error of the set-up.
    if p.returncode not in (0, 1) or not (base / "metrics.json").is_file():
        print(p.stdout, p.stderr)
        sys.exit(f"set-up: relsph verify exited {p.returncode} without metrics.json")
    metrics = json.loads((base / "metrics.json").read_text())
    runs = metrics["scenes"][SCENE]["runs"]
    check(len(runs) >= 3 and all("L1" in r for r in runs), f"the quick ladder of {SCENE} has {len(runs)} measured runs")

    # 1. Intact, with the Athena++ ladders: the overlay is drawn and tabulated.
    intact = copy_run(base, "intact")
    extra = ["--external", external] if external else []
    p = render(intact, extra)
    check(p.returncode == 0, "intact metrics: exit 0")
    check((intact / "figures/work_precision.png").is_file(), "intact metrics: work_precision.png written")
    if external:
        md = (intact / "report.md").read_text()
        label = json.loads(Path(external).read_text())["label"]
        check(f"{label}: {SCENE}" in (intact / "report.html").read_text() or label in md,
              f"intact metrics: the report names '{label}'")
        check(f"| {SCENE} | {label} | 400 |" in md, "intact metrics: the external points are tabulated")

    # 2. Broken as a harness can leave it.
    broken = copy_run(base, "broken")
    m = json.loads((broken / "metrics.json").read_text())
    scene = m["scenes"][SCENE]
    r0 = scene["runs"][0]
    for k in ("L1", "L1_relative", "wall_seconds", "steps", "conservation", "profile", "time"):
        r0.pop(k, None)
    r0["error"] = ERROR
    r1 = scene["runs"][1]
    r1["L1"]["n"] = None
    r1["L1"]["P"] = float("nan")
    r1["wall_seconds"] = None
    r1["conservation"]["energy"] = float("nan")
    scene["runs"][2]["L1"]["v"] = float("inf")
    scene.pop("order", None)
    scene.pop("pairwise_order", None)
    scene["time_to_error"] = {"n": {"target": 0.01, "wall_seconds": None, "particles": None, "extrapolated": False}}
    if scene.get("gates"):
        scene["gates"][0]["value"] = None
        scene["gates"][0]["pass"] = False
    scene["verification_pass"] = False
    m["wall_seconds"] = float("nan")
    m["pass"] = False
    m["failures"] = (m.get("failures") or []) + [f"{SCENE}: run at 200 particles failed"]
    (broken / "metrics.json").write_text(json.dumps(m, indent=1))  # NaN and Infinity literals
    check("NaN" in (broken / "metrics.json").read_text(), "broken metrics hold NaN literals")
    p = render(broken, extra)
    check(p.returncode == 0, "broken metrics: exit 0")
    for page in ("report.md", "report.html"):
        text = (broken / page).read_text()
        check(ERROR in text, f"broken metrics: {page} names the failed run's error")
        check("Failed runs" in text, f"broken metrics: {page} lists the failed runs")
        check("not reached" in text, f"broken metrics: {page} says the time to error was not reached")
        check("No convergence orders" in text, f"broken metrics: {page} says there are no orders")
    check((broken / "figures/work_precision.png").is_file(), "broken metrics: work_precision.png written")

    # 3. Every run failed, the harness's nulls (as nlohmann::json writes NaN), empty orders.
    allfail = copy_run(base, "all_failed")
    m = json.loads((allfail / "metrics.json").read_text())
    scene = m["scenes"][SCENE]
    scene["runs"] = [{"particles": r["particles"], "cached": False, "error": ERROR} for r in scene["runs"]]
    scene["order"] = {}
    scene["pairwise_order"] = {}
    scene["time_to_error"] = {}
    scene.pop("reference_profile", None)
    m["scaling"] = {"scene": SCENE, "dimension": 1, "exponent": None,
                    "points": [{"particles": 100, "steps": 10, "seconds_per_step": None,
                                "particle_updates_per_second": None}]}
    m["wall_seconds"] = None
    (allfail / "metrics.json").write_text(json.dumps(m, indent=1, allow_nan=False))
    p = render(allfail, extra)
    check(p.returncode == 0, "all runs failed: exit 0")
    for page in ("report.md", "report.html"):
        text = (allfail / page).read_text()
        check(text.count(ERROR) >= 2 * len(scene["runs"]), f"all runs failed: {page} names every failed run")

    # 4. relsph score's report (score_report.py) when the scored ladder does not reach its target:
    # two Athena++ files of the mild tube end at 800 cells, L1(n) = 1e-2 needs about 1600.
    if external:
        athena = Path(external).parent
        scene_file = athena.parents[1] / "scenes" / f"{SCENE}.toml"
        scored = work / "scored"
        p = subprocess.run([relsph, "score", str(scene_file), "--input", str(athena / f"{SCENE}_400.csv"),
                            "--input", str(athena / f"{SCENE}_800.csv"), "--columns", "x=x1v,rho=rho,p=press,vx=vx,W=W",
                            "--x-shift", "0.5", "--kind", "grid", "--label", "Athena++", "--wall-seconds", "0.05,0.17",
                            "--report", str(scored)], capture_output=True, text=True)
        print(p.stdout.strip(), p.stderr.strip())
        check(p.returncode == 0, f"score with a time to error not reached: exit 0 (got {p.returncode})")
        tte = json.loads((scored / "metrics.json").read_text())["external"]["time_to_error"]["n"]
        check(tte["wall_seconds"] is None and tte["reached"] is False, "score: the time to error is not reached")
        check("not reached" in (scored / "report.md").read_text(), "score: report.md says not reached")


if __name__ == "__main__":
    main(sys.argv[1:])
