#!/usr/bin/env bash
# The bus paths of the firmware and the simulator under AddressSanitizer + UBSan, in one guest
# boot, where the timing-bound e2e tests cannot run them: under QEMU's TCG the Debug ASan
# firmware misses supervision periods by the hundred (hostsim/vcan/vcan_test.cmake). The same
# paths as those tests take (faults of every kind, foreign frames, noise, garbage from another
# sender, hot reloads of different and of broken rules, SIGUSR1, link down/up, SIGINT),
# at 20 Hz and with stale and deadline bounds the emulated sanitized firmware keeps, checked for
# correctness only: every answer exact, every counter equal to the bus mirror's, clean exits. A
# sanitizer finding aborts the process (-fno-sanitize-recover=all; LeakSanitizer at exit), so it
# shows as a non-zero exit of the firmware or the simulator.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
shipped="$E2E_SRC/rules/ur5e_stability.fcl"
rules="$E2E_TMP/rules.fcl"
cp "$shipped" "$rules"
swapped="$E2E_TMP/swapped.fcl"
sed -e 's/THEN stability IS high/THEN stability IS @/' -e 's/THEN stability IS less/THEN stability IS high/' \
  -e 's/THEN stability IS @/THEN stability IS less/' "$shipped" >"$swapped"
cmp -s "$shipped" "$swapped" && e2e_fail "the conclusions were not swapped"
# Measured under TCG on a 2-core host with two compilers running: the Debug ASan firmware took
# 32 ms per sample (p50; p99 285 ms), so at 50 Hz it fell seconds behind and the simulator's
# 3 s drain missed the last answers; at 20 Hz it still lagged up to 2.8 s behind the bus. So:
# 20 Hz input, 50 ms supervision, stale after 1 s, the deadline at its longest (one period),
# and a 30 s drain so that an answer the emulator delays is still checked, never counted lost.
# No stall is injected: whether a lagging firmware calls a stall stale is timing, which
# e2e_faults and e2e_stale check in the release build; here the stale path runs at start-up.
# readme-tests: bus-paths 50=50000/1000 1=1000000/1000000
timing=(supervision_period_us=50000 stale_timeout_us=1000000 deadline_us=50000)
conf=$(E2E_RULES=$rules e2e_config sanitized "${timing[@]}")
conf_swapped=$(E2E_RULES=$swapped e2e_config expect_swapped "${timing[@]}")
slow=(--rate 20 --drain-ms 30000)  # readme-tests: bus-paths 20
# start_firmware CONFIG: as e2e_start_firmware, then waits for its first STATUS frame: the
# sanitized start-up takes seconds here, and a signal sent before it would find no handler.
start_firmware() {
  e2e_start_firmware "$1"
  timeout 60 candump -n 1 "$E2E_IFACE,191:7FF" >/dev/null ||
    e2e_fail "the firmware sent no STATUS within 60 s"
}

# 1. Every fault kind but the stall, foreign frames and noise, on a firmware of its own so that its
#    counters can be compared with this run's bus mirror, cause by cause. Against the fault
#    definitions too only where the run is comparable: a sender starved between two samples
#    can make the mirror resync where the definitions count a gap (measured once in six runs
#    here), so --allow-mismatch keeps that from failing the run, and the answers are checked
#    below instead. e2e_faults holds the definitions in the release build.
start_firmware "$conf"
e2e_hostsim --config "$conf" "${slow[@]}" --trajectory postures --hold 1.2 \
  --faults drop=1,crc=1,duplicate=1,reorder=1,truncate=1,gap=1,burst=1,foreign=1 \
  --burst-length 4 --noise 1 --allow-mismatch || e2e_fail "faults: stiffis-hostsim reported a failure"
e2e_stop_firmware
expect_eq "faults: mismatched samples" "$(hs mismatches)" 0
expect_eq "faults: lost answers" "$(hs lost)" 0
expect_ge "faults: answered" "$(hs answered)" 100
expect_ge "faults: firmware stale events (the silence before the first sample)" "$(fw stale_events)" 1
for c in incomplete_samples bad_crc wrong_dlc duplicates out_of_order foreign_frames \
         sequence_gaps samples_missed; do
  expect_eq "faults: firmware $c (as the bus mirror)" "$(fw $c)" "$(hs bus_$c)"
