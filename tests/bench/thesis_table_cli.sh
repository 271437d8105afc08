#!/usr/bin/env bash
# rtgi-bench's command line without a GL device: --thesis-table's help lists every option,
# its errors name the option (exit 2) wherever --thesis-table stands, and other arguments
# still go to Google Benchmark.
#   thesis_table_cli.sh RTGI_BENCH
set -uo pipefail
bench="$1"
fail() { echo "FAIL: $*"; exit 1; }

help="$("$bench" --thesis-table --help 2>&1)" || fail "--thesis-table --help exited with $?"
for option in --help --thesis-table --frames --size --no-scaling --no-extra --write --allow-load --save --before; do
  grep -qF -- "$option" <<<"$help" || fail "--help does not list $option"
done

expect_usage_error() {  # NAMED ARGS...: exit 2 and a message naming NAMED
  local named="$1"
  shift
  local out rc
  out="$("$bench" "$@" 2>&1)"
  rc=$?
  ((rc == 2)) || fail "$* exited with $rc, not 2"
  grep -qF -- "rtgi-bench --thesis-table: $named" <<<"$out" || grep -qF -- "not expected: $named" <<<"$out" ||
    fail "$*: the message does not name $named: $out"
}
expect_usage_error --bogus --thesis-table --bogus
expect_usage_error --size --write unused.md --size 2 --thesis-table
expect_usage_error --frames --frames 0 --thesis-table --no-extra

# A --before file that is missing or not JSON is refused before any GL work, naming it.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
printf '{"format": "rtgi-bench --thesis-table passes 1", "size": ' >"$tmp/broken.json"
printf '{"format": "something else", "size": "64x64", "renderer": "x", "cells": []}' >"$tmp/other.json"
for bad in "$tmp/missing.json" "$tmp/broken.json" "$tmp/other.json"; do
  out="$("$bench" --thesis-table --before "$bad" 2>&1)"
  rc=$?
  ((rc == 1)) || fail "--before $bad exited with $rc, not 1: $out"
  grep -qF -- "--before $bad" <<<"$out" || fail "--before $bad: the message does not name the file: $out"
done
grep -qF -- "/format" <<<"$("$bench" --thesis-table --before "$tmp/other.json" 2>&1)" || fail "a foreign file's message does not name /format"

# --write makes the committed report: on a busy machine (RTGI_QUIET_LOAD=-1 makes any load
# one) it is refused before any GL work, naming the load and --allow-load, nothing written.
# (--before a missing file: a run that is not refused, a break, stops at once on it.)
out="$(RTGI_QUIET_LOAD=-1 "$bench" --thesis-table --frames 2 --size 64x64 --write "$tmp/report.md" --before "$tmp/none.json" 2>&1)"
rc=$?
((rc == 1)) || fail "--write on a busy machine exited with $rc, not 1: $out"
grep -qF -- "the one-minute load average is" <<<"$out" || fail "the refusal does not name the load: $out"
grep -qF -- "--allow-load" <<<"$out" || fail "the refusal does not name --allow-load: $out"
[[ ! -e "$tmp/report.md" ]] || fail "a refused --write wrote $tmp/report.md"

list="$("$bench" --benchmark_list_tests=true --benchmark_filter='^Frame/Smoke/' 2>&1)" ||
  fail "Google Benchmark's own flags were refused"
grep -q "Frame/Smoke/" <<<"$list" || fail "--benchmark_list_tests shows no Frame/Smoke case: $list"
echo PASS
