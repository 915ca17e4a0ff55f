#!/usr/bin/env bash
# Interface down/up under traffic: the interface goes down for 1 s, 2 s into a 12 s run. Both
# sides must survive (the firmware reopens its sockets with backoff), every answer that arrives
# must be exact, all samples from 1 s after the link came back must be answered again, and
# STATUS must say that the link was down.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
conf=$(e2e_config link)
rate=500
e2e_start_firmware "$conf"
e2e_hostsim_start --config "$conf" --rate $rate --trajectory postures,polish \
  --hold 0.4 --segment-seconds 10 --max-loss 100000
sleep 2
ip link set "$E2E_IFACE" down
sleep 1
ip link set "$E2E_IFACE" up
e2e_hostsim_wait
e2e_stop_firmware

expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_ge "frames refused while down" "$(hs tx_failed)" 1
# Every refused frame was refused because the link was down (none lost to a full queue or an
# error), and the simulator's own send socket came back through CanSocket's reopen.
expect_eq "refused frames counted as sent while down" "$(hs tx_while_down)" "$(hs tx_failed)"
expect_ge "simulator: send socket reopens" "$(hs tx_reopens)" 1
# Where the simulator's send socket came back (its own log line): from there on, the firmware
# has at most its reopen backoff ceiling (1 s) plus up to 1 s of the sender catching up on its
# schedule to reopen too: no answer may be lost later than that.
sim_up=$(sed -n 's/^stiffis-hostsim: send socket: link up at sample \([0-9]*\).*/\1/p' "$E2E_HS_LOG" | tail -1)
[ -n "$sim_up" ] || e2e_fail "the simulator's send socket never came back up"
samples=$(hs samples)
expect_eq "samples sent" "$samples" 6000
expect_le "sample at which the simulator reopened" "$sim_up" $((samples - 2 * rate))
last_lost=$(hs last_lost_sample)
expect_le "last lost sample" "$last_lost" $((sim_up + 2 * rate))
# Recovery, whatever rate the sandbox achieves: every sample after the later of the reopen and
# the last loss was answered, except those the host spread wider than the span on the bus.
after=$(( samples - 1 - (last_lost > sim_up ? last_lost : sim_up) ))
expect_ge "answered" "$(hs answered)" $(( after - 1 - $(hs bus_spread_samples) ))  # 1: the sample cut by the reopen
expect_ge "firmware: link down events" "$(fw link_down_events)" 1
expect_ge "firmware: reopens" "$(fw reopens)" 1
# The outage is reported as such on the bus, not only as stale input: STATUS flag bit 7.
expect_ge "STATUS flag 'link was down' seen" "$(hs flag_link_was_down)" 1
e2e_pass e2e_link_down_up
