#!/usr/bin/env bash
# The e2e helpers must be able to fail: each case below sources e2e_lib.sh in a fresh bash,
# writes a fake hostsim summary and firmware summary, runs a few lines of a test and must end
# with the stated exit status and, when failing, the stated reason on stderr. No bus needed.
#
#   e2e_lib_test.sh SOURCE_DIR
# shellcheck disable=SC2016  # the case bodies are evaluated later, inside the case
set -uo pipefail
src=${1:?usage: e2e_lib_test.sh SOURCE_DIR}
lib="$src/tests/e2e/e2e_lib.sh"
failures=0

# run_case NAME WANT_RC STDERR_PATTERN BODY: BODY runs after the fake summaries are written.
run_case() {
  local name=$1 want=$2 pattern=$3 body=$4 out err rc
  out=$(mktemp) err=$(mktemp)
  bash -c '
    source "$1" /nonexistent-bin "$2"
    echo "hostsim-summary samples=100 answered=100 mismatches=0 lost=0 stale_detect_max_us=23456 rate_hz=499.5 last_lost_sample=-1 bad=nan empty=" >"$E2E_HS_LOG"
    printf "# stiffis-firmware summary\ncycles                     100\nresults                    100\ncompute_time_ns            p50 1 p99 2 max 3 count 100\n" >"$E2E_FW_SUMMARY"
    eval "$3"' case "$lib" "$src" "$body" >"$out" 2>"$err"
  rc=$?
  if [ "$want" -eq 0 ] && [ "$rc" -ne 0 ]; then
    echo "FAIL: $name: exit $rc, expected success"; sed 's/^/  | /' "$err"; failures=$((failures + 1))
  elif [ "$want" -ne 0 ] && [ "$rc" -eq 0 ]; then
    echo "FAIL: $name: passed, expected a failure"; sed 's/^/  | /' "$out"; failures=$((failures + 1))
  elif [ -n "$pattern" ] && ! grep -q -- "$pattern" "$err"; then
    echo "FAIL: $name: stderr lacks '$pattern'"; sed 's/^/  | /' "$err"; failures=$((failures + 1))
  else
    echo "ok: $name (exit $rc)"
  fi
  rm -f "$out" "$err"
}

# Good values pass, including decimals and negatives.
run_case "present keys, equal" 0 "" 'expect_eq "answered" "$(hs answered)" "$(fw results)"'
run_case "present keys, within bounds" 0 "" '
  expect_le "latest detection" "$(hs stale_detect_max_us)" 25000
  expect_ge "rate" "$(hs rate_hz)" 499.5
  expect_le "last lost" "$(hs last_lost_sample)" 0
  expect_eq "arithmetic on a present key" "$(($(hs samples) + 2))" 102'
# The holes of issue 14, item 1: both keys missing, an empty value under a bound.
run_case "both keys missing in expect_eq" 1 "hostsim summary has no 'nothere'" \
  'expect_eq "x" "$(hs nothere)" "$(hs nothere_either)"'
run_case "missing key under expect_le" 1 "hostsim summary has no 'stale_detect_maximum_us'" \
  'expect_le "latest detection" "$(hs stale_detect_maximum_us)" 25000'
run_case "missing firmware counter" 1 "firmware summary has no 'stale_events'" \
  'expect_eq "stale events" "$(fw stale_events)" "$(($(hs samples) + 2))"'
run_case "key present with an empty value" 1 "hostsim summary has no 'empty'" \
  'expect_ge "empty" "$(hs empty)" 0'
run_case "empty literal under expect_le" 1 "is not a number" 'expect_le "empty" "" 5'
run_case "empty limit under expect_ge" 1 "is not a number" 'expect_ge "limit" 5 ""'
run_case "empty values in expect_eq" 1 "empty value" 'expect_eq "two empties" "" ""'
run_case "non-number in the summary" 1 "'nan' is not a number" \
  'expect_eq "same garbage" "$(hs bad)" "$(hs bad)"'
run_case "non-number counter in the firmware summary" 1 "'p50' is not a number" \
  'expect_ge "compute" "$(fw compute_time_ns)" 0'
run_case "non-number literal under expect_ge" 1 "is not a number" 'expect_ge "word" abc 1'
run_case "a bound that fails" 1 "23456 > 22000" \
  'expect_le "latest detection" "$(hs stale_detect_max_us)" 22000'
run_case "a decimal bound that fails" 1 "499.5 < 499.75" 'expect_ge "rate" "$(hs rate_hz)" 499.75'
run_case "a negative bound that fails" 1 "\-1 < 0" 'expect_ge "last lost" "$(hs last_lost_sample)" 0'
# A key is the whole name before "=": lost is not last_lost_sample; the last summary line wins.
run_case "whole key names, last summary line" 0 "" '
  echo "hostsim-summary samples=7 lost=3" >>"$E2E_HS_LOG"
  expect_eq "lost" "$(hs lost)" 3
  expect_eq "samples" "$(hs samples)" 7'
run_case "a missing key used in arithmetic only fails at exit" 1 "E2E FAILED at exit" \
  'echo "stale events expected: $(($(hs nothere) + 2))"'
run_case "no hostsim summary at all" 1 "hostsim summary has no 'samples'" \
  'rm -f "$E2E_HS_LOG"; expect_ge "samples" "$(hs samples)" 1'
run_case "no firmware summary at all" 1 "firmware summary has no 'cycles'" \
  'rm -f "$E2E_FW_SUMMARY"; expect_ge "cycles" "$(fw cycles)" 1'
run_case "e2e_pass with a missing key in its detail" 1 "hostsim summary has no 'latency_p50_us'" \
  'e2e_pass e2e_fake "p50 $(hs latency_p50_us) us"'
run_case "e2e_pass after good reads" 0 "" 'e2e_pass e2e_fake "answered $(hs answered)"'
# Read directly, outside a command substitution, a missing key stops the test at once.
run_case "direct read of a missing key stops the test" 1 "hostsim summary has no 'nothere'" \
  'hs nothere >/dev/null; echo "not reached" >&2; exit 0'

if [ "$failures" -ne 0 ]; then
  echo "$failures case(s) failed" >&2
  exit 1
fi
echo "e2e_lib_test: all cases behaved"
