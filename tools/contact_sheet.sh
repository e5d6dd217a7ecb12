#!/usr/bin/env bash
# Renders every scene of the material gallery (scenes/materials/*.json) and assembles the PNGs
# into one captioned contact sheet, docs/images/materials_contact_sheet.png by default.
#
#   tools/contact_sheet.sh [--build DIR] [--spp N] [--columns N] [-o OUT.png]
#
# --spp overrides every scene's samples per pixel (a quick look: --spp 4). Renders go to a
# temporary directory that is removed on exit, so a failed run leaves no half-made sheet.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
out="$root/docs/images/materials_contact_sheet.png"
columns=3
spp=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --spp) spp=(--spp "$2"); shift 2 ;;
    --columns) columns="$2"; shift 2 ;;
    -o|--output) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "contact_sheet.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

prisme="$build/prisme"
if [[ ! -x "$prisme" ]]; then
  echo "contact_sheet.sh: no prisme binary at $prisme (build it, or pass --build DIR)" >&2
  exit 1
fi

tmp="$(mktemp -d "${TMPDIR:-/tmp}/prisme_contact_sheet.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

shopt -s nullglob
scenes=("$root"/scenes/materials/*.json)
if [[ ${#scenes[@]} -eq 0 ]]; then
  echo "contact_sheet.sh: no scenes in $root/scenes/materials" >&2
  exit 1
fi

pngs=()
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  echo "rendering $name"
  "$prisme" render "$scene" -o "$tmp/$name.exr" --png "$tmp/$name.png" -q "${spp[@]}" >/dev/null
  pngs+=("$tmp/$name.png")
done

mkdir -p "$(dirname "$out")"
"$prisme" montage "${pngs[@]}" -o "$out" --columns "$columns"
