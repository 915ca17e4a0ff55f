# Shared helpers of the end-to-end tests (sourced). Each test runs on a host with a real vcan0
# (natively or inside hostsim/vcan/vcan-sandbox), starts the firmware in the background with a
# test config, drives it with stiffis-hostsim, stops it with SIGINT and compares the two
# summaries. Usage from a test: source e2e_lib.sh BIN_DIR SOURCE_DIR; then the functions below.
# E2E_KEEP=1 keeps the scratch folder (logs, configs, summaries) for a look after the run;
# through the sandbox, pass it in (vcan-sandbox --pass E2E_KEEP) and find it in the host's TMPDIR.
set -euo pipefail

E2E_BIN=${1:?usage: source e2e_lib.sh BIN_DIR SOURCE_DIR}
E2E_SRC=${2:?usage: source e2e_lib.sh BIN_DIR SOURCE_DIR}
# Absolute, because the configs written below live in the scratch folder and the firmware reads
# a relative rule_file from its config's folder (`soak.sh build/bin .` as docs/testing.md shows it).
E2E_BIN=$(cd "$E2E_BIN" 2>/dev/null && pwd || echo "$E2E_BIN")
E2E_SRC=$(cd "$E2E_SRC" 2>/dev/null && pwd || echo "$E2E_SRC")
E2E_TMP=$(mktemp -d "${TMPDIR:-/tmp}/stiffis-e2e.XXXXXX")
# The bus: hostsim/vcan/vcan-sandbox names it (vcan0 inside a guest kernel, a private name natively).
E2E_IFACE=${STIFFIS_CAN_IFACE:-vcan0}
E2E_FW_PID=""
E2E_HS_PID=""
E2E_FW_LOG="$E2E_TMP/firmware.log"
E2E_HS_LOG="$E2E_TMP/hostsim.log"
E2E_FW_SUMMARY="$E2E_TMP/firmware-summary.txt"
# Failures inside a command substitution ("$(hs key)") end only that subshell; they are written
# here, and every expect_* and the exit of the test check it (e2e_check_marks).
E2E_FAILED="$E2E_TMP/failed"
export E2E_BIN E2E_SRC E2E_TMP E2E_IFACE

E2E_BG_PIDS=()
# e2e_stop_at_exit PID: a helper process of the test's (candump, ...) that the exit stops.
e2e_stop_at_exit() { E2E_BG_PIDS+=("$1"); }

e2e_cleanup() {
  local rc=$? pid
  if [ -n "$E2E_FW_PID" ] && kill -0 "$E2E_FW_PID" 2>/dev/null; then
    kill -KILL "$E2E_FW_PID" 2>/dev/null || true
  fi
  for pid in "${E2E_BG_PIDS[@]}" ${E2E_HS_PID:-}; do kill "$pid" 2>/dev/null || true; done
  # A value read into arithmetic only, never into an expect_*, still fails the test.
  if [ "$rc" -eq 0 ] && [ -s "$E2E_FAILED" ]; then
    echo "E2E FAILED at exit: $(head -1 "$E2E_FAILED")" >&2
    rc=1
  fi
  if [ "${E2E_KEEP:-0}" = 1 ] && [ -n "${STIFFIS_VCAN_HOST_TMPDIR:-}" ]; then
    # Inside a guest the scratch folder is the guest's own tmpfs: copy it out to the host.
    cp -r "$E2E_TMP" "$STIFFIS_VCAN_HOST_TMPDIR/" && rm -rf "$E2E_TMP"
    echo "e2e: kept $STIFFIS_VCAN_HOST_TMPDIR/$(basename "$E2E_TMP")"
  elif [ "${E2E_KEEP:-0}" = 1 ]; then
    echo "e2e: kept $E2E_TMP"
  else
    rm -rf "$E2E_TMP"
  fi
  exit "$rc"
}
trap e2e_cleanup EXIT

e2e_fail() {
  echo "E2E FAILED: $*" >&2
  if [ "$BASHPID" != "$$" ]; then
    # In a subshell exit would end only the subshell: leave the mark for the test itself.
    echo "$*" >>"$E2E_FAILED"
    exit 1
  fi
  # A firmware still running is stopped the normal way first, so that its counters (where a
  # lost frame went) are in the report, not lost to the cleanup's SIGKILL.
  if [ -n "$E2E_FW_PID" ] && kill -0 "$E2E_FW_PID" 2>/dev/null; then
    kill -INT "$E2E_FW_PID" 2>/dev/null || true
    local waited=0
    while kill -0 "$E2E_FW_PID" 2>/dev/null && [ $waited -lt 50 ]; do
      sleep 0.1
      waited=$((waited + 1))
    done
  fi
  # A sanitizer report ends in its shadow-byte legend: name the finding before the tails.
  local log
  for log in "$E2E_FW_LOG" "$E2E_HS_LOG"; do
    [ -f "$log" ] && grep -E -m4 'ERROR: [A-Za-z]+Sanitizer|runtime error:|^SUMMARY: ' "$log" |
      sed "s|^|--- $(basename "$log" .log) sanitizer: |" >&2
  done
  if [ -f "$E2E_FW_LOG" ]; then echo "--- firmware log (tail)" >&2; tail -20 "$E2E_FW_LOG" >&2; fi
  if [ -f "$E2E_FW_SUMMARY" ]; then
    echo "--- firmware summary (non-zero counters)" >&2
    awk '$2 != "0"' "$E2E_FW_SUMMARY" >&2
  fi
  if [ -f "$E2E_HS_LOG" ]; then echo "--- hostsim log (tail)" >&2; tail -25 "$E2E_HS_LOG" >&2; fi
  exit 1
}

