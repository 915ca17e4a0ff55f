#!/usr/bin/env bash
# A foreign node on our input IDs (issue 15): the measured scenario, reproduced. 60 valid
# samples 20 ms apart; half a period after each one, 6 undecodable frames (random DLC and data)
# on the JOINTS IDs and on IDs of no message of ours; a quarter period (5 ms) after 4 of them, a
# well-formed JOINTS frame of a "foreign node": valid CRC, in-range angles, a counter half the
# counter space away from the stream (hostsim/sim/fault_plan.h, fault `foreign`). The span is
# the 8 ms of the measurement. Before the fix, the first foreign frame became the counter
# reference and the valid frames after it were "late" until a 100 ms silence that a busy bus
# never has: 23 of 60 answered.
#
# No foreign frame overlaps a sample here, so every sample may be answered; 2 of 60 are allowed
# to go unanswered for the bus itself (a user-mode Linux guest descheduled in the middle of one
# sendmmsg spreads a sample beyond the span; hostsim then reports it as bus_spread, not lost).
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
samples=60  # readme-tests: end-to-end 60
foreign=4
# Stale timeout 50 ms: at 50 Hz the shipped 10 ms would flag every period as stale input.
# readme-tests: end-to-end 8=8000/1000
conf=$(e2e_config foreign sample_span_us=8000 stale_timeout_us=50000)
e2e_start_firmware "$conf"
# readme-tests: end-to-end 50
e2e_hostsim --config "$conf" --rate 50 --samples "$samples" --trajectory postures --hold 0.3 \
  --faults "foreign=$foreign" --noise 6 || e2e_fail "stiffis-hostsim reported a failure"
e2e_stop_firmware

expect_eq "injected foreign frames" "$(hs injected_foreign)" "$foreign"
expect_ge "noise frames on the JOINTS IDs" "$(($(hs noise_bad_crc) + $(hs noise_wrong_dlc)))" 100
expect_eq "mismatched samples" "$(hs mismatches)" 0
# readme-tests: end-to-end 2 58=60-2
expect_ge "valid samples answered" "$(hs answered)" $((samples - 2))
expect_eq "firmware: results" "$(fw results)" "$(hs answered)"
expect_eq "firmware: foreign_frames" "$(fw foreign_frames)" "$foreign"
expect_eq "firmware: bad_crc" "$(fw bad_crc)" "$(hs noise_bad_crc)"
expect_eq "firmware: wrong_dlc" "$(fw wrong_dlc)" "$(hs noise_wrong_dlc)"
# The firmware saw what the simulator's bus mirror saw: a sample the guest spread beyond the
# span is incomplete in both, never late, never a gap.
expect_eq "firmware: incomplete_samples" "$(fw incomplete_samples)" "$(hs bus_incomplete_samples)"
expect_eq "firmware: out_of_order" "$(fw out_of_order)" 0
expect_eq "firmware: samples_missed" "$(fw samples_missed)" 0
expect_ge "STATUS foreign-sender flags" "$(hs flag_foreign)" 1
echo "e2e_foreign: PASS"
