#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/*_fuzzer.cpp, clang with ASan and UBSan) in build-fuzz/
# and runs each for N seconds on a copy of its seed corpus fuzz/corpus/<target>/, so the
# committed corpus never grows. Prints per target the executions and any finding; exits
# non-zero when a target found something (crash, sanitizer report, exception other than
# prisme::Error, an input running over 10 s, more than 2 GB allocated or resident).
#
#   fuzz/run.sh [--seconds N] [--target NAME] [--build DIR]
#
# NAME is scene, obj, spectrum, bfc, exr, png or pbrt (default: all). Reproducers of findings are
# copied to DIR/findings/<target>/; rerun one with DIR/<target>_fuzzer FILE. The
# Jakob-Hanika table is taken from build/ (or $PRISME_RGB2SPEC_TABLE) when it exists.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
seconds=30
all=(scene obj spectrum bfc exr png pbrt)
targets=()
# An option that takes a value, given last without one.
needs_value() { [ $# -ge 2 ] || { echo "run.sh: $1 needs a value" >&2; exit 2; }; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) needs_value "$@"; seconds="$2"; shift 2 ;;
    --target) needs_value "$@"; targets+=("$2"); shift 2 ;;
    --build) needs_value "$@"; build="$2"; shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/{/^#/{s/^# \{0,1\}//;p}}' "$0"; exit 0 ;;
    *) echo "fuzz/run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  if [[ ! -d "$root/fuzz/corpus/$t" ]]; then
    echo "fuzz/run.sh: unknown target '$t' (one of: ${all[*]})" >&2
    exit 2
  fi
done
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz/run.sh: --seconds takes a positive whole number, not '$seconds'" >&2
  exit 2
fi

# A directory already configured for fuzzers (scripts/test-sanitized.sh builds the tests and
# the fuzzers in one) is reused as it is; anything else is configured for the fuzzers alone.
if ! grep -qs '^PRISME_BUILD_FUZZERS:BOOL=ON$' "$build/CMakeCache.txt"; then
  table="${PRISME_RGB2SPEC_TABLE:-$root/build/generated/rgb2spec_srgb.bin}"
  table_arg=()
  [[ -f "$table" ]] && table_arg=(-DPRISME_RGB2SPEC_TABLE="$table")
  cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS=-gline-tables-only -DPRISME_BUILD_FUZZERS=ON -DPRISME_BUILD_TESTS=OFF \
    -DPRISME_BUILD_BENCHMARKS=OFF "${table_arg[@]}" >/dev/null
fi
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/%/_fuzzer}"

work="$(mktemp -d "${TMPDIR:-/tmp}/prisme_fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# intercept_tls_get_addr=0: see scripts/test-sanitized.sh (a clang 14 runtime bug at exit).
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:intercept_tls_get_addr=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
[[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]] &&
  export ASAN_SYMBOLIZER_PATH="${ASAN_SYMBOLIZER_PATH:-/usr/lib/llvm-14/bin/llvm-symbolizer}"

failed=()
for t in "${targets[@]}"; do
  mkdir -p "$work/$t/artifacts"
  cp -r "$root/fuzz/corpus/$t" "$work/$t/corpus"
  status=0
  # OpenEXR 3.1 allocates a string attribute's declared size (an int32, up to 2 GiB) before
  # reading it, and a corrupt header can declare that much; the read then fails and prisme
  # reports the error (`prisme diff` on such a file: "Early end of file", exit 1, 1.8 GB
  # peak). The exr target's RSS limit leaves room for that one transient block, while
  # -malloc_limit_mb still flags any single allocation larger than an int32 size can claim.
  rss=2048
  [[ $t == exr ]] && rss=3072
  "$build/${t}_fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb="$rss" \
    -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/$t/artifacts/" \
    "$work/$t/corpus" >"$work/$t/log" 2>&1 || status=$?
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t/log" | tail -n 1)"
  shopt -s nullglob
  found=("$work/$t/artifacts"/*)
  shopt -u nullglob
  if [[ $status -ne 0 || ${#found[@]} -gt 0 ]]; then
    mkdir -p "$build/findings/$t"
    for f in "${found[@]}"; do cp "$f" "$build/findings/$t/"; done
    echo "$t: FINDING after ${execs:-?} executions (exit $status); reproducers in $build/findings/$t/"
    grep -m 12 -E "ERROR|SUMMARY|runtime error|uncaught|#[0-9]+ " "$work/$t/log" | sed 's/^/  /' || true
    cp "$work/$t/log" "$build/findings/$t/log.txt"
    failed+=("$t")
  else
    echo "$t: ${execs:-?} executions in ${seconds} s, no finding"
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz/run.sh: findings in ${failed[*]}" >&2
  exit 1
fi
