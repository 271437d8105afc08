#!/bin/sh
# Builds the fuzzers (clang, ASan+UBSan, libFuzzer) in their own build folder and runs
# each for FUZZ_SECONDS (default 20), seeded from real files. Exit non-zero on a finding.
#   fuzz/smoke.sh [build-dir]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-fuzz}
seconds=${FUZZ_SECONDS:-20}
scenes=${RTGI_SCENES:-$root/../shared/scenes}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DRTGI_BUILD_FUZZERS=ON -DRTGI_BUILD_TESTS=OFF \
  -DRTGI_BUILD_BENCHMARKS=OFF -DRTGI_SANITIZE=ON >/dev/null
cmake --build "$build" --target rtgi_fuzz_obj rtgi_fuzz_3ds rtgi_fuzz_md2 -j2
seed() { # fmt, files...
  dir="$build/corpus-$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do
    # Small seeds keep executions fast; big scenes contribute their first 64 KiB.
    [ -f "$f" ] && head -c 65536 "$f" > "$dir/$(basename "$f")" || true
  done
  echo "$dir"
}
m=/usr/share/assimp/models
c_obj=$(seed obj $m/OBJ/*.obj $m/invalid/*.obj "$scenes"/cornell-box/CornellBox-Original.obj)
c_3ds=$(seed 3ds $m/3DS/*.3ds $m/3DS/*.3DS /usr/share/glmark2/models/cube.3ds)
c_md2=$(seed md2 $m/MD2/*.md2)
status=0
for fmt in obj 3ds md2; do
  eval corpus=\$c_$fmt
  # Crash artifacts and new corpus entries land in the build folder, never the source tree.
  mkdir -p "$build/artifacts-$fmt"
  echo "fuzzing $fmt for ${seconds}s (corpus $corpus, artifacts $build/artifacts-$fmt/)"
  log="$build/fuzz-$fmt.log"
  if (cd "$build" && "$build/fuzz/rtgi_fuzz_$fmt" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len=262144 -print_final_stats=1 -artifact_prefix="$build/artifacts-$fmt/" "$corpus") >"$log" 2>&1; then
    tail -n 3 "$log"
  else
    tail -n 40 "$log"
    echo "fuzzing $fmt FAILED (log: $log)"
    status=1
  fi
done
exit $status
