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
# An option that takes a value, given last without one.
needs_value() { [ $# -ge 2 ] || { echo "fluorescence_sheet.sh: $1 needs a value" >&2; exit 2; }; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) needs_value "$@"; build="$2"; shift 2 ;;
    --spp) needs_value "$@"; spp=(--spp "$2"); shift 2 ;;
    -o|--output) needs_value "$@"; out="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$0"; exit 0 ;;
    *) echo "fluorescence_sheet.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
prisme="$build/prisme"
if [[ ! -x "$prisme" ]]; then
  echo "fluorescence_sheet.sh: no prisme binary at $prisme (build it, or pass --build DIR)" >&2
  exit 1
fi
mkdir -p "$(dirname "$out")"  # as scene_sheet.sh does, before minutes of rendering
tmp="$(mktemp -d "${TMPDIR:-/tmp}/prisme_fluorescence.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
images=()
for repr in full:5 hero:4 rgb meyer; do
  for light in d65 a blacklight; do
    png="$tmp/${repr/:/}_${light}.png"
    if ! "$prisme" render "$root/scenes/fluorescence/under_$light.json" --repr "$repr" \
      "${spp[@]}" -o "$png" > "$tmp/log" 2>&1; then
      cat "$tmp/log" >&2
      echo "fluorescence_sheet.sh: rendering $light in $repr failed" >&2
      exit 1
    fi
    images+=("$png")
  done
done
"$prisme" montage "${images[@]}" --columns 3 -o "$out"