# e2e_config NAME [key=value ...]: writes $E2E_TMP/NAME.conf, the shipped config with the rule
# file made absolute, the sandbox's interface, and the given keys replaced (or added). Prints
# the path. sample_span_us is raised to 20 ms: inside a guest kernel (QEMU, UML) on a busy host the
# emulated kernel is preempted between the frames of one sendmmsg(), spreading a sample's three
# frames over milliseconds; the tests check exact counts, so the bus must not add its own.
# The shipped 1 ms span is exercised by the demo and by the firmware's own tests.
e2e_config() {
  local name=$1; shift
  local out="$E2E_TMP/$name.conf"
  local rules=${E2E_RULES:-$E2E_SRC/rules/ur5e_stability.fcl}
  sed -e "s|^rule_file *=.*|rule_file = $rules|" -e "s|^can_interface *=.*|can_interface = $E2E_IFACE|" \
    "$E2E_SRC/firmware/stiffis.conf" >"$out"
  local kv key
  for kv in sample_span_us=20000 "$@"; do
    key=${kv%%=*}
    if grep -q "^$key *=" "$out"; then
      sed -i "s|^$key *=.*|$key = ${kv#*=}|" "$out"
    else
      echo "$key = ${kv#*=}" >>"$out"
    fi
  done
  echo "$out"
}

# e2e_start_firmware CONFIG: starts stiffis-firmware in the background, waits until it runs.
e2e_start_firmware() {
  "$E2E_BIN/stiffis-firmware" --config "$1" --summary "$E2E_FW_SUMMARY" >"$E2E_FW_LOG" 2>&1 &
  E2E_FW_PID=$!
  # The firmware is up when it publishes STATUS; stiffis-hostsim waits for that itself
  # (--wait-firmware-ms). Here only make sure it did not die at start-up.
  sleep 0.3
  kill -0 "$E2E_FW_PID" 2>/dev/null || e2e_fail "firmware exited at start-up"
}

# e2e_stop_firmware: SIGINT, wait for the clean stop and its summary; fails on a non-zero exit.
# Waits 100 ms first, so the firmware has always flagged the end of traffic as stale input
# (stale_events then counts exactly: the start, every stall, the end).
e2e_stop_firmware() {
  sleep 0.1
  kill -INT "$E2E_FW_PID"
  local rc=0
  wait "$E2E_FW_PID" || rc=$?
  E2E_FW_PID=""
  [ "$rc" -eq 0 ] || e2e_fail "firmware exited with $rc after SIGINT"
  [ -s "$E2E_FW_SUMMARY" ] || e2e_fail "firmware wrote no summary"
}

# e2e_wait_log PATTERN COUNT WHAT [SECONDS]: waits until the firmware's log has COUNT lines
# matching PATTERN (grep -E), at most SECONDS (default 30) of wall time: a deadline, not a count
# of tries, because on a starved guest each try costs more than its sleep.
e2e_wait_log() {
  local deadline=$((SECONDS + ${4:-30})) seen
  while seen=$(grep -cE "$1" "$E2E_FW_LOG" 2>/dev/null) || seen=0; [ "$seen" -lt "$2" ]; do
    [ $SECONDS -lt $deadline ] ||
      e2e_fail "$3: $seen firmware log line(s) matching '$1' within ${4:-30} s, want $2"
    sleep 0.1
  done
  echo "ok: $3 (firmware log: $seen)"
}

# e2e_hostsim ARGS...: runs stiffis-hostsim (output to the log and to stdout); returns its code.
e2e_hostsim() {
  local rc=0
  "$E2E_BIN/stiffis-hostsim" --no-progress "$@" >"$E2E_HS_LOG" 2>&1 || rc=$?
  cat "$E2E_HS_LOG"
  return "$rc"
}

