"""relsph score report: another code's ladder of one 1-D scene (metrics["external"]), with
relsph's own ladder of the scene beside it when the score was given a relsph verify report.

Called by make_report.py when metrics.json holds "external"; reads only what relsph score wrote.
"""
import html

import matplotlib.pyplot as plt
import numpy as np

from report_common import FIELDS, LABELS, fmt, gate_verdict, load_csv, tte_text
from report_figures import saved, zoom_inset


def unit(ext):
    return "cells" if ext["kind"] == "grid" else "particles"


def measured(runs):
    return [r for r in runs if "L1" in r]


def profile_figure(ext, root, out):
    runs = ext["runs"]
    finest = runs[-1]
    middle = runs[len(runs) // 2] if len(runs) > 2 else None
    ref = load_csv(root / ext["reference_profile"]) if "reference_profile" in ext else None
    zoom = ext.get("zoom")
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    for ax, field in zip(axes.flat, ["N", "v", "P", "u"]):
        shown = []
        for run, color, ms in ((middle, "tab:orange", 2.5), (finest, "tab:blue", 1.8)):
            if run is None:
                continue
            d = load_csv(root / run["profile"])
            live = d["frozen"] == 0
            ax.plot(d["x"][live], d[field][live], ".", ms=ms, color=color,
                    label=f"{ext['label']}, {run['resolution']} {unit(ext)}")
            shown.append((d, color))
        if ref is not None and field in ref.dtype.names:
            ax.plot(ref["x"], ref[field], "k-", lw=0.9, label="exact")
        ax.set_xlabel("$x$")
        ax.set_ylabel(LABELS[field])
        if field in ("P", "u") and shown and np.all(shown[-1][0][field] > 0):
            if shown[-1][0][field].max() / max(shown[-1][0][field].min(), 1e-300) > 1e3:
                ax.set_yscale("log")
        if zoom and field in ("N", "v") and shown:
            zoom_inset(ax, shown, ref, field, zoom)
    axes[0, 0].legend(fontsize=8, loc="best")
    fig.suptitle(f"{ext['label']} on {ext['scene']} at t = {finest['time']:.4g} ({ext['reference']})", fontsize=11)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.07, top=0.93, wspace=0.25, hspace=0.28)
    path = out / f"score_{ext['scene']}_profiles.png"
    return saved(fig, path)


def convergence_figure(ext, out):
    runs = measured(ext["runs"])
    relsph = ext.get("relsph")
    if len(runs) < 2 and not relsph:
        return None
    fig, ax = plt.subplots(figsize=(7, 5))
    colors = dict(zip(FIELDS, ["tab:blue", "tab:orange", "tab:green", "tab:red"]))
    res = np.array([r["resolution"] for r in runs], dtype=float)
    for field, marker in zip(FIELDS, "osd^"):
        err = np.array([r["L1"][field] for r in runs])
        if len(runs) and np.all(err > 0):
            order = ext["order"].get(field)
            ax.loglog(res, err, marker + "-", color=colors[field],
                      label=f"{ext['label']} L1({field})" + (f", order {order:.2f}" if order is not None else ""))
        if relsph:
            rr = [r for r in relsph["runs"] if field in r["L1"]]
            rn = np.array([r["particles"] for r in rr], dtype=float)
            re = np.array([r["L1"][field] for r in rr])
            if len(rr) and np.all(re > 0):
                order = relsph["order"].get(field)
                ax.loglog(rn, re, marker + "--", color=colors[field], mfc="none",
                          label=f"relsph L1({field})" + (f", order {order:.2f}" if order is not None else ""))
    ax.set_xlabel(f"resolution ({unit(ext)}; relsph: particles)")
    ax.set_ylabel("L1 error")
    ax.set_title(f"{ext['scene']}: {ext['label']} (solid) and relsph (dashed)", fontsize=10)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    path = out / f"score_{ext['scene']}_convergence.png"
    return saved(fig, path)


