#!/usr/bin/env bash
# The vcan sandbox's own contract: exit codes, stdout/stderr kept apart, working directory,
# environment and argument quoting carried in, a vcan interface present, timeouts, concurrent
# runs isolated, and clear failures of the sandbox itself. Usage: vcan_sandbox_test.sh SANDBOX
set -uo pipefail
sandbox=$(realpath "${1:?usage: $0 path/to/vcan-sandbox}")
work=$(mktemp -d "${TMPDIR:-/tmp}/stiffis-sandbox-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
echo "sandbox mode: $("$sandbox" --which)"

# 1. One run: exit code, streams, cwd, env, quoting, interface.
mkdir -p "$work/cwd dir"
cd "$work/cwd dir" || exit 1
export STIFFIS_PROBE="a b'c\"d"
export H6_EXTRA=extra-value
"$sandbox" --pass H6_EXTRA -- bash -c '
  echo "pwd=$PWD"; echo "probe=$STIFFIS_PROBE"; echo "extra=$H6_EXTRA"; echo "arg=$0|$1"
  echo "to-stderr" >&2
  ip link show "$STIFFIS_CAN_IFACE" | grep -q "link/can" && echo "iface=ok"
  exit 7' "first arg" "second  arg" >"$work/out" 2>"$work/err"
rc=$?
cd "$work" || exit 1
[ $rc -eq 7 ] || fail "exit code $rc, want 7"
grep -qx "pwd=$work/cwd dir" "$work/out" || fail "working directory not carried: $(cat "$work/out")"
grep -qxF "probe=a b'c\"d" "$work/out" || fail "STIFFIS_* variable not carried verbatim"
grep -qx "extra=extra-value" "$work/out" || fail "--pass variable not carried"
grep -qx "arg=first arg|second  arg" "$work/out" || fail "arguments not quoted faithfully"
grep -qx "iface=ok" "$work/out" || fail "no CAN interface named by STIFFIS_CAN_IFACE"
grep -qx "to-stderr" "$work/err" || fail "stderr not streamed back"
grep -q "to-stderr" "$work/out" && fail "stderr mixed into stdout"
[ "$(grep -c . "$work/err")" -eq 1 ] || fail "unexpected stderr: $(cat "$work/err")"

# 2. Concurrent runs are isolated: each has its own bus and its own exit code.
( "$sandbox" -- bash -c 'cansend $STIFFIS_CAN_IFACE 123#01; exit 3' >"$work/a" 2>&1; echo $? >"$work/a.rc" ) &
( "$sandbox" -- bash -c 'timeout 3 candump -n 1 $STIFFIS_CAN_IFACE; exit 4' >"$work/b" 2>&1; echo $? >"$work/b.rc" ) &
wait
[ "$(cat "$work/a.rc")" = 3 ] || fail "concurrent run A: exit $(cat "$work/a.rc"): $(cat "$work/a")"
[ "$(cat "$work/b.rc")" = 4 ] || fail "concurrent run B: exit $(cat "$work/b.rc"): $(cat "$work/b")"
grep -q "123" "$work/b" && fail "run B saw run A's frame: buses are not isolated"

# 3. Timeout.
start=$(date +%s)
"$sandbox" --timeout 8 -- sleep 300 >/dev/null 2>"$work/t.err"
rc=$?
elapsed=$(($(date +%s) - start))
[ $rc -eq 124 ] || fail "timeout exit code $rc, want 124"
[ $elapsed -lt 60 ] || fail "timeout took ${elapsed}s"
grep -q "timed out" "$work/t.err" || fail "timeout not reported"

# 4. A command that does not exist: the shell's 127, not a sandbox failure.
"$sandbox" -- /nonexistent/command >/dev/null 2>&1
rc=$?
[ $rc -eq 127 ] || fail "missing command exit code $rc, want 127"

# 5. The sandbox's own failures are 125 with a reason (no boot needed).
STIFFIS_UML_KERNEL=/nonexistent/linux.uml "$sandbox" --mode uml -- true 2>"$work/k.err"
rc=$?
[ $rc -eq 125 ] || fail "missing kernel exit code $rc, want 125"
grep -q "user-mode Linux" "$work/k.err" || fail "missing kernel not explained"
"$sandbox" 2>/dev/null
[ $? -eq 125 ] || fail "no command should be 125"
"$sandbox" --bogus -- true 2>/dev/null
[ $? -eq 125 ] || fail "unknown option should be 125"

[ $failures -eq 0 ] && echo "vcan sandbox: all checks passed"
exit $((failures > 0))
