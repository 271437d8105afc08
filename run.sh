#!/usr/bin/env bash
# rtgi's two commands.
#   ./run.sh demo [rtgi-demo options]   install what is missing, build (Release), run the demo
#   ./run.sh test                        the same set-up, then every test and the mutation run;
#                                        exit code = result
# Other verbs for developers: setup (install + build only), build, bench [rtgi-bench options],
# mutations [NAME...] (break the code on purpose, the tests must notice: tests/mutations/),
# pictures [--size WxH] [--out DIR] (the front page's pictures: scripts/pictures.sh).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${RTGI_BUILD_DIR:-$root/build}"
jobs="$(nproc 2>/dev/null || echo 2)"
# ccache (CMakeLists.txt uses it when installed): paths under the checkout hashed relative to
# it, and the build folder left out of the hash, so a fresh clone elsewhere (CI) and each of
# the test, sanitizer and fuzz builds reuse what an earlier build compiled.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1

say() { printf '\033[1m[run.sh]\033[0m %s\n' "$*" >&2; }

install_packages() {
  local missing=()
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done < "$root/packages.txt"
  ((${#missing[@]})) || return 0
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=()
  [[ $(id -u) -eq 0 ]] || sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

configure_and_build() {
  if [[ ! -f "$build/CMakeCache.txt" ]]; then
    say "configuring (Release) in $build"
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  say "building with $jobs jobs"
  cmake --build "$build" -j "$jobs"
}

have_display() { [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; }
strict() { [[ -n "${RTGI_STRICT:-}" && "${RTGI_STRICT}" != 0 ]]; }

# Under RTGI_STRICT=1 (CI) the scenes the tests need must be there; say so before building.
require_scenes() {
  local scenes="${RTGI_SCENES:-$root/../shared/scenes}" missing=()
  for f in sponza/sponza.obj sibenik/sibenik.obj sibenik-3ds/sibenik.3DS cornell-box/CornellBox-Original.obj; do
    [[ -f "$scenes/$f" ]] || missing+=("$f")
  done
  ((${#missing[@]} == 0)) && return 0
  say "RTGI_STRICT=1 and the test scenes are missing from $scenes: ${missing[*]}"
  say "put the shared scenes beside the checkout (../shared/scenes) or set RTGI_SCENES"
  exit 1
}

# ctest's summary of what did not run: skips are listed and counted, never silent.
report_skips() {
  local log="$1" skipped
  skipped="$(grep -cE '\(Skipped\)$' "$log" || true)"
  if ((skipped > 0)); then
    say "$skipped tests skipped:"
    grep -E '\(Skipped\)$' "$log" >&2 || true
  else
    say "no test skipped"
  fi
}

run_tests() {
  local status=0
  # Under a virtual X server, so the tests that open a real GLFW window run too.
  say "running the test suite${RTGI_STRICT:+ (RTGI_STRICT=$RTGI_STRICT: missing data fails)}"
  local log="$build/ctest.log" display=()
  have_display || display=(xvfb-run -a -s "-screen 0 1280x1024x24")
  (cd "$build" && "${display[@]}" ctest --output-on-failure -j "$jobs" --timeout 900) 2>&1 | tee "$log" || status=1
  report_skips "$log"
  if [[ -x "$root/tests/sanitize.sh" ]]; then
    say "sanitizer runs (ASan + UBSan + leaks, TSan) and fuzz smoke"
    "$root/tests/sanitize.sh" "$build-sanitize" || status=1
  fi
  # Last, the suite's own test: every break in tests/mutations/ must make its tests fail.
  say "mutation run (tests/mutations/README.md)"
  "$root/tests/mutations/mutate.sh" || status=1
  return $status
}

verb="${1:-}"
[[ $# -gt 0 ]] && shift
case "$verb" in
  demo)
    install_packages
    configure_and_build
    if have_display; then
      exec "$build/apps/demo/rtgi-demo" "$@"
    else
      say "no display: rendering headless"
      exec "$build/apps/demo/rtgi-demo" --headless --screenshot "${RTGI_SCREENSHOT:-rtgi-demo.png}" "$@"
    fi
    ;;
  test)
    strict && require_scenes
    install_packages
    configure_and_build
    run_tests
    ;;
  setup) install_packages; configure_and_build ;;
  build) configure_and_build ;;
  bench)
    install_packages
    configure_and_build
    exec "$build/benchmarks/rtgi-bench" "$@"
    ;;
  fuzz) exec "$root/fuzz/long.sh" "$@" ;;
  pictures)
    install_packages
    configure_and_build
    exec "$root/scripts/pictures.sh" --demo "$build/apps/demo/rtgi-demo" "$@"
    ;;
  mutations)
    install_packages
    exec "$root/tests/mutations/mutate.sh" "$@"
    ;;
  *)
    echo "usage: ./run.sh demo [rtgi-demo options] | ./run.sh test | ./run.sh setup | ./run.sh bench [options] | ./run.sh fuzz [SECONDS] | ./run.sh mutations [NAME...] | ./run.sh pictures [--size WxH] [--out DIR]" >&2
    exit 2
    ;;
esac
