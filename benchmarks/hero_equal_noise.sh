#!/usr/bin/env bash
# What hero:N costs against full:STEP at equal noise, on ordinary and on fluorescence
# scenes, side by side in one run. Both are unbiased, so their error is noise, and the time
# a representation needs to reach a noise level e is t (n / e)^2, with t and n its time and
# noise rms at the same spp. The ratio hero/full of t n^2 is what hero costs at equal error:
# above 1, full:STEP is faster to a given noise.
#
#   bash benchmarks/hero_equal_noise.sh [--hero hero:4] [--full full:5] [--prisme BIN]
#                                       [--spp 64] [--width 160] [--quick]
#
# Prints a Markdown table on stdout (progress on stderr); scratch output in a temporary
# directory that is removed afterwards.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prisme="${PRISME:-$root/build/prisme}"
hero=hero:4
full=full:5
spp=64
width=160
refspp=256
# An option that takes a value, given last without one.
needs_value() { [ $# -ge 2 ] || { echo "hero_equal_noise.sh: $1 needs a value" >&2; exit 2; }; }
while [ $# -gt 0 ]; do
  case "$1" in
    --hero) needs_value "$@"; hero="$2"; shift ;;
    --full) needs_value "$@"; full="$2"; shift ;;
    --prisme) needs_value "$@"; prisme="$2"; shift ;;
    --spp) needs_value "$@"; spp="$2"; shift ;;
    --width) needs_value "$@"; width="$2"; shift ;;
    --quick) spp=8; width=48; refspp=16 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$0"; exit 0 ;;
    *) echo "hero_equal_noise.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$prisme" ] || { echo "hero_equal_noise.sh: no prisme binary at '$prisme' (build first or pass --prisme)" >&2; exit 2; }
# Absolute: the renders run from the source tree's root.
prisme=$(cd "$(dirname "$prisme")" && pwd)/$(basename "$prisme")

scratch=$(mktemp -d "${TMPDIR:-/tmp}/prisme-hero-noise.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

ordinary=(scenes/accuracy/tcs_d65.json scenes/accuracy/tcs_a.json scenes/cornell_box.json)
fluorescent=(scenes/fluorescence/under_d65.json scenes/fluorescence/under_a.json
             scenes/fluorescence/under_blacklight.json scenes/fluorescence/cornell_fluorescent.json)

echo "| scene | kind | $hero time | $hero noise rms | $full time | $full noise rms | $hero / $full at equal noise |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: |"
row() {
  local scene="$1" kind="$2" name
  name=$(basename "$scene" .json)
  echo "hero_equal_noise.sh: $scene" >&2
  (cd "$root" && "$prisme" compare "$scene" --repr "$hero,$full" --width "$width" --spp "$spp" \
     --reference-spp "$refspp" --cache-dir "$scratch/cache" -o "$scratch/$name" > /dev/null)
  # table.csv: representation, ..., seconds (4th), ..., noise_rms (10th).
  awk -F, -v scene="$name" -v kind="$kind" -v hero="$hero" '
    NR == 1 { next }
    $1 == hero { ht = $4; hn = $10; next }
    { ft = $4; fn = $10 }
    END {
      ratio = (ft * fn * fn > 0) ? (ht * hn * hn) / (ft * fn * fn) : 0
      printf "| %s | %s | %.0f ms | %.2f | %.0f ms | %.2f | %.1f |\n", scene, kind, ht * 1000, hn, ft * 1000, fn, ratio
    }' "$scratch/$name/table.csv"
}
for s in "${ordinary[@]}"; do row "$s" ordinary; done
for s in "${fluorescent[@]}"; do row "$s" fluorescent; done
