#!/usr/bin/env bash
# can-utils as an independent client: a PROCESS frame (damping 0.03) goes out with `cansend`,
# the JOINTS frames of three samples with `canplayer` (one process, so the three frames of a
# sample leave back to back; a cansend per frame takes milliseconds to start, more than the
# sample span), all built here in bash (int24 little-endian urad, sequence byte, CRC-8 SAE
# J1850 over ID low/high + bytes 0..6, written from the protocol description, not from the
# project's code), and the firmware's answers are captured with `candump -L`. Their CRC and sequence are checked here;
# then stiffis-hostsim replays the captured log (--replay) against the firmware, checks every
# answer exactly against its pipeline, records the exchange (--record), and the RESULT/INDICES
# frames of both runs must be byte-identical. Last, in the same guest boot, a short run with
# ADVICE enabled, every ADVICE frame checked byte for byte by stiffis-hostsim and three of them
# for their CRC here.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"

crc8() {  # crc8 BYTE... -> CRC-8 SAE J1850 (poly 0x1D, init 0xFF, xorout 0xFF)
  local crc=255 b i
  for b in "$@"; do
    crc=$((crc ^ b))
    for i in 1 2 3 4 5 6 7 8; do
      if ((crc & 128)); then crc=$(((crc << 1 ^ 0x1D) & 255)); else crc=$(((crc << 1) & 255)); fi
    done
  done
  echo $((crc ^ 255))
}
check=$(crc8 0x31 0x32 0x33 0x34 0x35 0x36 0x37 0x38 0x39)
[ "$check" -eq $((0x4B)) ] || e2e_fail "bash CRC-8 check value $check != 0x4B"

urad() { awk -v d="$1" 'BEGIN { v = d * 3.14159265358979323846 / 180 * 1e6; printf "%d", (v < 0 ? v - 0.5 : v + 0.5) }'; }
int24le() { local v=$(($1 & 0xFFFFFF)); printf '%d %d %d' $((v & 255)) $((v >> 8 & 255)) $((v >> 16 & 255)); }

frame() {  # frame ID SEQ QA_DEG QB_DEG -> ID#DATA with sequence and CRC
  local id=$1 seq=$2 bytes
  read -r -a bytes <<<"$(int24le "$(urad "$3")") $(int24le "$(urad "$4")") $seq"
  local crc
  crc=$(crc8 $((id & 255)) $((id >> 8)) "${bytes[@]}")
  printf '%03X#' "$id"
  for b in "${bytes[@]}" "$crc"; do printf '%02X' "$b"; done
  echo
}

# Every frame is built before the bus session starts: bash and its forks are slow inside
# user-mode Linux, and the session's capture (replayed in real time below) should be short.
# PROCESS: damping ratio 0.03 = 3000 x 1e-5 (uint16 LE), bytes 2..5 zero, sequence 0.
process=(184 11 0 0 0 0 0)
process_frame=$(printf '114#'; for b in "${process[@]}" "$(crc8 $((0x114 & 255)) $((0x114 >> 8)) "${process[@]}")"; do printf '%02X' "$b"; done)
# Posture 3 of the study, then posture 5, then posture 1 (deg): a canplayer log, the three
# frames of a sample at one timestamp, samples 50 ms apart.
postures=("-3.47 38.67 12.19 48.79 25.62 -5.29" "0.7 40.52 5.49 3.71 70.41 5.6"
          "-4.62 44.72 -2.26 40.28 60.17 12.15")
player="$E2E_TMP/joints.log"
: >"$player"
seq=1
for p in "${postures[@]}"; do
  read -r -a q <<<"$p"
  t="1000000000.$(printf '%06d' $((seq * 50000)))"
  echo "($t) $E2E_IFACE $(frame 0x110 $seq "${q[0]}" "${q[1]}")" >>"$player"
  echo "($t) $E2E_IFACE $(frame 0x111 $seq "${q[2]}" "${q[3]}")" >>"$player"
  echo "($t) $E2E_IFACE $(frame 0x112 $seq "${q[4]}" "${q[5]}")" >>"$player"
  seq=$((seq + 1))
done

conf=$(e2e_config canutils)
e2e_start_firmware "$conf"
sleep 0.2
capture="$E2E_TMP/cansend-session.log"
candump -L "$E2E_IFACE" >"$capture" &
dump_pid=$!
sleep 0.2
cansend "$E2E_IFACE" "$process_frame"
sleep 0.1
canplayer -I "$player" "$E2E_IFACE=$E2E_IFACE"
sleep 0.2
kill -INT "$dump_pid"; wait "$dump_pid" || true
grep -v ' 191#' "$capture" || true
grep -q " 114#" "$capture" || e2e_fail "the cansend PROCESS frame is not on the bus"

