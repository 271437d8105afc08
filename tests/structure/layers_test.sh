#!/usr/bin/env bash
# Layers point one way: each engine layer includes only itself and the layers below it, and
# a backend includes only the render interface and core (design.md: apps -> engine ->
# render interface <- backends). Fails listing every include that points the wrong way.
set -u
root=${1:?usage: layers_test.sh SOURCE_DIR}
cd "$root" || exit 2

# layer: the engine folders it may include from (its own included).
declare -A allowed=(
  [engine/core]="core"
  [engine/render]="core render"
  [engine/model]="core model"
  [engine/framegraph]="core render framegraph"
  [engine/scene]="core render model scene"
  [engine/reference]="core reference"
  [engine/ao]="core render model scene framegraph ao"
  [engine/app]="core render model scene framegraph ao reference app"
  [backends]="core render gl null"
)
engine_parts="core render model framegraph scene reference ao app gl null"

status=0
for layer in "${!allowed[@]}"; do
  [[ -d $layer ]] || { echo "layers: $layer is missing"; status=1; continue; }
  while IFS= read -r hit; do
    part=${hit#*#include \"}
    part=${part%%/*}
    [[ " $engine_parts " == *" $part "* ]] || continue        # a file of the same folder, a library
    [[ " ${allowed[$layer]} " == *" $part "* ]] && continue
    echo "layers: $layer may not include $part/: $hit"
    status=1
  done < <(grep -rn --include='*.h' --include='*.cpp' '^#include "[a-z]*/' "$layer")
done
[[ $status == 0 ]] && echo "layers: every include points down"
exit $status
