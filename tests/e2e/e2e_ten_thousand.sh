#!/usr/bin/env bash
# At least 10,000 joint samples end to end at RATE_HZ (third argument; 500, the UR e-Series
# rate, by default; CTest also runs it at 1 kHz): the firmware must answer every one, and every
# RESULT/INDICES frame must equal, bit for bit, the in-process pipeline's after quantization.
# The trajectory mixes the study's postures with LOAD/PROCESS changes (CSV), random postures
# over the whole joint range (saturated fields, singular postures) and the polishing raster.
#
# At least 10,000 complete on the bus: 10,050 are sent. A sample counts as not delivered whole
# only when the kernel's own receive timestamps show its three frames spread wider than the
# sample span (the guest descheduled by a loaded host in the middle of one sendmmsg; seen 0..2
# in 10,000 on this 2-core machine). Those are bounded (<= 25), and the firmware must count
# them exactly as the simulator's bus mirror does. Every sample that arrived whole must be
# answered, exactly: zero lost, zero mismatched, nothing unexplained.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
rate_hz=${3:-500}
pause_s=0.3
sent=10050
conf=$(e2e_config run)
e2e_start_firmware "$conf"
# Twice during the run the firmware is held off the CPU for 0.3 s (SIGSTOP/SIGCONT: what a
# higher-priority task or RT throttling does to it): ~450 input frames pile up at 500 Hz (~900
# at 1 kHz), more than the kernel's default receive buffer keeps (~280), fewer than the
# configured 1 MiB does (~2,700). Every one of them must still be answered, late but exactly.
(
  # 6 s and 13.3 s into the 20 s run at 500 Hz; the same fractions of it at other rates.
  for delay_s in $(awk -v r="$rate_hz" 'BEGIN { print 6 * 500 / r, 7 * 500 / r }'); do
    sleep $delay_s
    kill -STOP "$E2E_FW_PID" 2>/dev/null || exit 0
    sleep "$pause_s"
    kill -CONT "$E2E_FW_PID" 2>/dev/null || exit 0
  done
) &
pauses_pid=$!
e2e_hostsim --config "$conf" --rate "$rate_hz" --samples $sent --segment-seconds 4.9 \
  --trajectory "csv:$E2E_SRC/hostsim/trajectories/study_postures.csv,random,polish" \
  || e2e_fail "stiffis-hostsim reported a failure"
wait "$pauses_pid" || true
e2e_stop_firmware

expect_eq "samples sent" "$(hs samples)" "$sent"
spread=$(hs bus_spread_samples)
expect_le "samples the host spread wider than the span on the bus" "$spread" 25
expect_eq "samples complete on the bus" "$(hs complete)" "$((sent - spread))"
expect_ge "samples complete on the bus" "$(hs complete)" 10000  # readme-tests: end-to-end 10,000
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0
expect_eq "answered" "$(hs answered)" "$(hs expected_answers)"
expect_ge "answered" "$(hs answered)" 9900
expect_eq "stray answers" "$(hs stray_answers)" 0
expect_eq "firmware: complete samples" "$(fw cycles)" "$(hs complete)"
expect_eq "firmware: results" "$(fw results)" "$(hs answered)"
# Spread samples: the firmware's view of them equals the mirror's, counter by counter.
for c in incomplete_samples out_of_order sequence_gaps; do
  expect_eq "firmware: $c (as the bus mirror)" "$(fw $c)" "$(hs bus_$c)"
done
# The pauses happened (each is 150 supervision periods of 2 ms) and cost no frame.
expect_ge "firmware: supervision periods missed (the two pauses)" "$(fw missed_periods)" 290
for c in bad_crc wrong_dlc duplicates rx_overflow_drops answer_send_dropped; do
  expect_eq "firmware: $c" "$(fw $c)" 0
done
e2e_pass e2e_ten_thousand \
  "latency p50 $(hs latency_p50_us) us, p99 $(hs latency_p99_us) us, max $(hs latency_max_us) us"