def work_precision_figure(ext, out):
    runs = [r for r in measured(ext["runs"]) if "wall_seconds" in r]
    if not runs:
        return None
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.loglog([r["wall_seconds"] for r in runs], [r["L1"]["n"] for r in runs], "o-", label=ext["label"])
    relsph = ext.get("relsph")
    if relsph:
        rr = [r for r in relsph["runs"] if r.get("wall_seconds", 0) > 0 and "n" in r["L1"]]
        if rr:
            ax.loglog([r["wall_seconds"] for r in rr], [r["L1"]["n"] for r in rr], "s--", label="relsph (one core per run)")
    ax.set_xlabel("wall time of the run [s]")
    ax.set_ylabel("L1 error of the rest-frame density $n$")
    ax.set_title(f"{ext['scene']}: work against precision", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / f"score_{ext['scene']}_work_precision.png"
    return saved(fig, path)


def relsph_at(ext, resolution):
    for r in (ext.get("relsph") or {}).get("runs", []):
        if r["particles"] == resolution:
            return r
    return None


def tables(ext):
    """(head, rows) of the runs table, the orders table and the gates table."""
    has_relsph = bool(ext.get("relsph"))
    head = ["resolution", "file"] + [f"L1({f})" for f in FIELDS] + ["wall [s]"]
    if has_relsph:
        head += [f"relsph L1({f})" for f in FIELDS]
    rows = []
    for r in ext["runs"]:
        l1 = r.get("L1")
        row = [str(r["resolution"]), r["file"]] + ([fmt(l1[f]) for f in FIELDS] if l1 else ["(reference)"] * 4)
        row.append(f"{r['wall_seconds']:.3g}" if "wall_seconds" in r else "–")
        if has_relsph:
            rr = relsph_at(ext, r["resolution"])
            row += [fmt(rr["L1"].get(f)) if rr else "–" for f in FIELDS]
        rows.append(row)
    orders = [[ext["label"]] + [fmt(ext["order"].get(f)) for f in FIELDS]]
    if has_relsph:
        orders.append([f"relsph ({ext['relsph'].get('tier', '')} tier)"] + [fmt(ext["relsph"]["order"].get(f)) for f in FIELDS])
    return (head, rows), (["code"] + [f"order {f}" for f in FIELDS], orders)


def value_text(v):
    return v if isinstance(v, str) else fmt(v)


def write_markdown(metrics, ext, figures, root):
    (rh, rr), (oh, orows) = tables(ext)
    lines = [f"# relsph score: {ext['label']} on {ext['scene']}", "",
             f"{ext.get('description', '')}", "",
             f"Reference: {ext['reference']}; {ext['kind']} data, the reference {ext['average']}-averaged "
             f"(`--average`); positions x_scene = {ext['x_scale']:g} x + {ext['x_shift']:g}. "
             f"Build `{metrics['build_type']}`, binary `{metrics['binary']}`. "
             f"Gates {'applied' if ext['gates_applied'] else 'not applied (--gates)'}: "
             f"**{'PASS' if metrics['pass'] else 'FAIL'}**.", "",
             "| " + " | ".join(rh) + " |", "|" + "---|" * len(rh)]
    lines += ["| " + " | ".join(r) + " |" for r in rr]
    lines += ["", "| " + " | ".join(oh) + " |", "|" + "---|" * len(oh)]
    lines += ["| " + " | ".join(r) + " |" for r in orows]
    tte = ext.get("time_to_error", {})
    if tte:
        lines += [""] + [f"- time to L1({f}): {tte_text(t)}" + (f" ({t['note']})" if t.get("note") else "")
                         for f, t in tte.items()]
    if ext.get("relsph"):
        lines += ["", f"relsph's ladder: `{ext['relsph']['report']}`."]
    if ext["gates"]:
        lines += ["", "| gate | value | limit | |", "|---|---|---|---|"]
        for g in ext["gates"]:
            lines.append(f"| {g['name']} | {value_text(g['value'])} | {value_text(g['limit'])} | "
                         f"{gate_verdict(g, 'pass', '**FAIL**', 'expected fail')} |")
    if ext.get("gates_not_applicable"):
        lines += ["", "Not applicable to files of another code: " + ", ".join(ext["gates_not_applicable"]) + "."]
    if metrics.get("failures"):
        lines += ["", "## Failed gates", ""] + [f"- {f}" for f in metrics["failures"]]
    for fig in figures:
        lines += ["", f"![{ext['scene']}](figures/{fig.name})"]
    (root / "report.md").write_text("\n".join(lines) + "\n")


def write_html(metrics, ext, figures, root):
    def table(head, body):
        h = "".join(f"<th>{html.escape(str(c))}</th>" for c in head)
        b = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in body)
        return f"<table><thead><tr>{h}</tr></thead><tbody>{b}</tbody></table>"

    (rh, rr), (oh, orows) = tables(ext)
    badge = '<span class="pass">pass</span>' if metrics["pass"] else '<span class="fail">FAIL</span>'
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>relsph score</title>",
             "<style>body{font-family:sans-serif;max-width:1150px;margin:auto;padding:1em}"
             "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;"
             "font-size:13px;text-align:right}th{background:#eee}.pass{color:#070}.fail{color:#b00;font-weight:bold}"
             "img{max-width:100%}</style></head><body>",
             f"<h1>relsph score: {html.escape(ext['label'])} on {html.escape(ext['scene'])}</h1>",
             f"<p>{html.escape(ext.get('description', ''))}</p>",
             f"<p>Reference: {html.escape(ext['reference'])}; {ext['kind']} data, the reference "
             f"{ext['average']}-averaged. Gates {'applied' if ext['gates_applied'] else 'not applied'}: {badge}</p>",
             table(rh, [[html.escape(c) for c in r] for r in rr]),
             table(oh, [[html.escape(c) for c in r] for r in orows])]
    if ext["gates"]:
        parts.append(table(["gate", "value", "limit", ""],
                           [[html.escape(g["name"]), value_text(g["value"]), value_text(g["limit"]),
                             gate_verdict(g, '<span class="pass">pass</span>', '<span class="fail">FAIL</span>',
                                          '<span class="pass">expected fail</span>')] for g in ext["gates"]]))
    if metrics.get("failures"):
        parts.append("<h2>Failed gates</h2><ul>" + "".join(f"<li>{html.escape(f)}</li>" for f in metrics["failures"]) + "</ul>")
    for fig in figures:
        parts.append(f"<img src='figures/{fig.name}' alt='{html.escape(ext['scene'])}'>")
    parts.append("</body></html>")
    (root / "report.html").write_text("\n".join(parts))


def main(root, metrics):
    ext = metrics["external"]
    out = root / "figures"
    out.mkdir(exist_ok=True)
    figures = [p for p in (profile_figure(ext, root, out), convergence_figure(ext, out),
                           work_precision_figure(ext, out)) if p]
    write_markdown(metrics, ext, figures, root)
    write_html(metrics, ext, figures, root)
    print(f"make_report: {root / 'report.md'}, {root / 'report.html'}, {len(figures)} figures")
