# Sourced by the tests of an installed copy. install_build BUILD PREFIX LOG installs the build
# folder into a fresh PREFIX (cmake --install's output in LOG). When a program that
# cmake --install needs is not built it exits 77 (ctest: skipped), or 1 under RTGI_STRICT=1
# (CI), where a test that cannot run has failed.
install_build() {
  local build="$1" prefix="$2" log="$3" exe
  for exe in apps/demo/rtgi-demo apps/convert/rtgi-convert benchmarks/rtgi-bench; do
    if [[ ! -x "$build/$exe" ]]; then
      if [[ -n "${RTGI_STRICT:-}" && "${RTGI_STRICT}" != 0 ]]; then
        echo "FAIL: RTGI_STRICT=1 and $build/$exe is not built (cmake --install needs every installed program)"
        exit 1
      fi
      echo "SKIP: $build/$exe not built (cmake --install needs every installed program)"
      exit 77
    fi
  done
  rm -rf "$prefix"
  mkdir -p "$(dirname "$prefix")" "$(dirname "$log")"
  cmake --install "$build" --prefix "$prefix" > "$log"
}
