#!/usr/bin/env bash
# Renders the fluorescence scenes (scenes/fluorescence/under_{d65,a,blacklight}.json) in
# full:5, hero:4, rgb and meyer and assembles one contact sheet, three columns (daylight, tungsten, UV
# black light) as in the lecture: docs/images/fluorescence_contact_sheet.png by default.
#
#   tools/fluorescence_sheet.sh [--build DIR] [--spp N] [-o OUT.png]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
out="$root/docs/images/fluorescence_contact_sheet.png"
spp=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --spp) spp=(--spp "$2"); shift 2 ;;
    -o|--output) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fluorescence_sheet.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
prisme="$build/prisme"
if [[ ! -x "$prisme" ]]; then
  echo "fluorescence_sheet.sh: no prisme binary at $prisme (build it, or pass --build DIR)" >&2
  exit 1
fi
tmp="$(mktemp -d "${TMPDIR:-/tmp}/prisme_fluorescence.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
images=()
for repr in full:5 hero:4 rgb meyer; do
  for light in d65 a blacklight; do
    png="$tmp/${repr/:/}_${light}.png"
    "$prisme" render "$root/scenes/fluorescence/under_$light.json" --repr "$repr" "${spp[@]}" \
      -o "$png" >/dev/null 2>&1 || { echo "fluorescence_sheet.sh: rendering $light in $repr failed" >&2; exit 1; }
    images+=("$png")
  done
done
"$prisme" montage "${images[@]}" --columns 3 -o "$out"
