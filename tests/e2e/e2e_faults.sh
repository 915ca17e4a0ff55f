#!/usr/bin/env bash
# Every fault type injected a known number of times; the firmware's counters must equal the
# counts the fault definitions imply (hostsim/sim/fault_plan.h), every clean sample must still be
# answered exactly, no faulted sample may be answered, and the firmware must go stale exactly
# once per injected stall.
source "$(dirname "$0")/e2e_lib.sh" "$1" "$2"
# Stale timeout 50 ms (shipped: 10 ms): the counters must be exact, so only the injected stalls
# should go stale. The guest on a loaded 2-core machine reaches as little as ~180 Hz of the
# 500 Hz asked (5.5 ms between samples, with single gaps above 10 ms when the guest is
# descheduled), which a 10 ms timeout reports as stale input of its own. 50 ms is ten achieved
# periods; each injected stall (150 ms) is three timeouts, so it is always detected.
timeout_us=50000
stalls=2
conf=$(e2e_config faults stale_timeout_us=$timeout_us)
in_base=$(($(sed -n 's/^input_base_id *= *//p' "$conf")))
out_base=$(($(sed -n 's/^output_base_id *= *//p' "$conf")))
bus_log="$E2E_TMP/bus.log"
bus_stale_out="$E2E_TMP/bus-stale.txt"
stale_exact_run=""  # the run whose stale count was checked exactly, if any

# stale_on_bus: checks each change to STATUS "stale input" in the bus record against what the
# firmware can have known then. The record's kernel timestamps are of one clock, taken as each
# frame is sent, so the frames are taken in their order (the file's order is that of delivery,
# up to tens of milliseconds apart on the guest's two CPUs). The firmware's rule is
# now - last_sample > timeout, with `now` read after the previous STATUS went out and
# last_sample the start of the newest answered sample: at least the one whose RESULT preceded
# the newest RESULT sent before that STATUS (its store precedes the next RESULT), and that start
# is after the sample's frames were all on the bus. So every stale change must come more than
# the timeout after the completion on the bus of that sample, whatever the guest's scheduling:
# a firmware that reports stale input too early or without cause ("early") fails the test.
# Writes one line per episode and `bus-stale episodes= ended= early= unmatched=`.
stale_on_bus() {
  sort -s -k1,1 "$bus_log" | awk -v timeout_us=$timeout_us \
    -v j1="$(printf %03X $in_base)" -v j2="$(printf %03X $((in_base + 1)))" \
    -v j3="$(printf %03X $((in_base + 2)))" -v result="$(printf %03X $out_base)" \
    -v status="$(printf %03X $((out_base + 1)))" '
    function ms(s) { return sprintf("%.1f ms", s * 1000) }
    function byte(h) {
      return (index(hex, substr(h, 1, 1)) - 1) * 16 + index(hex, substr(h, 2, 1)) - 1
    }
    # The 8-bit counter wraps every 256 samples (0.5 s at 500 Hz, less when the sender catches
    # up) and an answer can come later than that: each counter is unwrapped to a sample number
    # by the nearest one to `ref` (the sample before it in the same stream).
    function unwrap(counter, ref) { return ref + (counter - ref % 256 + 384) % 256 - 128 }
    BEGIN { hex = "0123456789ABCDEF" }
    {
      t = substr($1, 2, length($1) - 2) + 0
      split($3, frame, "#")
      id = frame[1]; counter = byte(substr(frame[2], 13, 2))
      if (id == j1 || id == j2 || id == j3) {
        # A sample completes at the first frame of its last ID (a duplicate is later, never
        # earlier; a sample a fault left partial never completes).
        n = input_seen++ ? unwrap(counter, last_input_n) : counter + 256
        last_input_n = n
        if (!((id, n) in first)) {
          first[id, n] = t
          if (++parts[n] == 3) {
            done = first[j1, n]
            if (first[j2, n] > done) done = first[j2, n]
            if (first[j3, n] > done) done = first[j3, n]
            completed[n] = done
          }
        }
        if (last_input > 0 && t - last_input > silence) silence = t - last_input
        last_input = t
      } else if (id == result) {
        n = result_seen++ ? unwrap(counter, last_result_n) : unwrap(counter, last_input_n)
        last_result_n = n
        if (!(n in completed)) {
          unmatched++
          next
        }
        older = newer; newer = completed[n]
        last_result = t; silence = 0
      } else if (id == status) {
        stale = substr(frame[2], 1, 2) == "01"
        if (stale && !was_stale && fresh) {
          episodes++
          if (t - last_input > silence) silence = t - last_input
          verdict = (t - bound) * 1e6 > timeout_us ? "ok" : "EARLY"
          if (verdict == "EARLY") early++
          printf "stale episode %d at %.6f: %s after the completion of the last sample known " \
                 "answered (%s), %s since the last RESULT, input silent for %s\n", episodes, t,
                 ms(t - bound), verdict, ms(t - last_result), ms(silence)
        }
        if (!stale && was_stale && fresh) ended++
        if (!stale) fresh = 1
        was_stale = stale
        bound = older  # for the next STATUS
      }
    }
    END {
      printf "bus-stale episodes=%d ended=%d early=%d unmatched=%d\n", episodes, ended, early,
             unmatched
    }' >"$bus_stale_out"
  cat "$bus_stale_out"
}
# bus_stale KEY: a value of stale_on_bus's last line (missing: the test fails, as for hs).
bus_stale() {
  local v
  v=$(tail -1 "$bus_stale_out" | tr ' ' '\n' | sed -n "s/^$1=//p")
  e2e_number "bus record '$1'" "$v"
  echo "$v"
}

