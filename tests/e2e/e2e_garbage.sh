#!/usr/bin/env bash
# Garbage on the bus (issue 9): while the simulator plays a trajectory at 500 Hz, cangen floods
# every input ID (JOINTS_12/34/56, LOAD, PROCESS) with random payloads of random DLC, together
# at the frame rate of a saturated 1 Mbit/s CAN bus (about 8,000 frames/s: 1,600/s per ID, one
# cangen each, -p so that none is dropped by the sender). Checked:
# - every valid sample is answered, exactly (zero lost, zero mismatched);
# - every frame is counted: the firmware received all of the simulator's and all of cangen's;
# - by cause (bad CRC, wrong DLC, foreign, ...), the firmware's counters equal the bus mirror's
#   (the simulator's own assembler over the same frames in the same order).
# A random frame of DLC 8 (1 in 9) passes the 8-bit CRC 1 time in 256: on the bus it is a
# valid frame. The firmware and the mirror both take it, and the expected answers are computed
# from what the mirror assembled, so such a frame cannot make a mismatch; it shows up as a
# foreign frame or a changed load in both.
# The flood (2 s at the rate asked) must end while the simulator still listens (12 s of samples),
# or the mirror would miss its tail; the test checks that it did. cangen sends bursts of 4 (fewer
# sleeps). Under QEMU's TCG the guest does not reach the rate asked: measured about 3,000
# frames/s in all (the flood then lasts about 5 s); natively and under KVM it does. The flood also loads the guest's
# CPU: samples whose three frames the guest spread wider than the span are incomplete for the
# firmware and the mirror alike (counted equal below), and bounded to a tenth of the run.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
rate=500  # readme-tests: end-to-end 500
samples=6000
ids=(110 111 112 113 114)
# readme-tests: end-to-end 16,000=3200*5
per_id=3200     # frames per ID: 2 s at 1,600 frames/s
# readme-tests: end-to-end 8,000=4*5*1000/2.5
gap_ms=2.5      # bursts of 4 every 2.5 ms: 1,600 frames/s per ID
conf=$(e2e_config garbage)
e2e_start_firmware "$conf"
e2e_hostsim_start --config "$conf" --rate $rate --samples $samples --trajectory postures,polish \
  --hold 0.4
sleep 1
flood_pids=()
for id in "${ids[@]}"; do
  cangen "$E2E_IFACE" -I "$id" -L r -D r -g "$gap_ms" -c 4 -n "$per_id" -p 10 &
  flood_pids+=("$!")
  e2e_stop_at_exit "$!"
done
flood_start_ns=$(date +%s%N)
for pid in "${flood_pids[@]}"; do wait "$pid" || e2e_fail "cangen exited with $?"; done
flood_ms=$((($(date +%s%N) - flood_start_ns) / 1000000))
echo "flood: ${#ids[@]} x $per_id frames in $flood_ms ms" \
  "($((${#ids[@]} * per_id * 1000 / (flood_ms > 0 ? flood_ms : 1))) frames/s)"
kill -0 "$E2E_HS_PID" 2>/dev/null ||
  e2e_fail "the flood outlasted the simulator: its bus mirror missed part of it"
e2e_hostsim_wait
e2e_stop_firmware

flood=$((${#ids[@]} * per_id))
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0
expect_eq "answered" "$(hs answered)" "$(hs expected_answers)"
spread=$(hs bus_spread_samples)
expect_le "samples the guest spread wider than the span" "$spread" $((samples / 10))
expect_eq "samples complete on the bus" "$(hs complete)" $((samples - spread))
expect_eq "firmware: results" "$(fw results)" "$(hs answered)"
expect_eq "frames refused by the simulator's socket" "$(hs tx_failed)" 0
expect_eq "firmware: frames received (the simulator's and cangen's)" "$(fw rx_frames)" \
  $(($(hs frames_sent) + flood))
expect_eq "firmware: rx_overflow_drops" "$(fw rx_overflow_drops)" 0
expect_eq "frames of other senders the simulator saw on the bus" "$(hs other_senders_frames)" "$flood"
for c in bad_crc wrong_dlc reserved_nonzero out_of_range foreign_frames duplicates out_of_order \
         incomplete_samples sequence_gaps samples_missed; do
  expect_eq "firmware: $c (as the bus mirror)" "$(fw $c)" "$(hs bus_$c)"
done
# Nearly all of the flood is undecodable: all but the 1 in 2,304 that pass DLC and CRC by chance.
expect_ge "firmware: bad_crc + wrong_dlc" $(($(fw bad_crc) + $(fw wrong_dlc))) $((flood * 99 / 100))
e2e_pass e2e_garbage "$(fw bad_crc) bad CRC, $(fw wrong_dlc) wrong DLC, $(fw foreign_frames) foreign"
