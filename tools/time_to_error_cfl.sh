#!/usr/bin/env bash
# Time to error at two Courant numbers: the seven 1-D scenes at the full tier as they are
# (time.cfl = 0.6) and with time.cfl = C (default 1.2), in one session, two runs at a time.
# Usage: tools/time_to_error_cfl.sh [C] [OUT]   (OUT default: report_cfl; about 15 minutes)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cfl="${1:-1.2}"
out="${2:-report_cfl}"
scenes=(sine_advection square_advection shocktube_mild blast_strong shocktube_perturbed wall_shock simple_wave)
mkdir -p "$out/scenes_cfl"
for s in "${scenes[@]}"; do
  sed "s/^cfl = 0.6$/cfl = ${cfl}/" "verification/scenes/$s.toml" > "$out/scenes_cfl/$s.toml"
  grep -q "^cfl = ${cfl}$" "$out/scenes_cfl/$s.toml" || { echo "time_to_error_cfl: $s has no 'cfl = 0.6' line" >&2; exit 2; }
done
list=$(IFS=,; echo "${scenes[*]}")
# The C != 0.6 ladder fails the regression gates (its L1 differ from the baseline): not an error here.
build/release/relsph verify --suite standard --tier full --scenes "$list" --jobs 2 --no-scaling --no-report \
  --no-progress --force --report "$out/cfl_0.6" || true
build/release/relsph verify --suite standard --tier full --scene-dir "$out/scenes_cfl" --jobs 2 --no-scaling \
  --no-report --no-progress --force --report "$out/cfl_${cfl}" || true
/usr/bin/python3 - "$out/cfl_0.6/metrics.json" "$out/cfl_${cfl}/metrics.json" "$cfl" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["scenes"]
b = json.load(open(sys.argv[2]))["scenes"]
print(f"| scene | L1(n) at the finest N, 0.6 -> {sys.argv[3]} | time to L1(n) target, 0.6 -> {sys.argv[3]} |")
print("|---|---|---|")
for k in a:
    fa = [r for r in a[k]["runs"] if "L1" in r][-1]
    fb = [r for r in b[k]["runs"] if "L1" in r][-1]
    ta = (a[k].get("time_to_error") or {}).get("n") or {}
    tb = (b[k].get("time_to_error") or {}).get("n") or {}
    def t(x):
        return "not reached" if x.get("wall_seconds") is None else f"{x['wall_seconds']:.2f} s"
    print(f"| {k} | {fa['L1']['n']:.3e} -> {fb['L1']['n']:.3e} | {t(ta)} -> {t(tb)} (target {ta.get('target')}) |")
PY
