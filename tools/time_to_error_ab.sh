#!/usr/bin/env bash
# Time to error with and without a change of method: the seven 1-D scenes at the full tier as
# they are, then with the overrides given (relsph verify --set), in one session, two runs at a
# time, and a table of L1(n) at the finest resolution and time to the L1(n) target per scene.
# Usage: tools/time_to_error_ab.sh OUT section.key=value [section.key=value ...]
#   e.g. tools/time_to_error_ab.sh report_cfl time.cfl=1.2          (about 15 minutes)
#        tools/time_to_error_ab.sh report_recon dissipation.reconstruction=van_leer
# SCENES (comma-separated) restricts the scenes; REPEAT=3 times each side three times and
# reports the median wall times (the VM varies by about 20 %). TIER=quick runs the quick ladders
# (e.g. SCENES=shocktube_mild_3d,shocktube_oblique_2d TIER=quick for a first look in 2-D/3-D).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
[[ $# -ge 2 ]] || { sed -n 2,11p "${BASH_SOURCE[0]}" >&2; exit 2; }
out="$1"
shift
scenes="${SCENES:-sine_advection,square_advection,shocktube_mild,blast_strong,shocktube_perturbed,wall_shock,simple_wave}"
repeat="${REPEAT:-1}"
tier="${TIER:-full}"
sets=()
for kv in "$@"; do sets+=(--set "$kv"); done
for ((k = 1; k <= repeat; ++k)); do
  # The overridden ladder fails the regression gates (its L1 differ from the baseline): not an
  # error here.
  build/release/relsph verify --suite standard --tier "$tier" --scenes "$scenes" --jobs 2 --no-scaling \
    --no-report --no-progress --force --report "$out/base_$k" || true
  build/release/relsph verify --suite standard --tier "$tier" --scenes "$scenes" --jobs 2 --no-scaling \
    --no-report --no-progress --force --report "$out/changed_$k" "${sets[@]}" || true
done
/usr/bin/python3 - "$out" "$repeat" "$*" <<'PY'
import json, statistics, sys
out, repeat, change = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def load(side):
    return [json.load(open(f"{out}/{side}_{k}/metrics.json"))["scenes"] for k in range(1, repeat + 1)]
base, changed = load("base"), load("changed")
def finest(m):
    return [r for r in m["runs"] if "L1" in r][-1]
def t2e(ms):
    walls = [((m.get("time_to_error") or {}).get("n") or {}).get("wall_seconds") for m in ms]
    if any(w is None for w in walls):
        return "not reached"
    return f"{statistics.median(walls):.2f} s"
print(f"| scene | L1(n) at the finest N, as is -> {change} | time to L1(n) target (median of {repeat}) |")
print("|---|---|---|")
for k in base[0]:
    a, b = finest(base[0][k]), finest(changed[0][k])
    target = ((base[0][k].get("time_to_error") or {}).get("n") or {}).get("target")
    ratio = b["L1"]["n"] / a["L1"]["n"]
    print(f"| {k} | {a['L1']['n']:.3e} -> {b['L1']['n']:.3e} ({ratio:.2f}x) | "
          f"{t2e([m[k] for m in base])} -> {t2e([m[k] for m in changed])} (target {target}) |")
PY
