# Sourced by the tests of an installed copy. install_build BUILD PREFIX LOG installs the build
# folder into a fresh PREFIX (cmake --install's output in LOG), or exits 77 (ctest: skipped)
# when a program that cmake --install needs is not built.
install_build() {
  local build="$1" prefix="$2" log="$3" exe
  for exe in apps/demo/rtgi-demo apps/convert/rtgi-convert benchmarks/rtgi-bench; do
    if [[ ! -x "$build/$exe" ]]; then
      echo "SKIP: $build/$exe not built (cmake --install needs every installed program)"
      exit 77
    fi
  done
  rm -rf "$prefix"
  mkdir -p "$(dirname "$prefix")" "$(dirname "$log")"
  cmake --install "$build" --prefix "$prefix" > "$log"
}
