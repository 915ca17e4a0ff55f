#!/usr/bin/env bash
# The soak run (issue 9; not in CI: 1,000,000 samples at 500 Hz take 33 minutes of bus time):
# firmware and simulator over a real vcan for SAMPLES samples (default 1,000,000) with every
# fault type injected (1 of each per 10,000 samples, stalls 1 per 100,000) and undecodable
# noise after every 100th sample. Reports lost and mismatched answers, the firmware's resident
# memory from 10 s in to the end (growth: 0 expected, the process locks its memory at start),
# and the answer latency percentiles. Exit 0 when nothing was lost or mismatched and the
# resident memory did not grow. The per-sample CSV (sent, expected, received, latency; about 210
# bytes per sample) is always written and, with SOAK_RECORD=1, every frame on the bus too
# (candump -l, about 260 bytes per sample). In a guest both live in its memory (/dev/shm): about
# 470 MB for the default million. A failed soak keeps its scratch folder (copied to the caller's
# TMPDIR when run in a guest), so the samples it lost can be looked up afterwards.
#
#   hostsim/vcan/vcan-sandbox --timeout 7200 [--pass SOAK_RECORD] -- tests/soak/soak.sh build/bin . [SAMPLES]
source "$(dirname "$0")/../e2e/e2e_lib.sh" "$1" "$2"
samples=${3:-1000000}
per=$((samples / 10000 > 0 ? samples / 10000 : 1))
stalls=$((samples / 100000 > 0 ? samples / 100000 : 1))
conf=$(e2e_config soak stale_timeout_us=50000)
e2e_start_firmware "$conf"
rss_kib() { awk '$1 == "VmRSS:" { print $2 }' "/proc/$E2E_FW_PID/status" 2>/dev/null; }
sleep 10
rss_start=$(rss_kib)
rss_max=$rss_start
(
  # The highest resident size seen, every 10 s, into a file the test reads at the end.
  while kill -0 "$E2E_FW_PID" 2>/dev/null; do
    r=$(rss_kib) && [ -n "$r" ] && [ "$r" -gt "$(cat "$E2E_TMP/rss_max" 2>/dev/null || echo 0)" ] &&
      echo "$r" >"$E2E_TMP/rss_max"
    sleep 10
  done
) &
e2e_stop_at_exit "$!"
started=$(date -u +%Y-%m-%dT%H:%MZ)
record=()
[ "${SOAK_RECORD:-0}" = 1 ] && record=(--record "$E2E_TMP/bus.log")
e2e_hostsim --config "$conf" --rate 500 --samples "$samples" --csv "$E2E_TMP/samples.csv" "${record[@]}" \
  --trajectory "csv:$E2E_SRC/hostsim/trajectories/study_postures.csv,random,polish,sweep" \
  --segment-seconds 60 --stall-ms 150 --noise 0 \
  --faults "drop=$per,crc=$per,duplicate=$per,reorder=$per,truncate=$per,gap=$per,burst=$per,stall=$stalls,foreign=$per" ||
  echo "stiffis-hostsim reported a failure (see the checks below)"
rss_end=$(rss_kib)
[ -s "$E2E_TMP/rss_max" ] && rss_max=$(cat "$E2E_TMP/rss_max")
e2e_stop_firmware

echo "soak: started $started, $samples samples, $(hs elapsed_s) s, $(hs rate_hz) Hz asked"
echo "soak: lost $(hs lost), mismatched $(hs mismatches), answered $(hs answered) of $(hs expected_answers)"
echo "soak: firmware RSS $rss_start KiB at 10 s, max $rss_max KiB, $rss_end KiB at the end"
echo "soak: latency p50 $(hs latency_p50_us) us, p99 $(hs latency_p99_us) us, max $(hs latency_max_us) us"
[ "$(hs mismatches)" = 0 ] && [ "$(hs lost)" = 0 ] && [ "$rss_max" = "$rss_start" ] || E2E_KEEP=1
expect_eq "mismatched samples" "$(hs mismatches)" 0
expect_eq "lost answers" "$(hs lost)" 0
expect_eq "firmware resident memory growth (KiB)" $((rss_max - rss_start)) 0
e2e_pass soak
