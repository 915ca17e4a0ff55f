#!/usr/bin/env bash
# stiffis-firmware on a real vcan, with can-utils as the independent client (no stiffis code on
# the sending/receiving side): start the firmware with the shipped config and rules, send one
# joint sample with cansend (CRC computed here), candump the answers and check them field by
# field; then hot-reload a good rule file whose answers differ and a bad one with SIGHUP (the
# same sample after each) and stop with SIGTERM, checking the answers, the STATUS flags and the
# summary counters.
#
#   firmware_vcan_test.sh FIRMWARE SOURCE_DIR     (run inside hostsim/vcan/vcan-sandbox)
# readme-tests: firmware
set -uo pipefail

firmware=${1:?firmware binary}
source_dir=${2:?source dir}
iface=${STIFFIS_CAN_IFACE:?run me inside hostsim/vcan/vcan-sandbox}
work=$(mktemp -d)
fw_pid=
dump_pid=
trap 'kill "$fw_pid" "$dump_pid" 2>/dev/null; rm -rf "$work"' EXIT
failures=0
check() {  # check DESCRIPTION CONDITION...
  local what=$1
  shift
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what" >&2; failures=$((failures + 1)); fi
}

# CRC-8 SAE J1850 over ID low, ID high, data bytes 0..6 (the protocol's frame CRC).
crc8() {
  local crc=0xFF b i
  for b in "$@"; do
    crc=$(((crc ^ b) & 0xFF))
    for i in 1 2 3 4 5 6 7 8; do
      if ((crc & 0x80)); then crc=$((((crc << 1) ^ 0x1D) & 0xFF)); else crc=$(((crc << 1) & 0xFF)); fi
    done
  done
  echo $((crc ^ 0xFF))
}
check "crc8 check value of \"123456789\" is 0x4B" test "$(crc8 49 50 51 52 53 54 55 56 57)" = 75

