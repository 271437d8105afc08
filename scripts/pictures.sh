#!/usr/bin/env bash
# The front page's pictures (./run.sh pictures): rtgi-demo renders Sponza and Sibenik headless
# with each method below, computes the ray-traced reference AO of the same view (F9 in a
# script), and saves the final frame, the AO buffer (key 2) and the error heat map (key 7);
# they are put side by side, one PNG a row, and captioned with the method and the PSNR the
# demo printed, so no number on the page is typed by hand. The built-in scene (no --scene)
# gets a row of its final frame and AO buffer.
#
#   scripts/pictures.sh --demo EXE [--out DIR] [--size WxH] [--data DIR] [--readme FILE]
#
# --out DIR     where the pictures go (default docs/images); with --out, README.md is left
#               alone unless --readme names a file
# --size WxH    each tile's size, the demo's frame size (default 416x234: the five PNGs about 400 KB)
# --data DIR    passed to rtgi-demo: where the scenes are (default: the demo's data path)
# --readme FILE rewrite FILE's block between <!-- pictures:begin --> and <!-- pictures:end -->
#               (default README.md when --out is not given)
#
# Writes DIR/<row>.png, DIR/pictures.md (the block, paths relative to DIR) and DIR/pictures.tsv,
# one line a picture: file (relative to DIR), tiles, gap in pixels, caption. A row of T tiles of
# WxH is T*W + (T-1)*gap wide and H high; tests/docs/pictures_test.cpp checks exactly that.
# The PNGs are quantised to 64 colours (pngquant) so the committed pictures stay small.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
demo="" out="" size="416x234" readme="" data=()
usage() { echo "usage: scripts/pictures.sh --demo EXE [--out DIR] [--size WxH] [--data DIR] [--readme FILE]" >&2; exit 2; }
while (($#)); do
  case "$1" in
    --demo) demo="${2:?}"; shift 2 ;;
    --out) out="${2:?}"; shift 2 ;;
    --size) size="${2:?}"; shift 2 ;;
    --data) data=(--data "${2:?}"); shift 2 ;;
    --readme) readme="${2:?}"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "pictures: unknown option '$1'" >&2; usage ;;
  esac
done
[[ -n "$demo" && -x "$demo" ]] || { echo "pictures: --demo must name the built rtgi-demo" >&2; usage; }
[[ "$size" =~ ^([1-9][0-9]*)x([1-9][0-9]*)$ ]] || { echo "pictures: --size must be WxH" >&2; usage; }
if [[ -z "$out" ]]; then
  out="$root/docs/images"
  [[ -n "$readme" ]] || readme="$root/README.md"
fi
for tool in oiiotool:openimageio-tools pngquant:pngquant; do
  command -v "${tool%%:*}" >/dev/null || { echo "pictures: ${tool%%:*} missing (Debian package ${tool#*:}; ./run.sh setup installs it)" >&2; exit 1; }
done

say() { printf '[pictures] %s\n' "$*" >&2; }
die() { say "ERROR: $*"; exit 1; }
gap=4
mkdir -p "$out"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# A cache of its own: the reference is computed by this run, not taken from an older build's.
export XDG_CACHE_HOME="$tmp/cache"
: >"$tmp/pictures.tsv"

# compose NAME TILE... : the tiles side by side, 8-bit RGB, quantised, as DIR/NAME.png.
compose() {
  local name="$1" args=() t
  shift
  for t in "$@"; do args+=("$t" --ch R,G,B); done
  oiiotool "${args[@]}" --mosaic:pad=$gap "$#x1" -d uint8 -o "$tmp/$name-row.png"
  # --strip: oiiotool writes its command line, this machine's paths, into the PNG's metadata.
  pngquant --force --strip --speed 1 --nofs --output "$out/$name.png" 64 "$tmp/$name-row.png"
}

# demo LOG ARGS...: runs rtgi-demo headless; its output in LOG, the run's end on failure.
demo() {
  local log="$1"
  shift
  "$demo" --headless --size "$size" "${data[@]}" "$@" >"$log" 2>&1 || { tail -n 20 "$log" >&2; die "rtgi-demo $* failed"; }
}

# The AO the statistics line ends with: ", ao ssao 16 samples blurred, radius 0.5, view error".
method_of() { sed -n 's/.*, ao \(.*\), radius \([^,]*\), view .*/\1, radius \2/p' "$1" | tail -n 1; }