# The answers, checked with bash alone: three RESULT and three INDICES, sequences 1..3, CRC ok.
for id in 190 192; do
  n=$(grep -c " $id#" "$capture" || true)
  expect_eq "0x$id frames captured by candump" "$n" 3
  while read -r line; do
    data=${line##*#}
    bytes=()
    for i in 0 1 2 3 4 5 6 7; do bytes+=($((16#${data:$((2 * i)):2}))); done
    want=$(crc8 $((16#$id & 255)) $((16#$id >> 8)) "${bytes[@]:0:7}")
    [ "$want" -eq "${bytes[7]}" ] || e2e_fail "bad CRC in answer: $line"
  done < <(grep " $id#" "$capture")
  expect_eq "0x$id sequences" "$(grep " $id#" "$capture" | sed 's/.*#............\(..\)..$/\1/' | tr '\n' ' ')" "01 02 03 "
done
k=$(grep -m1 ' 190#' "$capture" | sed 's/.*#\(..\)\(..\).*/\2\1/')
echo "posture 3 working stiffness from can-utils: $((16#$k / 10)).$((16#$k % 10)) N/mm"

# Replay the can-utils session through stiffis-hostsim (the PROCESS frame included): exact
# check against its pipeline, and a record of its own. The pause exceeds the firmware's 100 ms
# resync silence, so the replay's sequence 1 starts fresh instead of counting as old.
sleep 0.2
record="$E2E_TMP/replay-record.log"
e2e_hostsim --config "$conf" --replay "$capture" --record "$record" \
  || e2e_fail "stiffis-hostsim --replay reported a failure"
e2e_stop_firmware
expect_eq "replayed samples answered" "$(hs answered)" 3
expect_eq "mismatched samples" "$(hs mismatches)" 0
for id in 190 192; do
  a=$(grep " $id#" "$capture" | sed 's/.*#//' | tr '\n' ' ')
  b=$(grep " $id#" "$record" | sed 's/.*#//' | tr '\n' ' ')
  expect_eq "0x$id frames identical in the can-utils session and the replay" "$b" "$a"
done
expect_eq "no ADVICE with the shipped config (advice.enabled = false)" "$(grep -c ' 193#' "$capture" || true)" 0

# ADVICE on, in the same guest boot: the tool-axis search on every 2nd published sample (the
# shipped 36 rotations over 360 deg), a few hundred samples at 250 Hz (under QEMU's TCG a search
# costs about a millisecond of emulated CPU). stiffis-hostsim, reading the same config, expects
# ADVICE exactly on the samples the firmware's schedule names and compares every one byte for
# byte with its own advise_sample(); candump keeps the ADVICE frames for a CRC check in bash.
# The arm carries a tool whose TCP is off the flange axis (the shipped ur5e robot file plus
# 100 mm along y, 150 mm along z): at the bare flange every tool-axis rotation is the same arm
# posture, so every ADVICE would be rotation 0 with gain 0, and the check would prove less.
robot="$E2E_TMP/ur5e-tool.robot"
sed 's/^end$/tool 0 0.1 0.15 0 0 0\nend/' "$E2E_SRC/rules/robots/ur5e.robot" >"$robot"
conf_advice=$(e2e_config advice advice.enabled=true advice.every_n_cycles=2 robot_file="$robot")
sed -i '/^robot_model *=/d' "$conf_advice"
advice_dump="$E2E_TMP/advice.log"
candump -L "$E2E_IFACE,193:7FF" >"$advice_dump" &
advice_dump_pid=$!
e2e_stop_at_exit "$advice_dump_pid"
e2e_start_firmware "$conf_advice"
e2e_hostsim --config "$conf_advice" --rate 250 --trajectory postures,polish --hold 0.2 \
  --segment-seconds 0.6 || e2e_fail "stiffis-hostsim with ADVICE reported a failure"
e2e_stop_firmware
kill -INT "$advice_dump_pid"; wait "$advice_dump_pid" || true
expect_eq "mismatched samples (ADVICE on)" "$(hs mismatches)" 0
expect_eq "firmware: searches, on the 1st, 3rd, 5th, ... answered sample" "$(fw advice_searches)" \
  "$((($(hs expected_answers) + 1) / 2))"
expect_eq "ADVICE frames due (the searches that succeeded)" "$(hs advice_expected)" \
  "$(($(fw advice_searches) - $(fw advice_search_failed)))"
expect_ge "ADVICE frames due" "$(hs advice_expected)" 150
expect_eq "ADVICE frames received" "$(hs advice_received)" "$(hs advice_expected)"
for c in advice_mismatch advice_missing advice_unexpected; do expect_eq "$c" "$(hs $c)" 0; done
expect_eq "firmware: advice sent" "$(fw advice)" "$(hs advice_received)"
expect_eq "ADVICE frames captured by candump" "$(grep -c ' 193#' "$advice_dump" || true)" "$(hs advice_received)"
# Not all of them "stay where you are": some advise a rotation (bytes 0-1 non-zero).
expect_ge "ADVICE frames with a rotation" "$(grep ' 193#' "$advice_dump" | grep -vc ' 193#0000' || true)" 1
while read -r line; do
  data=${line##*#}
  bytes=()
  for i in 0 1 2 3 4 5 6 7; do bytes+=($((16#${data:$((2 * i)):2}))); done
  want=$(crc8 $((0x193 & 255)) $((0x193 >> 8)) "${bytes[@]:0:7}")
  [ "$want" -eq "${bytes[7]}" ] || e2e_fail "bad CRC in ADVICE: $line"
done < <(head -3 "$advice_dump")
e2e_pass e2e_can_utils
