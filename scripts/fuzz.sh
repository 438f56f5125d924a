#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (build-fuzz/, instrumented, under ASan and UBSan) and
# runs each for SECONDS (default 60) on a corpus seeded from tests/data (its URDFs too), the shipped hands and robots, and
# assimp's test models (../shared/data/assimp-test-models or $GRASPKIT_FUZZ_SEEDS, when there). Exits non-zero
# when a target crashes, trips a sanitizer or hangs; the input that did it is left in build-fuzz/crashes/.
# Needs clang and libFuzzer (Debian: clang, libclang-rt-14-dev) besides the packages of scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
root=$PWD
out=build-fuzz

# -O1 and line tables only: what libFuzzer and the sanitizers need, at half the compile time of -O2 -g. CGAL's and
# Eigen's assertions stay on.
CC=clang CXX=clang++ cmake -S . -B "$out" -DCMAKE_BUILD_TYPE=Fuzz -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" \
  -DGRASPKIT_FUZZ=ON -DGRASPKIT_BUILD_CLI=OFF -DGRASPKIT_BUILD_TESTS=OFF -DGRASPKIT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$out" -j"$(nproc)" --target fuzz_targets

# Seeds: each target's own kind of input, small files only (libFuzzer grows inputs from them).
models=${GRASPKIT_FUZZ_SEEDS:-$root/../shared/data/assimp-test-models}
seed() {  # seed TARGET FILE...
  mkdir -p "$out/corpus/$1"
  local target=$1 f
  shift
  for f in "$@"; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 65536 ] && cp "$f" "$out/corpus/$target/$(basename "$f").$(cksum <"$f" | cut -d' ' -f1)"
  done
  return 0
}
shopt -s nullglob globstar nocaseglob
for format in obj off ply stl; do
  seed "fuzz_$format" tests/data/*."$format" "$models"/**/*."$format"
done
seed fuzz_file "$models"/**/*
seed fuzz_hand grasp/hands/*.json
seed fuzz_robot grasp/robots/*.json
seed fuzz_urdf tests/data/urdf/*.urdf
mkdir -p "$out/corpus/fuzz_contacts" "$out/corpus/fuzz_split"
echo '{"contacts": [{"position": [1, 0, 0], "normal": [1, 0, 0]}, {"position": [-0.5, 0.866, 0], "normal": [-0.5, 0.866, 0]}, {"position": [-0.5, -0.866, 0], "normal": [-0.5, -0.866, 0]}], "mu": 0.5, "cone_edges": 8}' \
  >"$out/corpus/fuzz_contacts/three.json"
printf '\001\010\010\010\020\000\000' >"$out/corpus/fuzz_split/two_boxes"
shopt -u nocaseglob

mkdir -p "$out/crashes"
status=0
for target in fuzz_obj fuzz_off fuzz_ply fuzz_stl fuzz_file fuzz_hand fuzz_robot fuzz_urdf fuzz_contacts fuzz_split; do
  log="$out/$target.log"
  if ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$out/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$out/crashes/$target-" "$out/corpus/$target" >"$log" 2>&1; then
    verdict=ok
  else
    verdict=CRASH
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  printf '%-14s %-5s %10s runs %8s/s\n' "$target" "$verdict" "${runs:-0}" "${rate:-0}"
  grep -h -m1 '^Done [0-9]* runs in' "$log" || true  # libFuzzer's own last word
  [ "$verdict" = ok ] || tail -40 "$log"
done
exit $status
