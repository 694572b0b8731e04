#!/usr/bin/env python3
"""relsph verification report: figures, report.md and report.html from DIR/metrics.json.

Reads only what the harness wrote (metrics.json and the profile CSVs it lists); it never decides
pass or fail. Run with Debian's interpreter (/usr/bin/python3: matplotlib, numpy).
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
    if gate["pass"]:
        return passed
    return expected if gate.get("expected_failure") else failed

def load_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def measured_runs(scene):
    return [r for r in scene["runs"] if "L1" in r]


def point_figures(name, scene, root, out):
    """2-D/3-D scenes with a point reference (vortex, Noh): fields against the distance r from
    the origin, every particle against the exact value at its position, and colour maps."""
    runs = [r for r in scene["runs"] if "profile" in r and "error" not in r]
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
        ax.set_xlabel("distance from the origin $r$")
        ax.set_ylabel(label)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"{name}: every particle at t = {finest.get('time', float('nan')):.4g} ({scene['reference']})",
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
    fig.suptitle(f"{name}: particles at t = {finest.get('time', float('nan')):.4g}, "
                 f"{finest['particles']} per unit length", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.97, bottom=0.1, top=0.9, wspace=0.15)
    paths.append(out / f"{name}_map.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    return paths


def profile_figure(name, scene, root, out):
    runs = [r for r in scene["runs"] if "profile" in r and "error" not in r]
    if not runs:
        return None
    finest = runs[-1]
    middle = runs[len(runs) // 2] if len(runs) > 2 else None
    ref = load_csv(root / scene["reference_profile"]) if "reference_profile" in scene else None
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
    fig.suptitle(f"{name}: profiles at t = {finest.get('time', float('nan')):.4g} ({scene['reference']})", fontsize=11)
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
    fields = [f for f in scene.get("fields", FIELDS) if all(f in r["L1"] for r in runs)]
    if not fields:
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    for field, marker in zip(fields, "osd^v"):
        err = np.array([r["L1"][field] for r in runs])
        if np.any(err <= 0):
            continue
        order = scene["order"].get(field)
        label = (f"|{field} - exact|" if trajectory else f"L1({field})") + (f", order {order:.2f}" if order is not None else "")
        ax.loglog(res, err, marker + "-", label=label)
    first = "n" if "n" in fields else fields[0]
    err_first = np.array([r["L1"][first] for r in runs])
    for p, ls in (((2, ":"), (3, "--")) if trajectory else ((1, ":"), (2, "--"))):
        ax.loglog(res, err_first[0] * (res / res[0]) ** (-p), "k" + ls, lw=0.8, label=f"slope -{p}")
    if trajectory:
        ax.set_xlabel("resolution R (step time.dt / R)")
    else:
        ax.set_xlabel("particles" if scene.get("dimension", 1) == 1 else "resolution (lattice rows per unit length)")
    ax.set_ylabel("L1 error")
    ax.set_title(f"{name}: convergence ({scene['tier']} tier)", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    path = out / f"{name}_convergence.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def work_precision_figure(metrics, out):
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for name, scene in metrics["scenes"].items():
        runs = measured_runs(scene)
        if not runs or scene.get("trajectory_reference") or not all("n" in r["L1"] for r in runs):
            continue
        t = [max(r["wall_seconds"], 1e-3) for r in runs]
        e = [r["L1"]["n"] for r in runs]
        line, = ax.loglog(t, e, "o-", label=name)
        tte = scene.get("time_to_error", {}).get("n")
        if tte:
            ax.loglog([tte["wall_seconds"]], [tte["target"]], "*", ms=12, color=line.get_color(),
                      markeredgecolor="black")
    ax.set_xlabel("wall time of the run [s] (one core); stars: time to the scene's target error")
    ax.set_ylabel("L1 error of the rest-frame density $n$")
    ax.set_title("work against precision", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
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
        n = np.array([p["particles"] for p in sc["points"]], dtype=float)
        t = np.array([p["seconds_per_step"] for p in sc["points"]])
        line, = ax.loglog(n, t, "o-", label=f"{sc['scene']} ({sc.get('dimension', 1)}-D): exponent {sc['exponent']:.3f}")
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
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    return f"{x:.3g}"


def summary_rows(metrics):
    rows = []
    for name, scene in metrics["scenes"].items():
        runs = measured_runs(scene)
        finest = runs[-1] if runs else {}
        all_runs = [r for r in scene["runs"] if "conservation" in r]
        drift_e = max((r["conservation"]["energy"] for r in all_runs), default=float("nan"))
        wall = sum(r.get("wall_seconds", 0.0) for r in scene["runs"])
        rows.append({
            "scene": name,
            "finest": finest.get("particles"),
            "L1": {f: finest.get("L1", {}).get(f) for f in FIELDS},
            "order": {f: scene["order"].get(f) for f in FIELDS},
            "drift": drift_e,
            "wall": wall,
            "tte": scene.get("time_to_error", {}).get("n"),
            "verification": scene["verification_pass"],
            "regression": scene["regression_pass"],
        })
    return rows


def write_markdown(metrics, rows, figures, out):
    lines = ["# relsph verification report", "",
             f"Tier `{metrics['tier']}`, revision `{metrics['git_revision']}`, build `{metrics['build_type']}`, "
             f"{metrics['cores']} cores, {metrics['jobs']} parallel runs, {metrics['wall_seconds']:.1f} s in all. "
             f"Overall: **{'PASS' if metrics['pass'] else 'FAIL'}**.", "",
             "| scene | finest N | L1(N) | L1(n) | L1(v) | L1(P) | order N | order n | order v | order P | max energy drift | wall [s] | time to L1(n) target | verification | regression |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        tte = r["tte"]
        tte_text = (f"{tte['wall_seconds']:.3g} s to {tte['target']:.3g}" + (" (extrap.)" if tte["extrapolated"] else "")) if tte else "–"
        lines.append("| " + " | ".join([r["scene"], str(r["finest"])] + [fmt(r["L1"][f]) for f in FIELDS] +
                                       [fmt(r["order"][f]) for f in FIELDS] +
                                       [fmt(r["drift"]), f"{r['wall']:.1f}", tte_text,
                                        "pass" if r["verification"] else "**FAIL**",
                                        "pass" if r["regression"] else "**FAIL**"]) + " |")
    if metrics.get("failures"):
        lines += ["", "## Failed gates", ""] + [f"- {f}" for f in metrics["failures"]]
    lines += ["", "![work against precision](figures/work_precision.png)", ""]
    entries = scaling_entries(metrics)
    if entries:
        lines += ["## Cost against particle number", ""]
        for sc in entries:
            lines += [f"{sc['scene']} ({sc.get('dimension', 1)}-D), one thread: wall time per step ∝ N^{sc['exponent']:.3f}.", "",
                      "| particles | steps | s per step | particle updates / s |", "|---|---|---|---|"]
            lines += [f"| {p['particles']} | {p['steps']} | {p['seconds_per_step']:.3g} | {p['particle_updates_per_second']:.3g} |"
                      for p in sc["points"]]
            lines += [""]
        lines += ["![scaling](figures/scaling.png)", ""]
    for name, scene in metrics["scenes"].items():
        lines += [f"## {name}", "", scene.get("description", ""), "",
                  f"Reference: {scene['reference']}. Source: {scene.get('source', '')}.", ""]
        if scene.get("notes"):
            lines += [scene["notes"], ""]
        lines += ["| particles | steps | wall [s] | L1(N) | L1(n) | L1(v) | L1(P) | energy drift | cached |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for r in scene["runs"]:
            if "error" in r:
                lines.append(f"| {r['particles']} | failed: {r['error']} | | | | | | | |")
                continue
            l1 = r.get("L1", {})
            lines.append(f"| {r['particles']} | {r['steps']} | {r['wall_seconds']:.2f} | " +
                         " | ".join(fmt(l1.get(f)) for f in FIELDS) +
                         f" | {fmt(r['conservation']['energy'])} | {'yes' if r['cached'] else 'no'} |")
        gates = scene["gates"]
        if gates:
            lines += ["", "| gate | value | limit | |", "|---|---|---|---|"]
            for g in gates:
                lines.append(f"| {g['name']} | {g['value'] if isinstance(g['value'], str) else fmt(g['value'])} | "
                             f"{g['limit'] if isinstance(g['limit'], str) else fmt(g['limit'])} | "
                             f"{gate_verdict(g, 'pass', '**FAIL**', 'expected fail')} |")
        for fig in figures.get(name, []):
            lines += ["", f"![{name}](figures/{fig.name})"]
        lines.append("")
    (out / "report.md").write_text("\n".join(lines) + "\n")


def write_html(metrics, rows, figures, out):
    def table(head, body):
        h = "".join(f"<th>{html.escape(str(c))}</th>" for c in head)
        b = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in body)
        return f"<table><thead><tr>{h}</tr></thead><tbody>{b}</tbody></table>"

    badge = lambda ok: '<span class="pass">pass</span>' if ok else '<span class="fail">FAIL</span>'
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>relsph verification</title>",
             "<style>body{font-family:sans-serif;max-width:1150px;margin:auto;padding:1em}"
             "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;"
             "font-size:13px;text-align:right}th{background:#eee}.pass{color:#070}.fail{color:#b00;font-weight:bold}"
             "img{max-width:100%}</style></head><body>",
             "<h1>relsph verification report</h1>",
             f"<p>Tier <code>{metrics['tier']}</code>, revision <code>{metrics['git_revision']}</code>, build "
             f"<code>{metrics['build_type']}</code>, {metrics['cores']} cores, {metrics['wall_seconds']:.1f} s. "
             f"Overall: {badge(metrics['pass'])}</p>"]
    def tte_text(r):
        t = r["tte"]
        return (f"{t['wall_seconds']:.3g} s to {t['target']:.3g}" + (" (extrap.)" if t["extrapolated"] else "")) if t else "–"
    parts.append(table(["scene", "finest N"] + [f"L1({f})" for f in FIELDS] + [f"order {f}" for f in FIELDS] +
                       ["max energy drift", "wall [s]", "time to L1(n) target", "verification", "regression"],
                       [[r["scene"], r["finest"]] + [fmt(r["L1"][f]) for f in FIELDS] +
                        [fmt(r["order"][f]) for f in FIELDS] +
                        [fmt(r["drift"]), f"{r['wall']:.1f}", tte_text(r), badge(r["verification"]),
                         badge(r["regression"])]
                        for r in rows]))
    if metrics.get("failures"):
        parts.append("<h2>Failed gates</h2><ul>" + "".join(f"<li>{html.escape(f)}</li>" for f in metrics["failures"]) + "</ul>")
    parts.append("<img src='figures/work_precision.png' alt='work against precision'>")
    entries = scaling_entries(metrics)
    if entries:
        parts.append("<h2>Cost against particle number</h2>")
    for sc in entries:
        parts.append(f"<p>{html.escape(sc['scene'])} ({sc.get('dimension', 1)}-D), one thread: "
                     f"wall time per step ∝ N<sup>{sc['exponent']:.3f}</sup>.</p>")
        parts.append(table(["particles", "steps", "s per step", "particle updates / s"],
                           [[p["particles"], p["steps"], f"{p['seconds_per_step']:.3g}",
                             f"{p['particle_updates_per_second']:.3g}"] for p in sc["points"]]))
    if entries:
        parts.append("<img src='figures/scaling.png' alt='scaling'>")
    for name, scene in metrics["scenes"].items():
        parts.append(f"<h2>{html.escape(name)}</h2><p>{html.escape(scene.get('description', ''))}</p>"
                     f"<p>Reference: {html.escape(scene['reference'])}. {html.escape(scene.get('notes', ''))}</p>")
        body = []
        for r in scene["runs"]:
            if "error" in r:
                body.append([r["particles"], "failed", html.escape(r["error"]), "", "", "", "", ""])
                continue
            l1 = r.get("L1", {})
            body.append([r["particles"], r["steps"], f"{r['wall_seconds']:.2f}"] + [fmt(l1.get(f)) for f in FIELDS] +
                        [fmt(r["conservation"]["energy"])])
        parts.append(table(["particles", "steps", "wall [s]"] + [f"L1({f})" for f in FIELDS] + ["energy drift"], body))
        if scene["gates"]:
            parts.append(table(["gate", "value", "limit", ""],
                               [[html.escape(g["name"]), g["value"] if isinstance(g["value"], str) else fmt(g["value"]),
                                 g["limit"] if isinstance(g["limit"], str) else fmt(g["limit"]),
                                 gate_verdict(g, '<span class="pass">pass</span>', '<span class="fail">FAIL</span>',
                                              '<span class="pass">expected fail</span>')]
                                for g in scene["gates"]]))
        for fig in figures.get(name, []):
            parts.append(f"<img src='figures/{fig.name}' alt='{html.escape(name)}'>")
    parts.append("</body></html>")
    (out / "report.html").write_text("\n".join(parts))


def main(root: Path) -> None:
    metrics = json.loads((root / "metrics.json").read_text())
    if "external" in metrics:  # relsph score: another code's ladder (score_report.py)
        import score_report
        score_report.main(root, metrics)
        return
    out = root / "figures"
    out.mkdir(exist_ok=True)
    figures = {}
    for name, scene in metrics["scenes"].items():
        if scene.get("trajectory_reference"):
            profiles = []  # one test particle: its error against the dt ladder is the figure
        else:
            profiles = point_figures(name, scene, root, out) if scene.get("point_reference") else [
                profile_figure(name, scene, root, out)]
        figures[name] = [p for p in profiles + [convergence_figure(name, scene, out)] if p]
    work_precision_figure(metrics, out)
    scaling_figure(metrics, out)
    rows = summary_rows(metrics)
    write_markdown(metrics, rows, figures, root)
    write_html(metrics, rows, figures, root)
    print(f"make_report: {root / 'report.md'}, {root / 'report.html'}, {len(list(out.glob('*.png')))} figures")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_report.py REPORT_DIR")
    main(Path(sys.argv[1]))
