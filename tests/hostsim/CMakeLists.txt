# The simulator's bus-free parts (trajectories, fault plan, statistics, pacing, plot, options).
stiffis_add_test(hostsim_core_test trajectory_test.cpp fault_plan_test.cpp latency_stats_test.cpp
                 options_test.cpp svg_plot_test.cpp LIBS stiffis_hostsim_core)
# The simulator's summary goes to stdout, which scripts read: output that did not reach it (a
# full disk) is a failure with the reason, as in every other program.
if(TARGET stiffis-hostsim)
  stiffis_shell_program(hostsim stiffis-hostsim)
  add_test(NAME hostsim_stdout_write_error
           COMMAND bash -c [=["$0" --help >/dev/full 2>"${TMPDIR:-/tmp}/hs-full.$$"; rc=$?;
                              err=$(cat "${TMPDIR:-/tmp}/hs-full.$$"); rm -f "${TMPDIR:-/tmp}/hs-full.$$";
                              echo "rc=$rc: $err"; [ $rc -eq 1 ] && grep -q "^stiffis-hostsim: stdout: No space left on device" <<<"$err"]=]
                   ${hostsim})
  # --csv/--plot/--record are checked before the bus is opened (here there is none) and written
  # only whole: a symbolic link is refused with its target untouched, and a run that stopped
  # leaves no temporary file behind.
  add_test(NAME hostsim_output_files_checked_first
           COMMAND bash -c [=[d=$(mktemp -d); trap 'rm -rf "$d"' EXIT; echo keep >"$d/t"; ln -s t "$d/out.csv"
                              err=$("$0" --config "$1" --interface nosuch0 --samples 5 --csv "$d/out.csv" 2>&1); rc=$?
                              echo "rc=$rc: $err"; [ $rc -eq 2 ] || exit 1
                              grep -q "out.csv: cannot write: is a symbolic link" <<<"$err" || exit 1
                              [ "$(cat "$d/t")" = keep ] || exit 1
                              "$0" --config "$1" --interface nosuch0 --samples 5 --csv "$d/n.csv" --plot "$d/p.svg"                                    --record "$d/r.log" 2>&1; rc=$?; echo "rc=$rc"; ls -A "$d"
                              [ $rc -eq 2 ] && [ "$(ls -A "$d" | tr '
' ' ')" = "out.csv t " ]]=]
                   ${hostsim} ${PROJECT_SOURCE_DIR}/firmware/stiffis.conf)
  set_tests_properties(hostsim_stdout_write_error hostsim_output_files_checked_first
                       PROPERTIES LABELS unit)
endif()
