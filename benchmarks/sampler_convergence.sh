#!/usr/bin/env bash
# Error per sample of the samplers (core/sampler.h): mean dE2000 of the Cornell box
# (scenes/cornell_box.json at max depth 5, 256x256) against a converged full:1 reference,
# at 64 and 256 spp, for hero:4, full:5 and rgb with the sobol and the independent
# sampler, all in one `prisme compare` run (its sweep gives every power of two on the way).
# Prints a Markdown table; the full compare report stays in OUT (default: a temporary
# directory, removed).
#
#   bash benchmarks/sampler_convergence.sh [--reference-spp N] [--out DIR] [--scene FILE]
#                                          [--white-point WP]
#
# The Lab white's chromaticity is the scene's illuminant unless --white-point names another
# (d65: the white under which the independent sampler's figures in README's performance
# targets are reproduced); its luminance is the reference's 99th-percentile Y either way.
# The reference (full:1, 4096 spp by default) takes most of the time: about 15 minutes on
# 2 cores; compare caches it in OUT/.cache, so a second run with the same OUT is quick.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
prisme="${PRISME:-$root/build/prisme}"
ref_spp=4096
out=""
scene="$root/scenes/cornell_box.json"
white_point=scene
# An option that takes a value, given last without one.
needs_value() { [ $# -ge 2 ] || { echo "sampler_convergence.sh: $1 needs a value" >&2; exit 2; }; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reference-spp) needs_value "$@"; ref_spp="$2"; shift 2 ;;
    --out) needs_value "$@"; out="$2"; shift 2 ;;
    --scene) needs_value "$@"; scene="$2"; shift 2 ;;
    --white-point) needs_value "$@"; white_point="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$0"; exit 0 ;;
    *) echo "sampler_convergence.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -x "$prisme" ]] || { echo "sampler_convergence.sh: build prisme first ($prisme)" >&2; exit 2; }
work="$(mktemp -d "${TMPDIR:-/tmp}/prisme_sampler.XXXXXX")"
trap 'rm -rf "$work"' EXIT
[[ -n "$out" ]] || out="$work/compare"
# The scene at max depth 5, as the measurement is defined (the shipped scene uses 8).
name="$(basename "$scene" .json)"
sed -E 's/"max_depth": *[0-9]+/"max_depth": 5/' "$scene" > "$work/${name}_depth5.json"
grep -q '"max_depth": 5' "$work/${name}_depth5.json" ||
  { echo "sampler_convergence.sh: $scene has no max_depth to set" >&2; exit 2; }
"$prisme" compare "$work/${name}_depth5.json" -r hero:4,full:5,rgb --sampler sobol,independent \
  --reference full:1 --reference-spp "$ref_spp" --spp 256 --width 256 \
  --white-point "$white_point" -o "$out" >&2
csv="$out/${name}_depth5/sweep.csv"
[[ -f "$csv" ]] || csv="$(find "$out" -name sweep.csv | head -1)"
echo "| representation | sampler | dE2000 mean, 64 spp | 256 spp | noise rms, 64 spp | 256 spp |"
echo "|---|---|---|---|---|---|"
awk -F, 'NR > 1 && ($2 == 64 || $2 == 256) {
  split($1, p, " "); key = p[1] " | " p[2]
  if (!(key in seen)) { order[++n] = key; seen[key] = 1 }
  de[key, $2] = $4; noise[key, $2] = $8
}
END {
  for (i = 1; i <= n; ++i) { k = order[i]
    printf "| %s | %.2f | %.2f | %.2f | %.2f |\n", k, de[k, 64], de[k, 256], noise[k, 64], noise[k, 256] }
}' "$csv"
echo
echo "Reference: full:1 at $ref_spp spp (sobol), $(basename "$scene") at max depth 5, width 256;"
echo "Lab white: chromaticity $white_point, luminance the reference's 99th-percentile Y."
