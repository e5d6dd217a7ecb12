#!/usr/bin/env bash
# Renders every scene of the hard-case suite (scenes/hard/*.json) at its own low resolution
# and sample count in full:5 and assembles the PNGs into one contact sheet captioned with the
# scene names, docs/images/hard_cases_contact_sheet.png by default.
#
#   tools/hard_cases_sheet.sh [--build DIR] [--repr REPR] [--columns N] [-o OUT.png]
#
# Renders go to a temporary directory that is removed on exit, so a failed run leaves no
# half-made sheet (and prisme montage writes the sheet atomically).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
out="$root/docs/images/hard_cases_contact_sheet.png"
repr="full:5"
columns=5
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --repr) repr="$2"; shift 2 ;;
    --columns) columns="$2"; shift 2 ;;
    -o|--output) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "hard_cases_sheet.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

prisme="$build/prisme"
if [[ ! -x "$prisme" ]]; then
  echo "hard_cases_sheet.sh: no prisme binary at $prisme (build it, or pass --build DIR)" >&2
  exit 1
fi

tmp="$(mktemp -d "${TMPDIR:-/tmp}/prisme_hard_cases.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT

shopt -s nullglob
scenes=("$root"/scenes/hard/*.json)
if [[ ${#scenes[@]} -eq 0 ]]; then
  echo "hard_cases_sheet.sh: no scenes in $root/scenes/hard" >&2
  exit 1
fi

pngs=()
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  echo "rendering $name ($repr)"
  "$prisme" render "$scene" --repr "$repr" -o "$tmp/$name.exr" --png "$tmp/$name.png" -q >/dev/null
  pngs+=("$tmp/$name.png")
done

mkdir -p "$(dirname "$out")"
# The renders are 16x16: --size 128 shows each eight times larger, pixels kept sharp.
"$prisme" montage "${pngs[@]}" -o "$out" --columns "$columns" --size 128
