#!/usr/bin/env bash
# examples/minimal as another project builds it: install this build into a fresh prefix,
# configure and build the example against that prefix alone (a fresh build folder,
# CMAKE_PREFIX_PATH), run it with the source tree hidden so its shaders can only come from
# <prefix>/share/rtgi, and check the picture it writes (rtgi-minimal-check).
#   minimal_example_test.sh <build-dir> <work-dir> <checker>
set -euo pipefail
build="$1"
work="$2"
check="$3"
source_dir="$(cd "$(dirname "$0")/../.." && pwd)"
source "$(dirname "$0")/install_build.sh"
rm -rf "$work"
prefix="$work/prefix"
install_build "$build" "$prefix" "$work/install.log"

# The compiler of the engine's build, and its compiler cache, so the example's one object is cheap.
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
launcher="$(cache_value CMAKE_CXX_COMPILER_LAUNCHER)"
[[ -n "$launcher" ]] || launcher="$(cache_value RTGI_CCACHE)"
[[ "$launcher" == *NOTFOUND ]] && launcher=""
cmake -S "$source_dir/examples/minimal" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$(cache_value CMAKE_CXX_COMPILER)" \
      -DCMAKE_C_COMPILER="$(cache_value CMAKE_C_COMPILER)" ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} \
      > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; echo "FAIL: examples/minimal does not configure against $prefix"; exit 1; }
found="$(sed -n 's/^rtgi_DIR:[A-Z]*=//p' "$work/build/CMakeCache.txt")"
[[ "$found" == "$prefix/"* ]] || { echo "FAIL: find_package(rtgi) took $found, not the package in $prefix"; exit 1; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; echo "FAIL: examples/minimal does not build"; exit 1; }

(cd / && RTGI_NO_SOURCE_TREE=1 "$work/build/rtgi-minimal" "$work/minimal.png") || { echo "FAIL: rtgi-minimal failed"; exit 1; }
"$check" "$work/minimal.png"
# A build with the Vulkan backend exports it as rtgi::vulkan, and the example renders on it.
if [[ -f "$build/backends/vulkan/librtgi_backend_vulkan.a" ]]; then
  grep -q "add_library(rtgi::vulkan " "$prefix"/lib*/cmake/rtgi/rtgiTargets.cmake || { echo "FAIL: the package does not export rtgi::vulkan"; exit 1; }
  (cd / && RTGI_NO_SOURCE_TREE=1 "$work/build/rtgi-minimal" "$work/minimal-vulkan.png" vulkan) || { echo "FAIL: rtgi-minimal on vulkan failed"; exit 1; }
  "$check" "$work/minimal-vulkan.png"
fi
