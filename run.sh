#!/usr/bin/env bash
# rtgi's two commands.
#   ./run.sh demo [rtgi-demo options]   install what is missing, build (Release), run the demo
#   ./run.sh test                        the same set-up, then every test; exit code = result
# Other verbs for developers: setup (install + build only), build, bench [rtgi-bench options].
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${RTGI_BUILD_DIR:-$root/build}"
jobs="$(nproc 2>/dev/null || echo 2)"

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

run_tests() {
  local status=0
  # Under a virtual X server, so the tests that open a real GLFW window run too.
  say "running the test suite"
  if have_display; then
    (cd "$build" && ctest --output-on-failure -j "$jobs" --timeout 900) || status=1
  else
    (cd "$build" && xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j "$jobs" --timeout 900) || status=1
  fi
  if [[ -x "$root/tests/sanitize.sh" ]]; then
    say "sanitizer run (ASan + UBSan) and fuzz smoke"
    "$root/tests/sanitize.sh" "$build-sanitize" || status=1
  fi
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
  *)
    echo "usage: ./run.sh demo [rtgi-demo options] | ./run.sh test | ./run.sh setup | ./run.sh bench [options] | ./run.sh fuzz [SECONDS]" >&2
    exit 2
    ;;
esac
