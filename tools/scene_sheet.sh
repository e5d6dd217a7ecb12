#!/usr/bin/env bash
# Renders every scene of a folder and assembles the PNGs into one contact sheet captioned with
# the scene names (prisme montage). Two sheets are kept in docs/images:
#
#   tools/scene_sheet.sh materials   # scenes/materials/*.json at their own settings, 3 columns
#                                    #   -> docs/images/materials_contact_sheet.png
#   tools/scene_sheet.sh hard        # scenes/hard/*.json (16x16 each) in full:5, 5 columns,
#                                    #   shown at 128 px -> docs/images/hard_cases_contact_sheet.png
#
#   tools/scene_sheet.sh materials|hard [--build DIR] [--repr REPR] [--spp N] [--columns N]
#                                       [--size PX] [-o OUT.png]
#
# --repr and --spp override every scene's (a quick look: --spp 4). Renders go to a temporary
# directory that is removed on exit, so a failed run leaves no half-made sheet (and prisme
# montage writes the sheet atomically).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
case "${1:-}" in
  materials) folder=materials; out="$root/docs/images/materials_contact_sheet.png"
             repr=(); columns=3; size=() ;;
  hard) folder=hard; out="$root/docs/images/hard_cases_contact_sheet.png"
        repr=(--repr full:5); columns=5; size=(--size 128) ;;
  -h|--help) sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$0"; exit 0 ;;
  *) echo "scene_sheet.sh: first argument must be 'materials' or 'hard' (see --help)" >&2; exit 2 ;;
esac
shift
spp=()
# An option that takes a value, given last without one.
needs_value() { [ $# -ge 2 ] || { echo "scene_sheet.sh: $1 needs a value" >&2; exit 2; }; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) needs_value "$@"; build="$2"; shift 2 ;;
    --repr) needs_value "$@"; repr=(--repr "$2"); shift 2 ;;
    --spp) needs_value "$@"; spp=(--spp "$2"); shift 2 ;;
    --columns) needs_value "$@"; columns="$2"; shift 2 ;;
    --size) needs_value "$@"; size=(--size "$2"); shift 2 ;;
    -o|--output) needs_value "$@"; out="$2"; shift 2 ;;
    *) echo "scene_sheet.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

prisme="$build/prisme"
if [[ ! -x "$prisme" ]]; then
  echo "scene_sheet.sh: no prisme binary at $prisme (build it, or pass --build DIR)" >&2
  exit 1
fi

tmp="$(mktemp -d "${TMPDIR:-/tmp}/prisme_scene_sheet.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

shopt -s nullglob
scenes=("$root/scenes/$folder"/*.json)
if [[ ${#scenes[@]} -eq 0 ]]; then
  echo "scene_sheet.sh: no scenes in $root/scenes/$folder" >&2
  exit 1
fi

pngs=()
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  echo "rendering $name ${repr[*]:-}"
  "$prisme" render "$scene" "${repr[@]}" "${spp[@]}" -o "$tmp/$name.exr" --png "$tmp/$name.png" \
    -q >/dev/null
  pngs+=("$tmp/$name.png")
done

mkdir -p "$(dirname "$out")"
"$prisme" montage "${pngs[@]}" -o "$out" --columns "$columns" "${size[@]}"
