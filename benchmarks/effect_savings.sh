#!/usr/bin/env bash
# What skipping an effect's machinery saves, on scenes that do not have the effect: each
# scene rendered with the machinery (the more general integrator, representation, range or
# depth) and without it (what the render plan picks). The two images must agree within
# noise: their dE2000 is printed beside the noise floor, the dE2000 between two seeds of the
# machinery's own render. Times are the render loop's, one run each on a shared machine.
#
#   bash benchmarks/effect_savings.sh [--prisme BIN] [--spp N] [--quick]
#
# Prints a Markdown table on stdout; scratch files in a temporary directory.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prisme="${PRISME:-$root/build/prisme}"
spp=64
res="[192, 144]"
# An option that takes a value, given last without one.
needs_value() { [ $# -ge 2 ] || { echo "effect_savings.sh: $1 needs a value" >&2; exit 2; }; }
while [ $# -gt 0 ]; do
  case "$1" in
    --prisme) needs_value "$@"; prisme="$2"; shift ;;
    --spp) needs_value "$@"; spp="$2"; shift ;;
    --quick) spp=4; res="[48, 36]" ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$0"; exit 0 ;;
    *) echo "effect_savings.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$prisme" ] || { echo "effect_savings.sh: no prisme binary at '$prisme'" >&2; exit 2; }
scratch=$(mktemp -d "${TMPDIR:-/tmp}/prisme-savings.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

# scene NAME MATERIALS LIGHTS RENDER: one sphere of material "m" seen from the front.
scene() {
  cat > "$scratch/$1.json" <<JSON
{
  "camera": {"position": [0, 0.3, -4], "look_at": [0, 0, 0], "fov": 40, "resolution": $res},
  "render": $4,
  "materials": $2,
  "shapes": [{"type": "sphere", "radius": 1, "material": "m"}],
  "lights": $3
}
JSON
}

# Seconds of the render loop from prisme's summary line, in any of the forms it prints
# ("in 950 ns:", "in 830 ms:", "in 1.13 s:", "in 1 min 12 s:", "in 2 h 05 min:").
seconds() {
  sed -n 's/.*) in \([^:]*\):.*/\1/p' "$1" | awk '{
    t = 0
    for (i = 1; i < NF; i += 2) {
      v = $i; u = $(i + 1)
      if (u == "h") v *= 3600; else if (u == "min") v *= 60; else if (u == "ms") v /= 1e3
      else if (u == "µs") v /= 1e6; else if (u == "ns") v /= 1e9
      t += v
    }
    printf "%.9g", t
  }'
}
meanDe() { "$prisme" diff "$1" "$2" | awk '/^mean/ { print $2 }'; }

render() {  # render OUT SCENE ARGS...
  local out="$1" sc="$2"
  shift 2
  if ! "$prisme" render "$scratch/$sc.json" -q --no-png --spp "$spp" -o "$scratch/$out.exr" "$@" \
    > "$scratch/$out.log" 2>&1; then
    cat "$scratch/$out.log" >&2
    exit 1
  fi
}

echo "| effect skipped | scene | with the machinery | without | time saved | dE2000 with vs without | noise floor (dE2000, two seeds) |"
echo "| --- | --- | --- | --- | ---: | ---: | ---: |"
row() {  # row EFFECT SCENE_WITH ARGS_WITH | SCENE_WITHOUT ARGS_WITHOUT, described by two labels
  local effect="$1" what="$2" labelWith="$3" labelWithout="$4" sceneWith="$5" argsWith="$6" \
        sceneWithout="$7" argsWithout="$8"
  echo "effect_savings.sh: $effect" >&2
  # shellcheck disable=SC2086
  render with1 "$sceneWith" --seed 1 $argsWith
  # shellcheck disable=SC2086
  render with2 "$sceneWith" --seed 2 $argsWith
  # shellcheck disable=SC2086
  render without1 "$sceneWithout" --seed 1 $argsWithout
  local tw two
  tw=$(seconds "$scratch/with1.log")
  two=$(seconds "$scratch/without1.log")
  printf '| %s | %s | %s, %s s | %s, %s s | %s | %s | %s |\n' "$effect" "$what" "$labelWith" "$tw" \
    "$labelWithout" "$two" "$(awk -v a="$tw" -v b="$two" 'BEGIN { printf "%.0f%%", 100 * (a - b) / a }')" \
    "$(meanDe "$scratch/with1.exr" "$scratch/without1.exr")" \
    "$(meanDe "$scratch/with1.exr" "$scratch/with2.exr")"
}

point='[{"type": "point", "position": [2, 3, -3], "intensity": 20}]'
sky='[{"type": "environment", "radiance": "d65"}]'

scene lambert '{"m": {"type": "lambert", "kd": 0.6}}' "$point" '{}'
row shadows "a lone sphere, point light" "whitted (shadow rays)" "local" \
  lambert "--integrator whitted --repr rgb" lambert "--integrator local --repr rgb"

scene sky '{"m": {"type": "lambert", "kd": 0.6}}' "$sky" '{"max_depth": 8}'
scene sky1 '{"m": {"type": "lambert", "kd": 0.6}}' "$sky" '{"max_depth": 1}'
row indirect "a lone sphere under a sky" "path, depth 8" "path, depth 1" \
  sky "--integrator path --repr rgb" sky1 "--integrator path --repr rgb"

scene rgbin '{"m": {"type": "lambert", "kd": {"rgb": [0.8, 0.3, 0.2]}}}' "$point" '{}'
row spectral "RGB inputs, white light" "full:5" "rgb" \
  rgbin "--integrator local --repr full:5" rgbin "--integrator local --repr rgb"

scene uv '{"m": {"type": "lambert", "kd": 0.6},
           "unused": {"type": "fluorescent", "preset": "optical_brightener"}}' \
  '[{"type": "point", "position": [2, 3, -3], "intensity": "d65"}]' '{}'
scene nouv '{"m": {"type": "lambert", "kd": 0.6}}' \
  '[{"type": "point", "position": [2, 3, -3], "intensity": "d65"}]' '{}'
row uv "D65 (emits below 360 nm), nothing turns UV visible" "full:5, 300-830 nm" \
  "full:5, 360-830 nm" uv "--integrator local --repr full:5" nouv "--integrator local --repr full:5"

scene fluo '{"m": {"type": "fluorescent", "reflectance": 0.5, "quantum_yield": 0,
             "excitation": {"gaussian": [450, 30], "scale": 0.4}, "emission": {"gaussian": [520, 30]}}}' \
  "$point" '{"max_depth": 1}'
scene nofluo '{"m": {"type": "lambert", "kd": 0.5}}' "$point" '{"max_depth": 1}'
row fluorescence "a fluorescent sphere with quantum yield 0" "reradiation matrix" "lambert" \
  fluo "--integrator path --repr full:5" nofluo "--integrator path --repr full:5"

scene disp '{"m": {"type": "dielectric", "eta": [[360, 1.5], [830, 1.5001]]}}' "$sky" '{"max_depth": 8}'
scene nodisp '{"m": {"type": "dielectric", "eta": 1.5}}' "$sky" '{"max_depth": 8}'
row dispersion "glass whose index varies by 1e-4" "one wavelength kept" "all wavelengths" \
  disp "--integrator path --repr full:5" nodisp "--integrator path --repr full:5"