# e2e_hostsim_start ARGS...: runs stiffis-hostsim in the background (output to the log), for a
# test that acts on the bus or the firmware meanwhile; e2e_hostsim_wait then waits for it,
# shows its log and fails the test on a non-zero exit.
e2e_hostsim_start() {
  "$E2E_BIN/stiffis-hostsim" --no-progress "$@" >"$E2E_HS_LOG" 2>&1 &
  E2E_HS_PID=$!
}
e2e_hostsim_wait() {
  local rc=0
  wait "$E2E_HS_PID" || rc=$?
  E2E_HS_PID=""
  cat "$E2E_HS_LOG"
  [ "$rc" -eq 0 ] || e2e_fail "stiffis-hostsim exit $rc"
}

# e2e_check_marks: fails the test if a helper failed inside a command substitution.
e2e_check_marks() {
  if [ -s "$E2E_FAILED" ]; then e2e_fail "$(head -1 "$E2E_FAILED")"; fi
}

# e2e_number WHAT VALUE: fails unless VALUE is a decimal number (empty, "nan", "inf" are not).
e2e_number() {
  [[ $2 =~ ^-?[0-9]+(\.[0-9]+)?$ ]] || e2e_fail "$1: '$2' is not a number"
}

# e2e_holds A OP B: A OP B for two numbers (OP is <= or >=). Integers in the shell itself,
# decimals in awk. Under QEMU's TCG every process a check starts costs 50-200 ms of the guest's
# emulated CPU (fork, exec, page tables), several seconds per test; so the helpers here start
# none where the shell can do the work.
e2e_holds() {
  if [[ $1 =~ ^(-?)0*([0-9]+)$ ]]; then
    local a=${BASH_REMATCH[1]}${BASH_REMATCH[2]}
    if [[ $3 =~ ^(-?)0*([0-9]+)$ ]]; then
      local b=${BASH_REMATCH[1]}${BASH_REMATCH[2]}
      if [ "$2" = '<=' ]; then ((a <= b)); else ((a >= b)); fi
      return
    fi
  fi
  awk -v a="$1" -v op="$2" -v b="$3" 'BEGIN { exit !(op == "<=" ? a + 0 <= b + 0 : a + 0 >= b + 0) }'
}

# hs KEY: a value of the last hostsim-summary line; a missing key or a non-number fails the test
# (also when called as "$(hs KEY)": see E2E_FAILED).
hs() {
  local line="" words word v=""
  if [ -f "$E2E_HS_LOG" ]; then
    while IFS= read -r word; do [[ $word != "hostsim-summary "* ]] || line=$word; done <"$E2E_HS_LOG"
  fi
  read -r -a words <<<"$line"
  for word in "${words[@]}"; do [[ $word != "$1="* ]] || v=${word#*=}; done
  [ -n "$v" ] || e2e_fail "hostsim summary has no '$1'"
  e2e_number "hostsim summary '$1'" "$v"
  echo "$v"
}

# fw KEY: a counter of the firmware's stop summary (`KEY VALUE` lines, firmware/loop/summary.h);
# a missing key or a non-number fails the test, as for hs.
fw() {
  local v="" key value
  if [ -f "$E2E_FW_SUMMARY" ]; then
    while read -r key value _; do [ "$key" != "$1" ] || v=$value; done <"$E2E_FW_SUMMARY"
  fi
  [ -n "$v" ] || e2e_fail "firmware summary has no '$1'"
  e2e_number "firmware summary '$1'" "$v"
  echo "$v"
}

# expect_eq WHAT ACTUAL EXPECTED: equal strings, neither empty (two missing values are not equal).
expect_eq() {
  e2e_check_marks
  if [ -z "$2" ] || [ -z "$3" ]; then e2e_fail "$1: empty value (got '$2', expected '$3')"; fi
  if [ "$2" != "$3" ]; then e2e_fail "$1: got $2, expected $3"; fi
  echo "ok: $1 = $2"
}

# expect_le WHAT ACTUAL LIMIT (numbers, decimals allowed; anything else fails)
expect_le() {
  e2e_check_marks
  e2e_number "$1" "$2"
  e2e_number "$1 (limit)" "$3"
  e2e_holds "$2" '<=' "$3" || e2e_fail "$1: $2 > $3"
  echo "ok: $1 = $2 (<= $3)"
}

# expect_ge WHAT ACTUAL LIMIT (as expect_le)
expect_ge() {
  e2e_check_marks
  e2e_number "$1" "$2"
  e2e_number "$1 (limit)" "$3"
  e2e_holds "$2" '>=' "$3" || e2e_fail "$1: $2 < $3"
  echo "ok: $1 = $2 (>= $3)"
}

# e2e_pass NAME [DETAIL]: the last line of a test; a helper that failed unseen fails it instead.
e2e_pass() {
  e2e_check_marks
  echo "$1: PASS${2:+ ($2)}"
}
