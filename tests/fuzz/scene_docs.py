"""Scene documents for the bad-input fuzz (test_bad_input.py): TOML written back from the dicts
tomllib reads, the spellings a value may take in a message, scene bases resolved as relsph
resolves them, and each scene's control (the scene reduced to a tiny, short run)."""

import copy
import math
import tomllib


# ---- TOML writing (tomllib reads only) --------------------------------------------------------
def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(e) for e in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{k} = {toml_value(e)}" for k, e in v.items()) + " }"
    raise TypeError(v)


def is_table_array(v):
    return isinstance(v, list) and v and all(isinstance(e, dict) for e in v)


def write_table(lines, path, table):
    for k, v in table.items():
        if not isinstance(v, dict) and not is_table_array(v):
            lines.append(f"{k} = {toml_value(v)}")
    for k, v in table.items():
        sub = f"{path}.{k}" if path else k
        if isinstance(v, dict):
            lines.append(f"\n[{sub}]")
            write_table(lines, sub, v)
        elif is_table_array(v):
            for e in v:
                lines.append(f"\n[[{sub}]]")
                write_table(lines, sub, e)


def to_toml(doc):
    lines = []
    write_table(lines, "", doc)
    return "\n".join(lines) + "\n"


# ---- how a value may be spelled in a message (toml++ and std::to_chars) ------------------------
def spellings(v):
    if isinstance(v, bool):
        return ["true" if v else "false"]
    if isinstance(v, int):
        return [str(v)]
    if isinstance(v, float):
        if math.isnan(v):
            return ["nan"]
        if math.isinf(v):
            return ["inf"] if v > 0 else ["-inf"]
        out = [repr(v)]
        if v == int(v) and abs(v) < 1e16:
            out.append(str(int(v)))
        return out
    if isinstance(v, str):
        return [v]
    if isinstance(v, list):
        return spellings(v[0]) if v else ["[]"]
    if isinstance(v, dict):
        return ["{...}"]
    raise TypeError(v)


# ---- the controls ------------------------------------------------------------------------------
def control(doc):
    """The scene at a tiny resolution (its least quick rung) and, for SPH set-ups, 5 % of its time."""
    d = copy.deepcopy(doc)
    initial = d["initial"]
    if initial["type"] != "test_particle":
        quick = d.get("verify", {}).get("quick")
        if quick:
            initial["particles"] = min(quick)
        if d["physics"].get("dimension", 1) == 1:
            initial["particles"] = min(initial["particles"], 64)
        # 3-D Michel runs hold ~10^4 particles even at their least rung: one short step.
        d["time"]["t_end"] = d["time"]["t_end"] * (0.01 if initial["type"] == "michel" else 0.05)
        d["time"].pop("snapshots", None)
    return d


def merge(base, over):
    """relsph's [scene] base rule: tables merge key by key, values and arrays replace."""
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            merge(base[k], v)
        else:
            base[k] = v


def resolved(path):
    """A scene file with its base merged in (the mutated copies are written elsewhere)."""
    with open(path, "rb") as fh:
        doc = tomllib.load(fh)
    base = doc.get("scene", {}).pop("base", None)
    if base is None:
        return doc
    merged = resolved(path.parent / base)
    merge(merged, doc)
    return merged


def load_scenes(scene_dir):
    """Every scene of scene_dir, resolved and reduced to its control."""
    return {f.stem: control(resolved(f)) for f in sorted(scene_dir.glob("*.toml"))}
