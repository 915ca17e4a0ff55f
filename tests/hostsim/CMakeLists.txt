# The simulator's bus-free parts (trajectories, fault plan, statistics, pacing, plot, options).
stiffis_add_test(hostsim_core_test trajectory_test.cpp fault_plan_test.cpp latency_stats_test.cpp
                 options_test.cpp svg_plot_test.cpp LIBS stiffis_hostsim_core)
# The simulator's summary goes to stdout, which scripts read: output that did not reach it (a
# full disk) is a failure with the reason, as in every other program.
if(TARGET stiffis-hostsim)
  add_test(NAME hostsim_stdout_write_error
           COMMAND bash -c [=["$0" --help >/dev/full 2>"${TMPDIR:-/tmp}/hs-full.$$"; rc=$?;
                              err=$(cat "${TMPDIR:-/tmp}/hs-full.$$"); rm -f "${TMPDIR:-/tmp}/hs-full.$$";
                              echo "rc=$rc: $err"; [ $rc -eq 1 ] && grep -q "^stiffis-hostsim: stdout: No space left on device" <<<"$err"]=]
                   $<TARGET_FILE:stiffis-hostsim>)
  set_tests_properties(hostsim_stdout_write_error PROPERTIES LABELS unit)
endif()
