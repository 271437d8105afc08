#!/usr/bin/env bash
# The demo's frame rate in a window with its render scale (docs/demo.md, "Render scale"): the
# built-in scene and Sponza at 1280x720 under Xvfb, following the default 30 fps and at scale 1,
# 400 frames each; the frames after the two-second settle, from --print-render-scale's lines.
#   scripts/render-scale-fps.sh [BUILD_DIR]     (default build/; run it on a quiet machine)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
demo="${1:-$root/build}/apps/demo/rtgi-demo"
[[ -x "$demo" ]] || { echo "render-scale-fps: no $demo (./run.sh build)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

run() {  # LABEL DEMO-ARGS...
  local label="$1"
  shift
  xvfb-run -a -s "-screen 0 1280x1024x24" "$demo" --size 1280x720 --frames 400 --print-render-scale "$@" >"$tmp/$label.log" 2>&1
  python3 - "$label" "$tmp/$label.log" <<'PY'
import re, statistics, sys
label, log = sys.argv[1], sys.argv[2]
frames = [(float(t), float(ms), float(s)) for t, ms, s in
          re.findall(r'at ([0-9.]+) s: ([0-9.]+) ms, render scale ([0-9.]+)', open(log).read())]
after = [f for f in frames if f[0] - frames[0][0] >= 2.0]
ms = [f[1] for f in after]
q = statistics.quantiles(ms, n=4)
span = after[-1][0] - after[0][0]
print(f"{label}: {len(after)} frames in {span:.1f} s after the settle: {len(after) / span:.1f} fps; "
      f"frame ms median {statistics.median(ms):.1f} (quartiles {q[0]:.1f}-{q[2]:.1f}); scales {sorted(set(f[2] for f in after))}")
PY
}

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
run builtin
run builtin-scale-1 --render-scale 1
run sponza --scene sponza.json
run sponza-scale-1 --scene sponza.json --render-scale 1
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