# A clean sample whose frames the host spread wider than the sample span on the bus (a guest
# descheduled inside one sendmmsg) makes the fault counts differ from the definitions: hostsim
# says so (injection_consistent=2, bus_spread_samples>0) and such a run is void for that check,
# not failed. The firmware's counters are compared with the bus mirror's (the same assembler
# over the same frames and kernel timestamps) in every run, so a host that spreads samples in
# all three runs still gets an exact check, only not against the definitions (measured: with a
# busy loop on this 2-core host, 3 of 3 runs were void).
# Likewise a stale episode outside the stalls: the guest descheduled for longer than the timeout
# (the sender: no input; or the firmware's receive thread: no answer) really is stale input,
# and the firmware is right to say so. Such a run is void for the exact stale count (checked in
# each run without one), not failed, but each of its episodes must still pass stale_on_bus.
# Measured under TCG while other builds loaded this 2-core host (load average 3 to 11), 29 runs:
# 0 to 23 such episodes per run, 6 runs with none, none of the 238 episodes early (the closest
# 51.5 ms after its sample); the causes seen: the sender silent (for up to 730 ms), and a sample
# the host spread followed by a late answer.
# A void run is repeated, at most twice.
for attempt in 1 2 3; do
  e2e_start_firmware "$conf"
  e2e_hostsim --config "$conf" --rate 500 --trajectory postures,polish --hold 0.4 \
    --segment-seconds 2 \
    --faults drop=4,crc=5,duplicate=6,reorder=3,truncate=4,gap=3,burst=3,stall=$stalls \
    --burst-length 16 --stall-ms 150 --record "$bus_log" ||
    e2e_fail "stiffis-hostsim reported a failure"
  e2e_stop_firmware
  stale_on_bus
  # Checked in every run, void or not: a firmware that went stale too early once must not get
  # a second chance.
  expect_eq "answers in the bus record whose sample is not on it" "$(bus_stale unmatched)" 0
  expect_eq "stale episodes earlier than the firmware can have known (run $attempt)" \
    "$(bus_stale early)" 0
  spontaneous=$(($(hs stale_episodes) - $(hs stale_in_stalls)))
  if [ "$spontaneous" = 0 ]; then
    expect_eq "firmware: stale_events (start, the $stalls stalls, end; run $attempt)" \
      "$(fw stale_events)" $((stalls + 2))
    stale_exact_run=$attempt
  fi
  spread_void=0
  if [ "$(hs injection_consistent)" = 2 ] && [ "$(hs bus_spread_samples)" -gt 0 ] &&
    [ "$(hs tx_failed)" = 0 ]; then spread_void=1; fi
  [ $spread_void = 1 ] || [ -z "$stale_exact_run" ] || break
  [ $attempt -lt 3 ] || break
  echo "void run $attempt: $(hs bus_spread_samples) clean sample(s) spread by the host," \
    "$spontaneous stale episode(s) outside the stalls; repeating"
done

consistent=$(hs injection_consistent)
expect_eq "injected drop" "$(hs injected_drop)" 4
expect_eq "injected crc" "$(hs injected_crc)" 5
expect_eq "injected duplicate" "$(hs injected_duplicate)" 6
expect_eq "injected reorder" "$(hs injected_reorder)" 3
expect_eq "injected truncate" "$(hs injected_truncate)" 4
expect_eq "injected gap" "$(hs injected_gap)" 3
expect_eq "injected burst" "$(hs injected_burst)" 3
expect_eq "injected stall" "$(hs injected_stall)" $stalls
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0
for c in incomplete_samples bad_crc wrong_dlc duplicates out_of_order sequence_gaps samples_missed; do
  expect_eq "firmware: $c (as the bus mirror)" "$(fw $c)" "$(hs bus_$c)"
  if [ "$consistent" = 1 ]; then
    expect_eq "firmware: $c (as the fault definitions)" "$(fw $c)" "$(hs expect_$c)"
  fi
done
if [ "$consistent" != 1 ]; then
  expect_eq "injection consistent (2: void by host timing, 0: wrong)" "$consistent" 2
  expect_ge "clean samples the host spread (what made the runs void)" "$(hs bus_spread_samples)" 1
  expect_eq "frames the kernel refused" "$(hs tx_failed)" 0
  echo "note: $attempt void runs: counters checked against the bus mirror, not the definitions"
fi
expect_eq "firmware: samples_complete" "$(fw cycles)" "$(hs complete)"
expect_eq "stale episodes caused by the stalls" "$(hs stale_in_stalls)" $stalls
# The bus record and the simulator count the same STATUS frames (the record's end of traffic,
# if it saw it, never ends, so it is not counted); the firmware also counts the silence before
# the first sample and after the last one.
expect_eq "stale episodes that ended, in the bus record (as the simulator)" \
  "$(bus_stale ended)" "$(hs stale_episodes)"
expect_eq "firmware: stale_events (as the bus)" "$(fw stale_events)" "$(($(hs stale_episodes) + 2))"
if [ -z "$stale_exact_run" ]; then
  echo "note: $attempt void runs: stale episodes outside the stalls in each, every one later" \
    "than the firmware's timeout after its last answered sample (above)"
fi
expect_eq "firmware: results" "$(fw results)" "$(hs answered)"
expect_ge "STATUS crc flags" "$(hs flag_crc)" 1
expect_ge "STATUS gap flags" "$(hs flag_gap)" 1
e2e_pass e2e_faults