# row LABEL SCENE METHOD: final frame, AO buffer and error heat map of one scene and method.
# The reference starts once 8 frames have been accumulated (what temporal methods show), and
# --wait-reference holds the next frame until it is done; the camera stays still throughout.
row() {
  local label="$1" scene="$2" method="$3" name
  name="$(tr 'A-Z ' 'a-z-' <<<"$label")-$method"
  say "$label, $method"
  cat >"$tmp/$name.txt" <<SCRIPT
8 key F9 down
9 key F9 up
11 screenshot $tmp/$name-final.png
12 key 2 down
13 key 2 up
14 screenshot $tmp/$name-ao.png
15 key 7 down
16 key 7 up
17 screenshot $tmp/$name-error.png
SCRIPT
  demo "$tmp/$name.log" --scene "$scene" --method "$method" --frames 18 --wait-reference --script "$tmp/$name.txt"
  local metrics
  metrics="$(sed -n 's/.*reference AO [0-9]*x[0-9]* radius [^:]*: \(PSNR [^;]*\);.*/\1/p' "$tmp/$name.log")"
  [[ -n "$metrics" ]] || { tail -n 20 "$tmp/$name.log" >&2; die "$label, $method: the demo printed no reference PSNR"; }
  compose "$name" "$tmp/$name-final.png" "$tmp/$name-ao.png" "$tmp/$name-error.png"
  printf '%s\t3\t%s\t**%s**, %s: %s\n' "$name.png" "$gap" "$label" "$(method_of "$tmp/$name.log")" "$metrics" >>"$tmp/pictures.tsv"
}

# The built-in scene moves, so its two pictures come from two runs of the same frame.
builtin_row() {
  say "built-in scene"
  local v
  for v in final ao; do demo "$tmp/builtin-$v.log" --frames 30 --view "$v" --screenshot "$tmp/builtin-$v.png"; done
  compose builtin "$tmp/builtin-final.png" "$tmp/builtin-ao.png"
  printf '%s\t2\t%s\t**The built-in scene** (frame 30), %s: final frame and AO buffer\n' builtin.png "$gap" \
    "$(method_of "$tmp/builtin-ao.log")" >>"$tmp/pictures.tsv"
}

for method in ssao gtao rtao; do row Sponza sponza/sponza.obj "$method"; done
for method in ssao gtao rtao; do row Sibenik sibenik/sibenik.obj "$method"; done
builtin_row

# The block: a line of what the tiles are, then each picture with its caption under it.
block() {   # block PREFIX: image paths prefixed with PREFIX (the folder, seen from the page)
  local prefix="$1" file tiles g caption
  echo "<!-- pictures:begin: written by ./run.sh pictures (scripts/pictures.sh); do not edit -->"
  echo "Left to right: the final frame, the AO buffer, and the AO's error against the ray-traced"
  echo "reference AO of the same view (blue: too little occlusion, white: exact, red: too much)."
  echo "PSNR of the AO as sRGB visibility. Tiles of ${size}, rendered headless by rtgi-demo on"
  echo "$(sed -n 's/.*frames [0-9]*x[0-9]*, \(.*\)): mean .*/\1)/p' "$tmp/builtin-ao.log" | head -n 1)."
  while IFS=$'\t' read -r file tiles g caption; do
    local alt="final frame, AO buffer"
    ((tiles < 3)) || alt+=", error heat map"
    printf '\n![%s: %s](%s%s)\n\n%s\n' "${file%.png}" "$alt" "$prefix" "$file" "$caption"
  done <"$tmp/pictures.tsv"
  echo "<!-- pictures:end -->"
}
cp "$tmp/pictures.tsv" "$out/pictures.tsv"
block "" >"$out/pictures.md"
while IFS=$'\t' read -r file tiles g caption; do
  echo "picture $out/$file: $tiles tiles of $size, gap $g: $caption"
done <"$out/pictures.tsv"

if [[ -n "$readme" ]]; then
  grep -q '^<!-- pictures:begin' "$readme" && grep -q '^<!-- pictures:end -->' "$readme" ||
    die "$readme has no <!-- pictures:begin --> ... <!-- pictures:end --> block to rewrite"
  prefix="$(realpath --relative-to="$(dirname "$readme")" "$out")/"
  block "$prefix" >"$tmp/block.md"
  awk -v block="$tmp/block.md" '
    /^<!-- pictures:begin/ { while ((getline l < block) > 0) print l; skip = 1; next }
    /^<!-- pictures:end -->/ { skip = 0; next }
    !skip' "$readme" >"$tmp/readme.md"
  cat "$tmp/readme.md" >"$readme"
  say "rewrote the pictures block of $readme"
fi
