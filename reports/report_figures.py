"""The verification report's figures: profiles and maps, convergence, work against precision, cost.

Each function draws from metrics.json's values and the profile CSVs the harness wrote, saves PNGs
under the report's figures/ and returns their names; it never decides pass or fail. Part of
make_report.py. Run with Debian's interpreter (/usr/bin/python3: matplotlib, numpy).
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.axes_grid1.inset_locator import inset_axes, mark_inset  # noqa: E402

from report_common import (FIELDS, LABELS, external_points, failed, finite, fmt,  # noqa: E402
                           load_csv, measured_runs, num, orders)


def saved(fig, path):
    """Writes the figure as a PNG at 100 dpi, closes it, and returns path."""
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def zoom_inset(ax, runs, ref, field, zoom):
    """An inset of ax over the window zoom = (x0, x1): each (data, colour) of runs as points (its
    unfrozen particles), the reference ref (or None) as a line."""
    ins = inset_axes(ax, width="38%", height="42%", loc="center left", borderpad=1.5)
    for d, color in runs:
        m = (d["x"] >= zoom[0]) & (d["x"] <= zoom[1]) & (d["frozen"] == 0)
        ins.plot(d["x"][m], d[field][m], ".", ms=2, color=color)
    if ref is not None:
        m = (ref["x"] >= zoom[0]) & (ref["x"] <= zoom[1])
        ins.plot(ref["x"][m], ref[field][m], "k-", lw=0.8)
    ins.set_xlim(*zoom)
    ins.tick_params(labelsize=7)
    mark_inset(ax, ins, loc1=2, loc2=4, fc="none", ec="0.6", lw=0.6)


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
            zoom_inset(ax, zip(shown, ("tab:orange", "tab:blue")[-len(shown):]), ref, field, zoom)
    axes[0, 0].legend(fontsize=8, loc="best")
    fig.suptitle(f"{name}: profiles at t = {num(finest.get('time')):.4g} ({scene.get('reference', '')})", fontsize=11)
    # Fixed margins: tight_layout cannot place the inset axes.
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.07, top=0.93, wspace=0.25, hspace=0.28)
    path = out / f"{name}_profiles.png"
    return saved(fig, path)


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
    return saved(fig, path)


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
    return saved(fig, path)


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
    return saved(fig, path)
