#!/usr/bin/env bash
# The installed package stands alone: install the build into a staging prefix, hide the
# source tree (RTGI_NO_SOURCE_TREE=1), and run the installed rtgi-demo headless with its
# overlay (shaders from <prefix>/share/rtgi/shaders, the font from fonts-dejavu-core) and a
# shipped scene file found in <prefix>/share/rtgi/scenes. Its picture is checked: the
# default scene matches the demo's golden (tests/golden/demo) within DemoTest's tolerance.
# (The overlay frame is not compared: its text is the frame's own timing.)
#   install_test.sh <build-dir> <staging-dir>
set -euo pipefail
build="$1"
prefix="$2"
source "$(dirname "$0")/install_build.sh"
install_build "$build" "$prefix" "$prefix.install.log"
for f in bin/rtgi-demo bin/rtgi-convert bin/rtgi-bench share/rtgi/shaders/gbuffer.vert share/rtgi/shaders/text.frag \
         share/rtgi/scenes/default.json share/rtgi/scenes/sponza.json lib/cmake/rtgi/rtgiConfig.cmake \
         lib/cmake/rtgi/rtgiConfigVersion.cmake lib/cmake/rtgi/rtgiTargets.cmake include/rtgi/render/CRenderDevice.h; do
  [[ -e "$prefix/$f" ]] || { echo "FAIL: $prefix/$f not installed"; exit 1; }
done
out="$(cd / && RTGI_NO_SOURCE_TREE=1 "$prefix/bin/rtgi-demo" --headless --frames 2 --size 64x48 --overlay \
        --scene default.json --print-paths --screenshot "$prefix/shot.png" 2>&1)" || { echo "FAIL: installed rtgi-demo: $out"; exit 1; }
echo "$out"
grep -q "shaders $prefix/share/rtgi/shaders" <<<"$out" || { echo "FAIL: shaders not from the install prefix"; exit 1; }
grep -q "rtgi-demo: 2 frames 64x48" <<<"$out" || { echo "FAIL: no statistics line"; exit 1; }
[[ -s "$prefix/shot.png" ]] || { echo "FAIL: no screenshot"; exit 1; }

# idiff (openimageio-tools) exits 0 when the pictures agree within -fail and -failpercent
# (-warn 1: no warning level, only the failure thresholds decide).
command -v idiff >/dev/null || { echo "FAIL: idiff not installed (openimageio-tools)"; exit 1; }
same_picture() {   # same_picture WHAT ACTUAL EXPECTED [idiff thresholds]
  local what="$1" actual="$2" expected="$3"
  shift 3
  idiff -q -warn 1 "$@" "$actual" "$expected" >"$actual.idiff" 2>&1 && return 0
  cat "$actual.idiff"
  echo "FAIL: $what: $actual differs from $expected"
  exit 1
}
(cd / && RTGI_NO_SOURCE_TREE=1 "$prefix/bin/rtgi-demo" --headless --size 256x256 --frames 30 \
   --screenshot "$prefix/default-scene-256.png" >/dev/null 2>&1) || { echo "FAIL: installed rtgi-demo at 256x256"; exit 1; }
# DemoTest's kRenderTolerance: 3 of 255 in a channel, at most 0.2 % of the pixels beyond.
golden="$(cd "$(dirname "$0")/../golden/demo" && pwd)/default-scene-256.png"
same_picture "the installed demo's default scene" "$prefix/default-scene-256.png" "$golden" -fail 0.0118 -failpercent 0.2
echo "PASS: installed rtgi-demo ran from $prefix and drew the build's pictures"
