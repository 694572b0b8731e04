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

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.axes_grid1.inset_locator import inset_axes, mark_inset  # noqa: E402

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


def point_figures(name, scene, root, out):
    """2-D/3-D scenes with a point reference (vortex, Noh, Michel): fields against the distance r
    from the centre (the reference's radius: about a moving hole, in its rest frame), every particle against the exact value at its position, and colour maps."""
    runs = [r for r in scene.get("runs", []) if "profile" in r and not failed(r) and (root / r["profile"]).is_file()]
    if not runs:
        return []
    finest = runs[-1]
    d = load_csv(root / finest["profile"])
    live = d["frozen"] == 0
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    for ax, field, label in zip(axes.flat, ["N", "v", "P", "n"],
                                [LABELS["N"], "speed $|v|$", LABELS["P"], LABELS["n"]]):
        ax.plot(d["r"][live], d[field][live], ".", ms=1.5, color="tab:blue",
                label=f"{finest['particles']} per unit length")
        ax.plot(d["r"][live], d["ref_" + field][live], ".", ms=0.8, color="black", label="exact at each particle")
        ax.set_xlabel("distance $r$ from the centre (a moving hole's: in its rest frame)")
        ax.set_ylabel(label)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"{name}: every particle at t = {num(finest.get('time')):.4g} ({scene.get('reference', '')})",
                 fontsize=11)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.07, top=0.93, wspace=0.25, hspace=0.28)
    paths = [out / f"{name}_profiles.png"]
    fig.savefig(paths[0], dpi=100)
    plt.close(fig)
    # Colour maps: the rest-frame density and its relative error, from the particles.
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2))
    err = d["n"] / d["ref_n"] - 1.0
    for ax, values, title, cmap in ((axes[0], d["n"], "rest-frame density $n$", "viridis"),
                                    (axes[1], err, "$n / n_{exact} - 1$", "coolwarm")):
        # The shock's own few particles would set the error scale: clip at the 98th percentile.
        lim = np.percentile(np.abs(values[live]), 98) if cmap == "coolwarm" else None
        sc = ax.scatter(d["x"][live], d["y"][live], c=values[live], s=2, cmap=cmap,
                        vmin=-lim if lim else None, vmax=lim)
        fig.colorbar(sc, ax=ax, shrink=0.85)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("$x$")
        ax.set_ylabel("$y$")
    fig.suptitle(f"{name}: particles at t = {num(finest.get('time')):.4g}, "
                 f"{finest['particles']} per unit length", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.97, bottom=0.1, top=0.9, wspace=0.15)
    paths.append(out / f"{name}_map.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    return paths


def profile_figure(name, scene, root, out):
    runs = [r for r in scene.get("runs", []) if "profile" in r and not failed(r) and (root / r["profile"]).is_file()]
    if not runs:
        return None
    finest = runs[-1]
    middle = runs[len(runs) // 2] if len(runs) > 2 else None
    ref = (load_csv(root / scene["reference_profile"])
           if "reference_profile" in scene and (root / scene["reference_profile"]).is_file() else None)
    panels = ["N", "v", "P", "u"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    zoom = scene.get("zoom")
    for ax, field in zip(axes.flat, panels):
        shown = []
        for run, style in ((middle, dict(ms=2.5, color="tab:orange")), (finest, dict(ms=1.8, color="tab:blue"))):
            if run is None:
                continue
            d = load_csv(root / run["profile"])
            live = d["frozen"] == 0
            if scene.get("dimension", 1) > 1 and run is finest and "transverse" in d.dtype.names:
                # Every particle of a planar 2-D/3-D run, coloured by its position across the normal.
                sc = ax.scatter(d["x"][live], d[field][live], c=d["transverse"][live], s=2, cmap="viridis",
                                label=f"{run['particles']} per unit length")
                if field == "N":
                    fig.colorbar(sc, ax=ax, shrink=0.8, pad=0.01).set_label("across the normal", fontsize=7)
            else:
                unit = "particles" if scene.get("dimension", 1) == 1 else "per unit length"
                ax.plot(d["x"][live], d[field][live], ".", label=f"{run['particles']} {unit}", **style)
            shown.append(d)
        if ref is not None and field in ref.dtype.names:
            ax.plot(ref["x"], ref[field], "k-", lw=0.9, label="exact")
        ax.set_ylabel(LABELS[field])
        ax.set_xlabel("$x$" if scene.get("dimension", 1) == 1 else "$s$ (along the normal)")
        if field in ("P", "u") and shown and np.all(shown[-1][field] > 0):
            if shown[-1][field].max() / max(shown[-1][field].min(), 1e-300) > 1e3:
                ax.set_yscale("log")
        if zoom and field in ("N", "v") and shown:
            ins = inset_axes(ax, width="38%", height="42%", loc="center left", borderpad=1.5)
            for d, color in zip(shown, ("tab:orange", "tab:blue")[-len(shown):]):
                m = (d["x"] >= zoom[0]) & (d["x"] <= zoom[1]) & (d["frozen"] == 0)
                ins.plot(d["x"][m], d[field][m], ".", ms=2, color=color)
            if ref is not None:
                m = (ref["x"] >= zoom[0]) & (ref["x"] <= zoom[1])
                ins.plot(ref["x"][m], ref[field][m], "k-", lw=0.8)
            ins.set_xlim(*zoom)
            ins.tick_params(labelsize=7)
            mark_inset(ax, ins, loc1=2, loc2=4, fc="none", ec="0.6", lw=0.6)
    axes[0, 0].legend(fontsize=8, loc="best")
    fig.suptitle(f"{name}: profiles at t = {num(finest.get('time')):.4g} ({scene.get('reference', '')})", fontsize=11)
    # Fixed margins: tight_layout cannot place the inset axes.
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.07, top=0.93, wspace=0.25, hspace=0.28)
    path = out / f"{name}_profiles.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def convergence_figure(name, scene, out):
    runs = measured_runs(scene)
    if len(runs) < 2:
        return None
    res = np.array([r["particles"] for r in runs], dtype=float)
    trajectory = scene.get("trajectory_reference", False)
    # Fields with a positive finite L1 at every measured run (NaN or null values: left out).
    fields = [f for f in scene.get("fields", FIELDS)
              if all(finite(r["L1"].get(f)) and num(r["L1"].get(f)) > 0 for r in runs)]
    if not fields:
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    for field, marker in zip(fields, "osd^v"):
        err = np.array([num(r["L1"][field]) for r in runs])
        order = orders(scene).get(field)
        label = (f"|{field} - exact|" if trajectory else f"L1({field})") + (f", order {num(order):.2f}" if finite(order) else ", no order")
        ax.loglog(res, err, marker + "-", label=label)
    first = "n" if "n" in fields else fields[0]
    err_first = np.array([num(r["L1"][first]) for r in runs])
    for p, ls in (((2, ":"), (3, "--")) if trajectory else ((1, ":"), (2, "--"))):
        ax.loglog(res, err_first[0] * (res / res[0]) ** (-p), "k" + ls, lw=0.8, label=f"slope -{p}")
    if trajectory:
        ax.set_xlabel("resolution R (step time.dt / R)")
    else:
        ax.set_xlabel("particles" if scene.get("dimension", 1) == 1 else "resolution (lattice rows per unit length)")
    ax.set_ylabel("L1 error")
    ax.set_title(f"{name}: convergence ({scene.get('tier', '?')} tier)", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    path = out / f"{name}_convergence.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def work_precision_figure(metrics, out, external=()):
    """relsph's L1(n) against the wall time of each run, scene by scene, and beside them (same
    colour, squares, dashed) other codes' ladders of the same scenes from their data files."""
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    drawn = False
    for name, scene in metrics.get("scenes", {}).items():
        runs = measured_runs(scene)
        if not runs or scene.get("trajectory_reference") or not all("n" in r["L1"] for r in runs):
            continue
        pts = [(max(num(r.get("wall_seconds")), 1e-3), num(r["L1"]["n"])) for r in runs]
        pts = [p for p in pts if math.isfinite(p[0]) and math.isfinite(p[1]) and p[1] > 0]
        if not pts:
            continue
        line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=name)
        drawn = True
        tte = (scene.get("time_to_error") or {}).get("n")
        if tte and finite(tte.get("wall_seconds")) and finite(tte.get("target")):
            ax.loglog([num(tte["wall_seconds"])], [num(tte["target"])], "*", ms=12, color=line.get_color(),
                      markeredgecolor="black")
        for label, _path, _data, _ladder, ext in external_points(external, name):
            ax.loglog([p[0] for p in ext], [p[1] for p in ext], "s--", ms=5, color=line.get_color(),
                      markerfacecolor="white", label=f"{label}: {name}")
    if not drawn:
        ax.text(0.5, 0.5, "no run with a finite L1(n) and wall time", ha="center", va="center",
                transform=ax.transAxes)
    ax.set_xlabel("wall time of the run [s] (one core); stars: time to the scene's target error")
    ax.set_ylabel("L1 error of the rest-frame density $n$")
    ax.set_title("work against precision", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    if drawn:
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = out / "work_precision.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def scaling_entries(metrics):
    if metrics.get("scaling_all"):
        return metrics["scaling_all"]
    return [metrics["scaling"]] if metrics.get("scaling") else []


def scaling_figure(metrics, out):
    entries = scaling_entries(metrics)
    if not entries:
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    for sc in entries:
        n = np.array([num(p.get("particles")) for p in sc.get("points", [])], dtype=float)
        t = np.array([num(p.get("seconds_per_step")) for p in sc.get("points", [])], dtype=float)
        keep = np.isfinite(n) & np.isfinite(t) & (t > 0)
        n, t = n[keep], t[keep]
        if len(n) == 0:
            continue
        line, = ax.loglog(n, t, "o-", label=f"{sc.get('scene', '?')} ({sc.get('dimension', 1)}-D): exponent {fmt(sc.get('exponent'))}")
        ax.loglog(n, t[0] * n / n[0], ":", lw=0.8, color=line.get_color())
    ax.set_xlabel("particles")
    ax.set_ylabel("wall time per step [s] (one thread)")
    ax.set_title("cost against particle number (dotted: $\\propto N$)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = out / "scaling.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def fmt(x):
    if not finite(x):
        return "–"
    return f"{num(x):.3g}"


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


def gate_value(x):
    return x if isinstance(x, str) else fmt(x)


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
