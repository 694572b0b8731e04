#!/usr/bin/env python3
"""relsph verification report: figures, report.md and report.html from DIR/metrics.json.

Reads only what the harness wrote (metrics.json and the profile CSVs it lists) and, for the
work-precision figure, other codes' ladders from data files (external_ladders); it never decides
pass or fail. Any metrics.json the harness can write is rendered: failed runs, runs without L1,
scenes without orders, NaN or null values (written "–"), a time to error that was not reached.
Run with Debian's interpreter (/usr/bin/python3: matplotlib, numpy).

usage: make_report.py REPORT_DIR [--external FILE ...] [--no-external]

--external FILE: another code's ladders (the format of verification/external/athena/
athena_ladders.json); by default that file of the data directory this script belongs to
(reports/.. : the source tree, or <prefix>/share/relsph), when it is there.
"""
import html
import json
import math
import sys
from pathlib import Path

from report_common import (DATA_DIR, DEFAULT_EXTERNAL, FIELDS, external_points, failed, failed_runs, fmt,
                           gate_value, gate_verdict, load_external, measured_runs, num, orders,
                           seconds, tte_text)
from report_figures import (convergence_figure, point_figures, profile_figure, scaling_entries,
                            scaling_figure, work_precision_figure)


def summary_rows(metrics):
    rows = []
    for name, scene in metrics.get("scenes", {}).items():
        runs = measured_runs(scene)
        finest = runs[-1] if runs else {}
        drifts = [num((r.get("conservation") or {}).get("energy")) for r in scene.get("runs", [])]
        drift_e = max((d for d in drifts if math.isfinite(d)), default=float("nan"))
        walls = [num(r.get("wall_seconds")) for r in scene.get("runs", [])]
        rows.append({
            "scene": name,
            "finest": finest.get("particles"),
            "L1": {f: finest.get("L1", {}).get(f) for f in FIELDS},
            "order": {f: orders(scene).get(f) for f in FIELDS},
            "drift": drift_e,
            "wall": sum(w for w in walls if math.isfinite(w)),
            "tte": (scene.get("time_to_error") or {}).get("n"),
            "failed_runs": sum(1 for r in scene.get("runs", []) if failed(r)),
            "verification": scene.get("verification_pass", False),
            "regression": scene.get("regression_pass", False),
        })
    return rows


def header_text(metrics):
    return (f"Tier `{metrics.get('tier', '?')}`, revision `{metrics.get('git_revision', '?')}`, build "
            f"`{metrics.get('build_type', '?')}`, {metrics.get('cores', '?')} cores, {metrics.get('jobs', '?')} "
            f"parallel runs, {seconds(metrics.get('wall_seconds'), 1)} s in all.")


def scene_status(r, ok):
    if r["failed_runs"]:
        return f"{'pass' if ok else 'FAIL'} ({r['failed_runs']} failed run{'s' if r['failed_runs'] > 1 else ''})"
    return "pass" if ok else "FAIL"


def run_cells(r):
    """A measured (or unmeasured) run's table cells: particles, steps, wall, L1 per field, drift."""
    l1 = r.get("L1") if isinstance(r.get("L1"), dict) else {}
    steps = r.get("steps")
    return ([str(r.get("particles", "?")), str(steps) if steps is not None else "–", seconds(r.get("wall_seconds"))] +
            [fmt(l1.get(f)) for f in FIELDS] + [fmt((r.get("conservation") or {}).get("energy"))])


def external_rows(metrics, external):
    """(scene, label, path, data, ladder, run) of every other code's run on a scene of the report."""
    rows = []
    for name in metrics.get("scenes", {}):
        for label, path, data, ladder, _pts in external_points(external, name):
            for run in ladder.get("runs", []):
                rows.append((name, label, path, data, ladder, run))
    return rows


