#!/usr/bin/env bash
# Interface down/up under traffic: the interface goes down for 1 s in the middle of a 6 s run. Both
# sides must survive (the firmware reopens its sockets with backoff), every answer that arrives
# must be exact, and all samples from 1 s after the link came back must be answered again.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
conf=$(e2e_config link)
rate=500
e2e_start_firmware "$conf"
"$E2E_BIN/stiffis-hostsim" --no-progress --config "$conf" --rate $rate --trajectory postures,polish \
  --hold 0.4 --segment-seconds 4 --max-loss 100000 >"$E2E_HS_LOG" 2>&1 &
hs_pid=$!
sleep 2
ip link set "$E2E_IFACE" down
sleep 1
ip link set "$E2E_IFACE" up
up_sample=$((9 * rate / 2))  # link back ~3 s into the run; allow 1.5 s for both sides to reopen
hs_rc=0
wait "$hs_pid" || hs_rc=$?
cat "$E2E_HS_LOG"
[ "$hs_rc" -eq 0 ] || e2e_fail "stiffis-hostsim exit $hs_rc"
e2e_stop_firmware

expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_ge "frames refused while down" "$(hs tx_failed)" 1
expect_le "last lost sample" "$(hs last_lost_sample)" "$up_sample"
expect_ge "answered" "$(hs answered)" $((3 * rate))
expect_ge "firmware: link down events" "$(fw link_down_events)" 1
expect_ge "firmware: reopens" "$(fw reopens)" 1
echo "e2e_link_down_up: PASS"
