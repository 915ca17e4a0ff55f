#!/usr/bin/env bash
# 10,000 joint samples end to end at 1 kHz (10 s): the firmware must answer every one, and every
# RESULT/INDICES frame must equal, bit for bit, the in-process pipeline's after quantization.
# The trajectory mixes the study's postures with LOAD/PROCESS changes (CSV), random postures
# over the whole joint range (saturated fields, singular postures) and the polishing raster.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
conf=$(e2e_config run)
e2e_start_firmware "$conf"
e2e_hostsim --config "$conf" --rate 1000 --samples 10000 --segment-seconds 4.9 \
  --trajectory "csv:$E2E_SRC/hostsim/trajectories/study_postures.csv,random,polish" \
  || e2e_fail "stiffis-hostsim reported a failure"
e2e_stop_firmware

expect_eq "samples sent" "$(hs samples)" 10000
expect_eq "samples complete on the bus" "$(hs complete)" 10000
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0
expect_eq "answered" "$(hs answered)" "$(hs expected_answers)"
expect_ge "answered" "$(hs answered)" 9900
expect_eq "stray answers" "$(hs stray_answers)" 0
expect_eq "firmware: complete samples" "$(fw cycles)" 10000
expect_eq "firmware: results" "$(fw results)" "$(hs answered)"
for c in incomplete_samples bad_crc wrong_dlc duplicates out_of_order sequence_gaps \
  rx_overflow_drops answer_send_dropped; do
  expect_eq "firmware: $c" "$(fw $c)" 0
done
echo "e2e_ten_thousand: PASS (latency p50 $(hs latency_p50_us) us, p99 $(hs latency_p99_us) us, max $(hs latency_max_us) us)"