# One JOINTS frame for CAN ID $1, angles $2 $3 (urad), sequence $4, as cansend's ID#HEX.
joints_frame() {
  local id=$1 a=$(($2 & 0xFFFFFF)) b=$(($3 & 0xFFFFFF)) seq=$4
  local bytes=($((a & 0xFF)) $(((a >> 8) & 0xFF)) $(((a >> 16) & 0xFF))
               $((b & 0xFF)) $(((b >> 8) & 0xFF)) $(((b >> 16) & 0xFF)) "$seq")
  local crc
  crc=$(crc8 $((id & 0xFF)) $((id >> 8)) "${bytes[@]}")
  printf '%03X#' "$id"
  printf '%02X' "${bytes[@]}" "$crc"
  echo
}
# Little-endian uint16 at byte offset $2 of the 16-hex-digit payload $1.
u16() { echo $((16#${1:$(($2 * 2 + 2)):2}${1:$(($2 * 2)):2})); }
u8() { echo $((16#${1:$(($2 * 2)):2})); }

# The shipped config on this run's interface, with a private copy of the shipped rules. Normal
# scheduling, a 100 ms sample span and a 200 ms stale timeout: user-mode Linux has one slow
# virtual CPU, where two SCHED_FIFO threads starve canplayer/candump, and on a loaded host
# canplayer's back-to-back frames arrive milliseconds apart and a 2 ms tick can wake tens of
# ms late (the span and stale rules themselves are unit-tested).
cp "$source_dir/rules/ur5e_stability.fcl" "$work/rules.fcl"
sed -e "s|^can_interface = .*|can_interface = $iface|" \
    -e "s|^rule_file = .*|rule_file = $work/rules.fcl|" \
    -e "s|^priority = .*|priority = 0|" \
    -e "s|^sample_span_us = .*|sample_span_us = 100000|" \
    -e "s|^stale_timeout_us = .*|stale_timeout_us = 200000|" \
    -e "s|^stats_interval_s = .*|stats_interval_s = 1|" \
    "$source_dir/firmware/stiffis.conf" >"$work/stiffis.conf"

candump -L "$iface,190:7FC" >"$work/dump.log" 2>"$work/candump.err" &
dump_pid=$!
"$firmware" --config "$work/stiffis.conf" --summary "$work/summary.txt" 2>"$work/firmware.err" &
fw_pid=$!
sleep 0.5
check "firmware is running" kill -0 "$fw_pid"

# The study's posture 3 in urad: -3.47 38.67 12.19 48.79 25.62 -5.29 deg.
urad() { awk -v d="$1" 'BEGIN { printf "%d", (d < 0 ? -1 : 1) * int((d < 0 ? -d : d) * 3.141592653589793 / 180 * 1e6 + 0.5) }'; }
q=($(urad -3.47) $(urad 38.67) $(urad 12.19) $(urad 48.79) $(urad 25.62) $(urad -5.29))
seq=42
# One process sends the three frames back to back, as a robot controller does (three cansend
# processes would be milliseconds apart: longer than the sample span the firmware accepts).
send_sample() {  # send_sample SEQUENCE
  {
    echo "(0.000000) $iface $(joints_frame 0x110 "${q[0]}" "${q[1]}" "$1")"
    echo "(0.000000) $iface $(joints_frame 0x111 "${q[2]}" "${q[3]}" "$1")"
    echo "(0.000000) $iface $(joints_frame 0x112 "${q[4]}" "${q[5]}" "$1")"
  } >"$work/sample.log"
  canplayer -t -g 0 -I "$work/sample.log"
  sleep 0.3
}
send_sample $seq
# Live statistics: SIGUSR1 prints the summary (one sample so far) and the firmware runs on.
kill -USR1 "$fw_pid"
sleep 0.3
check "firmware still runs after SIGUSR1" kill -0 "$fw_pid"

# Hot reload: a good file whose answers differ (the shipped conclusions swapped, high <-> less),
# the same posture again (sequence 43), then a broken file and the posture once more (44): 43
# must show the new rules, 44 the same as 43 (the rejected file kept them).
sed -e 's/THEN stability IS high/THEN stability IS @/' -e 's/THEN stability IS less/THEN stability IS high/' \
  -e 's/THEN stability IS @/THEN stability IS less/' "$source_dir/rules/ur5e_stability.fcl" >"$work/rules.fcl"
kill -HUP "$fw_pid"
sleep 0.3
send_sample 43
echo "FUNCTION_BLOCK broken VAR_INPUT x : REAL" >"$work/rules.fcl"
kill -HUP "$fw_pid"
sleep 0.3
send_sample 44
# Well after the stale timeout STATUS must say stale again.
kill -TERM "$fw_pid"
wait "$fw_pid"
fw_rc=$?
fw_pid=
sleep 0.2
kill "$dump_pid" 2>/dev/null
wait "$dump_pid" 2>/dev/null
dump_pid=

echo "--- firmware stderr"; cat "$work/firmware.err"
check "firmware exits 0 after SIGTERM" test "$fw_rc" -eq 0

payload_of() { grep " $iface $1#" "$work/dump.log" | sed -n "${2:-1}p" | sed 's/.*#//'; }
result=$(payload_of 190)
indices=$(payload_of 192)
echo "RESULT  $result"
echo "INDICES $indices"
check "exactly three RESULT (sequences 42, 43, 44)" test "$(grep -c " $iface 190#" "$work/dump.log")" -eq 3
check "exactly three INDICES" test "$(grep -c " $iface 192#" "$work/dump.log")" -eq 3
result_new=$(payload_of 190 2)
result_kept=$(payload_of 190 3)
echo "RESULT after the good reload     $result_new"
echo "RESULT after the rejected reload $result_kept"
if [ -n "$result" ] && [ -n "$result_new" ] && [ -n "$result_kept" ]; then
  check "RESULT 2 answers sequence 43" test "$(u8 "$result_new" 6)" -eq 43
  check "RESULT 3 answers sequence 44" test "$(u8 "$result_kept" 6)" -eq 44
  # The kernel's fields do not depend on the rules; the stability must (swapped conclusions).
  check "same posture, same stiffness and deformation after the reload" \
    test "${result_new:0:8}" = "${result:0:8}"
  check "the reloaded rules answer differently (stability ${result:8:4} -> ${result_new:8:4})" \
    test "${result_new:8:4}" != "${result:8:4}"
  check "after the rejected file the reloaded rules still answer" \
    test "${result_kept:0:12}" = "${result_new:0:12}"
fi
if [ -n "$result" ] && [ -n "$indices" ]; then
  check "RESULT answers sequence 42" test "$(u8 "$result" 6)" -eq $seq
  check "INDICES answers sequence 42" test "$(u8 "$indices" 6)" -eq $seq
  check "RESULT CRC" test "$(u8 "$result" 7)" -eq "$(crc8 0x90 0x01 $(for i in 0 1 2 3 4 5 6; do u8 "$result" $i; done))"
  check "INDICES CRC" test "$(u8 "$indices" 7)" -eq "$(crc8 0x92 0x01 $(for i in 0 1 2 3 4 5 6; do u8 "$indices" $i; done))"
  k=$(u16 "$result" 0)      # 0.1 N/mm
  dp=$(u16 "$result" 2)     # 0.1 um
  stab=$(u16 "$result" 4)   # 0.001
  # Hooke's law with |F| = 50 N: k [N/mm] x |dp| [mm] = 50, within the fields' quantization.
  check "working stiffness x deformation = 50 N (k=$k dp=$dp)" \
    awk -v k="$k" -v d="$dp" 'BEGIN { p = (k / 10) * (d / 1e4); exit !(p > 49.5 && p < 50.5) }'
  check "stability in the rules' universe [0.0361, 32.61] ($stab)" test "$stab" -ge 36 -a "$stab" -le 32610
  # Along the load axis k_n = 1 / (u^T C_t u) >= |F| / |dp| (|dp| also has off-axis parts).
  check "normal stiffness along the load axis >= working stiffness" \
    test "$(u16 "$indices" 0)" -ge $((k - 1))
  check "condition number >= 1" test "$(u16 "$indices" 4)" -ge 100
fi

# STATUS: stale before the sample, ok with sequence 42 right after it, flags for both reloads.
# One awk pass (forking per frame is far too slow inside user-mode Linux).
status_report=$(awk -v iface="$iface" -v seq=$seq '
  function byte(p, i,   h) {
    h = toupper(substr(p, 2 * i + 1, 2))
    return (index("0123456789ABCDEF", substr(h, 1, 1)) - 1) * 16 + index("0123456789ABCDEF", substr(h, 2, 1)) - 1
  }
  $2 == iface && $3 ~ /^191#/ {
    p = substr($3, 5); n++
    state = byte(p, 0); f = byte(p, 2)
    for (b = 0; b < 6; b++) if (int(f / 2 ^ b) % 2) seen[b] = 1
    if (n == 1) first = state
    if (state == 0 && byte(p, 6) == seq && !answered) {
      answered = 1; compute = byte(p, 4) + 256 * byte(p, 5)
    }
    last = state
  }
  END {
    for (b = 0; b < 6; b++) if (seen[b]) flags += 2 ^ b
    printf "count=%d first=%d answered=%d compute=%d last=%d flags=%d\n",
           n, first, answered, compute, last, flags
  }' "$work/dump.log")
echo "STATUS: $status_report"
field() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" <<<"$status_report"; }
check "STATUS every period" test "$(field count)" -ge 100
check "first STATUS says stale input (no sample yet)" test "$(field first)" -eq 1
check "a STATUS with state ok for sequence 42" test "$(field answered)" -eq 1
check "its compute time is non-zero" test "$(field compute)" -gt 0
check "last STATUS is stale again" test "$(field last)" -eq 1
check "STATUS flag 'rules reloaded' seen" test $(($(field flags) & 1)) -ne 0
check "STATUS flag 'reload rejected' seen" test $(($(field flags) & 2)) -ne 0

echo "--- summary"; cat "$work/summary.txt"
value() { awk -v k="$1" '$1 == k { print $2 }' "$work/summary.txt"; }
check "summary: cycles 3" test "$(value cycles)" = 3
check "summary: results 3" test "$(value results)" = 3
check "summary: indices 3" test "$(value indices)" = 3
check "summary: bad_crc 0" test "$(value bad_crc)" = 0
check "summary: reloads_accepted 1" test "$(value reloads_accepted)" = 1
check "summary: reloads_rejected 1" test "$(value reloads_rejected)" = 1
check "summary: rules_reloaded 1" test "$(value rules_reloaded)" = 1
check "summary: stale_events 4 (the start, after each of the three samples)" test "$(value stale_events)" = 4
check "summary lists compute time percentiles" grep -q '^compute_time_ns  *p50 [0-9]* p99 [0-9]* max [0-9]* count 3$' "$work/summary.txt"
live_cycles=$(awk '/^# stiffis-firmware summary: running \(SIGUSR1\)/ { live = 1; next }
                  /^# / { live = 0 } live && $1 == "cycles" { print $2 }' "$work/firmware.err")
check "SIGUSR1 printed one live summary, after sample 42 only (cycles '$live_cycles')" \
  test "$live_cycles" = 1
check "a stats line at least once a second (stats_interval_s = 1)" \
  grep -Eq '^stiffis-firmware: stats: up [0-9.]+ s, cycles [0-3], results [0-3], ' "$work/firmware.err"
check "rejected reload logged as FILE:LINE:COL" grep -q "^$work/rules.fcl:[0-9]*:[0-9]*: error: " "$work/firmware.err"

if [ "$failures" -ne 0 ]; then
  echo "--- candump"; cat "$work/dump.log" | head -n 20
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all checks passed"