def external_note(external_rows_):
    files = []
    for _name, label, path, data, _ladder, _run in external_rows_:
        prov = data.get("provenance") or {}
        try:
            shown = path.resolve().relative_to(DATA_DIR)
        except ValueError:
            shown = path
        text = f"{label}: `{shown}` ({prov.get('code', data.get('code', ''))} {str(prov.get('commit', ''))[:12]})"
        if text not in files:
            files.append(text)
    return ("Squares (dashed, open) in the figure: other codes' ladders of the same scenes from data files, "
            "L1(n) against the whole-process wall time (median of repeated runs, one core): " + "; ".join(files) + ".")


def write_markdown(metrics, rows, figures, out, external=()):
    lines = ["# relsph verification report", "",
             header_text(metrics) + f" Overall: **{'PASS' if metrics.get('pass') else 'FAIL'}**.", "",
             "| scene | finest N | L1(N) | L1(n) | L1(v) | L1(P) | order N | order n | order v | order P | max energy drift | wall [s] | time to L1(n) target | verification | regression |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| " + " | ".join([r["scene"], str(r["finest"]) if r["finest"] is not None else "–"] +
                                       [fmt(r["L1"][f]) for f in FIELDS] +
                                       [fmt(r["order"][f]) for f in FIELDS] +
                                       [fmt(r["drift"]), f"{r['wall']:.1f}", tte_text(r["tte"]),
                                        scene_status(r, r["verification"]).replace("FAIL", "**FAIL**"),
                                        "pass" if r["regression"] else "**FAIL**"]) + " |")
    failed_list = failed_runs(metrics)
    if failed_list:
        lines += ["", "## Failed runs", ""] + [f"- {s} at {n} particles: {e}" for s, n, e in failed_list]
    if metrics.get("failures"):
        lines += ["", "## Failed gates", ""] + [f"- {f}" for f in metrics["failures"]]
    lines += ["", "![work against precision](figures/work_precision.png)", ""]
    ext = external_rows(metrics, external)
    if ext:
        lines += [external_note(ext), "", "| scene | code | cells | L1(N) | L1(n) | L1(v) | L1(P) | wall [s] |",
                  "|---|---|---|---|---|---|---|---|"]
        for name, label, _path, _data, _ladder, run in ext:
            l1 = run.get("L1") or {}
            lines.append(f"| {name} | {label} | {run.get('cells', '?')} | " + " | ".join(fmt(l1.get(f)) for f in FIELDS) +
                         f" | {seconds(run.get('wall_seconds'), 3)} |")
        lines.append("")
    entries = scaling_entries(metrics)
    if entries:
        lines += ["## Cost against particle number", ""]
        for sc in entries:
            lines += [f"{sc.get('scene', '?')} ({sc.get('dimension', 1)}-D), one thread: wall time per step ∝ N^{fmt(sc.get('exponent'))}.", "",
                      "| particles | steps | s per step | particle updates / s |", "|---|---|---|---|"]
            lines += [f"| {p.get('particles')} | {p.get('steps')} | {fmt(p.get('seconds_per_step'))} | {fmt(p.get('particle_updates_per_second'))} |"
                      for p in sc.get("points", [])]
            lines += [""]
        lines += ["![scaling](figures/scaling.png)", ""]
    for name, scene in metrics.get("scenes", {}).items():
        lines += [f"## {name}", "", scene.get("description", ""), "",
                  f"Reference: {scene.get('reference', '?')}. Source: {scene.get('source', '')}.", ""]
        if scene.get("notes"):
            lines += [scene["notes"], ""]
        if not orders(scene) and len(scene.get("runs", [])) > 1 and not scene.get("trajectory_reference"):
            lines += ["No convergence orders" + (" (a run of the ladder failed)." if any(failed(r) for r in scene.get("runs", [])) else "."), ""]
        lines += ["| particles | steps | wall [s] | L1(N) | L1(n) | L1(v) | L1(P) | energy drift | cached |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in scene.get("runs", []):
            if failed(r):
                lines.append(f"| {r.get('particles', '?')} | **failed**: {r.get('error', 'failed')} | | | | | | | |")
                continue
            lines.append("| " + " | ".join(run_cells(r)) + f" | {'yes' if r.get('cached') else 'no'} |")
        gates = scene.get("gates") or []
        if gates:
            lines += ["", "| gate | value | limit | |", "|---|---|---|---|"]
            for g in gates:
                lines.append(f"| {g.get('name', '?')} | {gate_value(g.get('value'))} | {gate_value(g.get('limit'))} | "
                             f"{gate_verdict(g, 'pass', '**FAIL**', 'expected fail')} |")
        for fig in figures.get(name, []):
            lines += ["", f"![{name}](figures/{fig.name})"]
        lines.append("")
    (out / "report.md").write_text("\n".join(lines) + "\n")


def write_html(metrics, rows, figures, out, external=()):
    def table(head, body):
        h = "".join(f"<th>{html.escape(str(c))}</th>" for c in head)
        b = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in body)
        return f"<table><thead><tr>{h}</tr></thead><tbody>{b}</tbody></table>"

    badge = lambda ok: '<span class="pass">pass</span>' if ok else '<span class="fail">FAIL</span>'
    esc = lambda x: html.escape(str(x))
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>relsph verification</title>",
             "<style>body{font-family:sans-serif;max-width:1150px;margin:auto;padding:1em}"
             "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;"
             "font-size:13px;text-align:right}th{background:#eee}.pass{color:#070}.fail{color:#b00;font-weight:bold}"
             "img{max-width:100%}</style></head><body>",
             "<h1>relsph verification report</h1>",
             f"<p>{esc(header_text(metrics)).replace('`', '')} Overall: {badge(metrics.get('pass'))}</p>"]

    def status(r):
        text = badge(r["verification"])
        if r["failed_runs"]:
            text += f" ({r['failed_runs']} failed run{'s' if r['failed_runs'] > 1 else ''})"
        return text

    parts.append(table(["scene", "finest N"] + [f"L1({f})" for f in FIELDS] + [f"order {f}" for f in FIELDS] +
                       ["max energy drift", "wall [s]", "time to L1(n) target", "verification", "regression"],
                       [[esc(r["scene"]), r["finest"] if r["finest"] is not None else "–"] + [fmt(r["L1"][f]) for f in FIELDS] +
                        [fmt(r["order"][f]) for f in FIELDS] +
                        [fmt(r["drift"]), f"{r['wall']:.1f}", esc(tte_text(r["tte"])), status(r),
                         badge(r["regression"])]
                        for r in rows]))
    failed_list = failed_runs(metrics)
    if failed_list:
        parts.append("<h2>Failed runs</h2><ul>" + "".join(f"<li>{esc(s)} at {esc(n)} particles: {esc(e)}</li>"
                                                       for s, n, e in failed_list) + "</ul>")
    if metrics.get("failures"):
        parts.append("<h2>Failed gates</h2><ul>" + "".join(f"<li>{esc(f)}</li>" for f in metrics["failures"]) + "</ul>")
    parts.append("<img src='figures/work_precision.png' alt='work against precision'>")
    ext = external_rows(metrics, external)
    if ext:
        parts.append(f"<p>{esc(external_note(ext)).replace('`', '')}</p>")
        parts.append(table(["scene", "code", "cells"] + [f"L1({f})" for f in FIELDS] + ["wall [s]"],
                           [[esc(name), esc(label), esc(run.get("cells", "?"))] +
                            [fmt((run.get("L1") or {}).get(f)) for f in FIELDS] + [seconds(run.get("wall_seconds"), 3)]
                            for name, label, _path, _data, _ladder, run in ext]))
    entries = scaling_entries(metrics)
    if entries:
        parts.append("<h2>Cost against particle number</h2>")
    for sc in entries:
        parts.append(f"<p>{esc(sc.get('scene', '?'))} ({sc.get('dimension', 1)}-D), one thread: "
                     f"wall time per step ∝ N<sup>{fmt(sc.get('exponent'))}</sup>.</p>")
        parts.append(table(["particles", "steps", "s per step", "particle updates / s"],
                           [[esc(p.get("particles")), esc(p.get("steps")), fmt(p.get("seconds_per_step")),
                             fmt(p.get("particle_updates_per_second"))] for p in sc.get("points", [])]))
    if entries:
        parts.append("<img src='figures/scaling.png' alt='scaling'>")
    for name, scene in metrics.get("scenes", {}).items():
        parts.append(f"<h2>{esc(name)}</h2><p>{esc(scene.get('description', ''))}</p>"
                     f"<p>Reference: {esc(scene.get('reference', '?'))}. {esc(scene.get('notes', ''))}</p>")
        if not orders(scene) and len(scene.get("runs", [])) > 1 and not scene.get("trajectory_reference"):
            parts.append("<p>No convergence orders" + (" (a run of the ladder failed)." if any(
                failed(r) for r in scene.get("runs", [])) else ".") + "</p>")
        body = []
        for r in scene.get("runs", []):
            if failed(r):
                body.append([esc(r.get("particles", "?")), '<span class="fail">failed</span>',
                             esc(r.get("error", "failed")), "", "", "", "", ""])
                continue
            body.append([esc(c) for c in run_cells(r)])
        parts.append(table(["particles", "steps", "wall [s]"] + [f"L1({f})" for f in FIELDS] + ["energy drift"], body))
        if scene.get("gates"):
            parts.append(table(["gate", "value", "limit", ""],
                               [[esc(g.get("name", "?")), esc(gate_value(g.get("value"))), esc(gate_value(g.get("limit"))),
                                 gate_verdict(g, '<span class="pass">pass</span>', '<span class="fail">FAIL</span>',
                                              '<span class="pass">expected fail</span>')]
                                for g in scene["gates"]]))
        for fig in figures.get(name, []):
            parts.append(f"<img src='figures/{fig.name}' alt='{esc(name)}'>")
    parts.append("</body></html>")
    (out / "report.html").write_text("\n".join(parts))