done
expect_eq "faults: firmware results" "$(fw results)" "$(hs answered)"

start_firmware "$conf"

# 2. Hot reload of rules whose answers differ, then of a broken file (the new rules stay).
cp "$swapped" "$rules"
kill -HUP "$E2E_FW_PID"
e2e_wait_log 'SIGHUP: rules reloaded from' 1 "different rules adopted" 60
e2e_hostsim --config "$conf_swapped" "${slow[@]}" --trajectory postures --hold 0.4 ||
  e2e_fail "after the reload: stiffis-hostsim reported a failure"
expect_eq "swapped rules: mismatched samples" "$(hs mismatches)" 0
sed 's/IS/IZ/' "$shipped" >"$rules"
kill -HUP "$E2E_FW_PID"
e2e_wait_log 'SIGHUP: reload rejected' 1 "broken rules rejected" 60
kill -USR1 "$E2E_FW_PID"
e2e_wait_log 'stiffis-firmware summary: running \(SIGUSR1\)' 1 "live summary printed" 60
e2e_hostsim --config "$conf_swapped" "${slow[@]}" --trajectory postures --hold 0.4 ||
  e2e_fail "after the rejected file: stiffis-hostsim reported a failure"
expect_eq "rejected file: mismatched samples (the swapped rules still answer)" "$(hs mismatches)" 0
expect_eq "rejected file: lost answers" "$(hs lost)" 0

# 3. The interface down and up under traffic: both sides reopen. The samples sent while the
#    link is down are never answered, so a 30 s drain would wait its whole length for them; 5 s
#    still covers the sanitized firmware's lag (2.8 s at most, measured) for every other answer.
e2e_hostsim_start --config "$conf_swapped" --rate 20 --drain-ms 5000 --trajectory postures \
  --hold 1.6 --max-loss 100000
sleep 2
ip link set "$E2E_IFACE" down
sleep 1
ip link set "$E2E_IFACE" up
e2e_hostsim_wait
expect_eq "link down/up: mismatched samples" "$(hs mismatches)" 0
expect_ge "link down/up: simulator's send socket reopens" "$(hs tx_reopens)" 1

# 4. Another sender's garbage on every input ID while samples flow. Last: a garbage LOAD or
#    PROCESS frame with a valid CRC by chance (measured: it happens) changes the latched load or
#    damping, which this run's mirror follows but a later run's expectations would not.
e2e_hostsim_start --config "$conf_swapped" "${slow[@]}" --trajectory postures --hold 1.6
# The flood starts with the simulator's first frame (its sanitized start-up takes seconds here).
timeout 60 candump -n 1 "$E2E_IFACE,110:7FF" >/dev/null || e2e_fail "garbage: the simulator sent nothing"
flood_pids=()
for id in 110 111 112 113 114; do
  cangen "$E2E_IFACE" -I "$id" -L r -D r -g 20 -n 25 -p 10 &
  flood_pids+=("$!")
  e2e_stop_at_exit "$!"
done
for pid in "${flood_pids[@]}"; do wait "$pid" || e2e_fail "cangen exited with $?"; done
kill -0 "$E2E_HS_PID" 2>/dev/null ||
  e2e_fail "garbage: the flood outlasted the simulator: its bus mirror missed part of it"
e2e_hostsim_wait
expect_eq "garbage: mismatched samples" "$(hs mismatches)" 0
expect_eq "garbage: lost answers" "$(hs lost)" 0
# readme-tests: bus-paths 125
expect_eq "garbage: frames of other senders seen" "$(hs other_senders_frames)" 125

e2e_stop_firmware
expect_ge "firmware: reopens after the link came back" "$(fw reopens)" 1
e2e_pass e2e_sanitized "firmware cycles $(fw cycles), results $(fw results)"
