#!/usr/bin/env bash
# The guest half of tests/cross/vcan-qemu-user (run inside hostsim/vcan/vcan-sandbox):
#   vcan_qemu_user.sh BIN_DIR SOURCE_DIR RATE_HZ SAMPLES "EMULATOR PROBE"
# BIN_DIR holds the x86-64 stiffis-hostsim and the ARM stiffis-firmware's emulator script.
#
# 1. The probe under the emulator lists the SocketCAN calls qemu-user carries and those it
#    refuses (informational: its exit status is shown, not checked).
# 2. The emulated firmware answers SAMPLES samples at RATE_HZ (the study's postures, then
#    random postures over the whole joint range): every sample complete on the bus must be
#    answered exactly (0 lost, 0 mismatched, nothing stray), and the firmware's own counts must
#    equal the simulator's. Answer latency is printed, not checked: the emulator in a TCG guest
#    on a shared machine measures the host, not the firmware.
source "$(dirname "$0")/../e2e/e2e_lib.sh" "$1" "$2"
rate_hz=${3:?rate}
samples=${4:?samples}
read -r -a probe <<<"${5:?probe command}"

echo "== socketcan probe: ${probe[*]} $E2E_IFACE"
probe_rc=0
"${probe[@]}" "$E2E_IFACE" || probe_rc=$?
echo "== socketcan probe exit $probe_rc (1: some call the firmware makes is not carried)"

# Stale after 1 s: at tens of hertz the shipped 10 ms would call every gap between samples stale
# input (the simulator checks STATUS either way; this keeps its flags about the run, not the rate).
# Sample span half the period: qemu-user carries no receive timestamps (see the probe), so the
# firmware times a sample's frames by its own wake-ups, and an emulated thread on a starved
# guest wakes tens of milliseconds late; at 20 Hz with the 20 ms span of tests/e2e (and the
# programs not yet pinned), 5 of 300 samples were judged differently by the firmware and by the
# simulator's kernel-stamped mirror.
span_us=$((500000 / rate_hz))
# Normal scheduling: each program has a CPU of its own (see vcan-qemu-user), and a SCHED_FIFO
# emulator would only keep the guest's own kernel threads off that CPU. STATUS every 20 ms, not
# 2: without a kernel filter the firmware's receive queue also holds its own STATUS frames, 500
# a second at the shipped period, while the first answers wait seconds for translation. (Under
# qemu-arm answers were lost early with either period: docs/testing.md.)
conf=$(e2e_config qemu_user stale_timeout_us=1000000 sample_span_us=$span_us priority=0 \
  supervision_period_us=20000)
e2e_start_firmware "$conf"
# The first answers wait for qemu to translate the code they run (measured: 1.1 s p50 over the
# first 20 samples, 10 ms once warm), so the simulator waits long for the first STATUS and the
# last answers.
e2e_hostsim --config "$conf" --rate "$rate_hz" --samples "$samples" --wait-firmware-ms 120000 \
  --drain-ms 60000 --trajectory "postures,random" --hold 1 ||
  e2e_fail "stiffis-hostsim reported a failure"
e2e_stop_firmware
echo "--- firmware warnings (without the emulator's missed supervision periods)"
grep -F 'warning:' "$E2E_FW_LOG" | grep -v 'supervision missed' || echo "(none)"

expect_eq "samples sent" "$(hs samples)" "$samples"
spread=$(hs bus_spread_samples)
expect_le "samples the guest spread wider than the span on the bus" "$spread" 2
expect_eq "samples complete on the bus" "$(hs complete)" "$((samples - spread))"
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0
expect_eq "answered" "$(hs answered)" "$(hs expected_answers)"
expect_eq "stray answers" "$(hs stray_answers)" 0
expect_eq "unexpected frames" "$(hs unexpected)" 0
expect_eq "firmware: complete samples" "$(fw cycles)" "$(hs complete)"
expect_eq "firmware: results" "$(fw results)" "$(hs answered)"
for c in incomplete_samples out_of_order sequence_gaps; do
  expect_eq "firmware: $c (as the bus mirror)" "$(fw $c)" "$(hs bus_$c)"
done
for c in bad_crc wrong_dlc duplicates foreign_frames answer_send_dropped; do
  expect_eq "firmware: $c" "$(fw $c)" 0
done
e2e_pass vcan_qemu_user "$samples samples at $(hs rate_hz) Hz; latency p50 $(hs latency_p50_us) us, \
p99 $(hs latency_p99_us) us, max $(hs latency_max_us) us; firmware compute p50 \
$(hs fw_compute_p50_us) us"