def main(root: Path, external_paths=None) -> None:
    metrics = json.loads((root / "metrics.json").read_text())
    if "external" in metrics:  # relsph score: another code's ladder (score_report.py)
        import score_report
        score_report.main(root, metrics)
        return
    external = load_external(DEFAULT_EXTERNAL if external_paths is None else external_paths)
    out = root / "figures"
    out.mkdir(exist_ok=True)
    figures = {}
    for name, scene in metrics.get("scenes", {}).items():
        if scene.get("trajectory_reference"):
            profiles = []  # one test particle: its error against the dt ladder is the figure
        else:
            profiles = point_figures(name, scene, root, out) if scene.get("point_reference") else [
                profile_figure(name, scene, root, out)]
        figures[name] = [p for p in profiles + [convergence_figure(name, scene, out)] if p]
    work_precision_figure(metrics, out, external)
    scaling_figure(metrics, out)
    rows = summary_rows(metrics)
    write_markdown(metrics, rows, figures, root, external)
    write_html(metrics, rows, figures, root, external)
    print(f"make_report: {root / 'report.md'}, {root / 'report.html'}, {len(list(out.glob('*.png')))} figures")


def parse_args(argv):
    args = list(argv)
    paths = None
    while "--external" in args:
        k = args.index("--external")
        if k + 1 >= len(args):
            sys.exit("make_report.py: --external needs a file")
        paths = (paths or []) + [Path(args[k + 1])]
        del args[k:k + 2]
    if "--no-external" in args:
        args.remove("--no-external")
        paths = []
    if len(args) != 1:
        sys.exit("usage: make_report.py REPORT_DIR [--external FILE ...] [--no-external]")
    for p in paths or []:
        if not p.is_file():
            sys.exit(f"make_report.py: --external {p}: no such file")
    return Path(args[0]), paths


if __name__ == "__main__":
    main(*parse_args(sys.argv[1:]))
