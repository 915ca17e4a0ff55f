#!/usr/bin/env bash
# Stale input: three stalls of 80 ms against a 20 ms stale timeout and a 2 ms supervision
# period. Each must be reported on the bus (STATUS state 1) no earlier than the timeout and no
# later than one supervision period after it, measured on the bus (kernel timestamps of our last
# sample completed on the bus before the stall, and of the first stale STATUS). Then, in the same
# guest boot, `stiffis plan`'s trajectory of the polishing raster is played with 0 mismatches.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
timeout_us=20000
period_us=2000
conf=$(e2e_config stale stale_timeout_us=$timeout_us supervision_period_us=$period_us)
e2e_start_firmware "$conf"
e2e_hostsim --config "$conf" --rate 500 --trajectory postures --hold 0.3 --faults stall=3 \
  --stall-ms 80 || e2e_fail "stiffis-hostsim reported a failure"
e2e_stop_firmware

expect_eq "stale episodes caused by the stalls" "$(hs stale_in_stalls)" 3
expect_ge "earliest detection (us)" "$(hs stale_detect_min_us)" "$timeout_us"
# Tolerance: the tick that sees the timeout is at most one period late by its schedule, plus
# however late the supervision thread woke for it (the firmware measures every wake-up: its
# maximum is taken, so on a quiet host the bound stays tight and on a starved guest it follows
# what the scheduler did, not what the firmware decided); the STATUS it sends then reaches the
# bus after the thread's own send, which under user-mode Linux on a loaded 2-core host took up
# to 2.4 ms (measured at load 3.3; a native kernel: tens of us): 3 ms are allowed for that.
# bound = timeout + period + latest wake-up + 3 ms.
sched_allowance_us=3000
wake_max_ns=$(awk '$1 == "supervision_latency_ns" { for (i = 2; i < NF; i++) if ($i == "max") print $(i + 1) }' "$E2E_FW_SUMMARY")
e2e_number "firmware: supervision wake-up latency max (ns)" "$wake_max_ns"
expect_le "latest detection (us)" "$(hs stale_detect_max_us)" \
  "$((timeout_us + period_us + wake_max_ns / 1000 + sched_allowance_us))"
# The firmware also counts the silence before the first sample and after the last, and any
# episode of its own (hostsim reports those as spontaneous: a starved sender).
expect_eq "firmware: stale_events (start + episodes + end)" "$(fw stale_events)" "$(($(hs stale_episodes) + 2))"
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0

# The planner's trajectory in the same guest boot (issue 12; a boot of its own would cost ~10 s):
# `stiffis plan` on the shipped polishing raster, the trajectory it writes played on the bus,
# every answer exact. 300 samples, 0.6 s at 500 Hz.
plan="$E2E_TMP/plan.csv"
"$E2E_BIN/stiffis" plan --robot ur5e --tool 0,100,150 --raster polish --points 300 --seconds 12 \
  --out "$plan" >"$E2E_TMP/plan-summary.txt" 2>&1 || e2e_fail "stiffis plan: $(cat "$E2E_TMP/plan-summary.txt")"
conf=$(e2e_config plan)
e2e_start_firmware "$conf"
e2e_hostsim --config "$conf" --rate 500 --trajectory "csv:$plan" ||
  e2e_fail "stiffis-hostsim reported a failure on the planned trajectory"
e2e_stop_firmware
expect_eq "plan: samples sent" "$(hs samples)" 300
expect_eq "plan: mismatched samples" "$(hs mismatches)" 0
expect_eq "plan: lost answers" "$(hs lost)" 0
expect_eq "plan: answered" "$(hs answered)" "$(hs expected_answers)"
expect_eq "plan: firmware results" "$(fw results)" "$(hs answered)"
e2e_pass e2e_stale "and the planned raster: $(cut -d';' -f2 "$E2E_TMP/plan-summary.txt")"
