#!/usr/bin/env bash
# Synthesises the whole shading subsystem (fig4_10) for every complete
# method the report compares, one after another, and writes what
# `hwsim report` shows of it (docs/report/synth-ice40.json): per method the
# `hwsim synth --json` report (cells, fit, Fmax, tool versions) and the
# clocks a span takes at m = 9 and m = 33 pixels, so that the per-pixel rate
# and the set-up separate. The UP5K by default: its DSPs take the
# multipliers, which as LUTs make Yosys's run several times longer; no
# iCE40 holds a whole subsystem, so the cells are the logic alone, unplaced,
# and the clock is hwsim synth's Fmax bound: each part of the subsystem (the
# devices the export writes as sub-modules) placed and routed alone, on the
# HX8K where the UP5K cannot hold it, the least of their Fmax an upper bound
# of the whole's (synth --json's fmax_bound, with every part's Fmax). Parts
# the methods share are placed once (hwsim's cache, by the part's text).
# Each method takes minutes; the file is committed and built into hwsim, so
# the report does not run synthesis (rebuild hwsim after running this).
#
# --work DIR keeps each method's results there and skips a method already
# done, so an interrupted run resumes (default: a temporary directory).
#
#   scripts/synth-ice40.sh [--hwsim build/hwsim] [--target ice40-up5k] [--out docs/report/synth-ice40.json] [--work DIR]
set -euo pipefail

hwsim=build/hwsim
target=ice40-up5k
out=docs/report/synth-ice40.json
work=
while [ $# -gt 0 ]; do
  case "$1" in
    --hwsim) hwsim="$2"; shift 2 ;;
    --target) target="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    *) echo "synth-ice40.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$hwsim" ] || { echo "synth-ice40.sh: $hwsim: not an executable (build it: cmake --build build --target hwsim)" >&2; exit 2; }

# normals:specular, as the report's contact sheet names them.
methods="baseline:blinn baseline:cq2 bisect:cq2 quadratic:cq2 fwd-diff:cq2 angular:cq2"

if [ -z "$work" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
mkdir -p "$work"
for m in $methods; do
  normals=${m%%:*} specular=${m##*:}
  p=(--param "method=$normals" --param "brdf=$specular")
  if [ -s "$work/$normals-$specular.synth.json" ] && [ -s "$work/$normals-$specular.m33.json" ]; then
    echo "synth-ice40.sh: $normals + $specular: done in $work" >&2
    continue
  fi
  echo "synth-ice40.sh: $normals + $specular on $target" >&2
  "$hwsim" synth fig4_10 "${p[@]}" --target "$target" --timeout 3000 --json > "$work/$normals-$specular.synth.tmp"
  mv "$work/$normals-$specular.synth.tmp" "$work/$normals-$specular.synth.json"
  for px in 9 33; do
    "$hwsim" run fig4_10 "${p[@]}" --in "m=$px" --json > "$work/$normals-$specular.m$px.json"
  done
done

mkdir -p "$(dirname "$out")"
/usr/bin/python3 - "$work" "$target" "$methods" > "$out.tmp" <<'EOF'
import json, sys
work, target, methods = sys.argv[1], sys.argv[2], sys.argv[3].split()
rows = []
for m in methods:
    normals, specular = m.split(":")
    stem = f"{work}/{normals}-{specular}"
    synth = json.load(open(stem + ".synth.json"))
    clocks = {px: json.load(open(f"{stem}.m{px}.json"))["clocks"] for px in (9, 33)}
    rows.append({"normals": normals, "specular": specular,
                 "span_clocks": {"m9": clocks[9], "m33": clocks[33]}, "synth": synth})
print(json.dumps({"schematic": "fig4_10", "target": target,
                  "generated_by": "scripts/synth-ice40.sh", "methods": rows}, indent=2))
EOF
mv "$out.tmp" "$out"
echo "synth-ice40.sh: wrote $out" >&2
