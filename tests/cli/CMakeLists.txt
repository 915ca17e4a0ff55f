# The `stiffis` rule-file CLI: its shared helpers in-process, and the built binary end to end.
set(cli_dir ${PROJECT_SOURCE_DIR}/hostsim/cli)

# One binary: the shared helpers, the checker, rule views and term shapes over Systems built in
# code, the shared host file I/O (firmware/hostio: bounded reads, atomic replacement), the one
# command-line parser of the three programs (firmware/hostio/command_line.h); and the built
# programs end to end, compared with the engine in-process: `stiffis`, every program's file
# safety (write errors, unbounded or odd input files, replacing an output file: symlinks,
# modes, hard links), and `stiffis plan` (its trajectory read back with hostsim's own CSV
# reader and checked by forward kinematics in-process, its report and summary, its refusals).
stiffis_add_test(cli_test args_csv_test.cpp lint_test.cpp cli_binary_test.cpp hostio_test.cpp
                 command_line_test.cpp file_safety_test.cpp cli_plan_test.cpp
                 ${cli_dir}/args.cpp ${cli_dir}/csv.cpp ${cli_dir}/lint/lint.cpp
                 ${cli_dir}/lint/rule_view.cpp ${cli_dir}/lint/term_shape.cpp
                 ${cli_dir}/lint/trend_spec.cpp
                 LIBS stiffis_hostsim_core stiffis_stiffness stiffis_kinematics stiffis_ruleformat
                      stiffis_fuzzy stiffis_hostio)
target_include_directories(cli_test PRIVATE ${cli_dir})
add_dependencies(cli_test stiffis stiffis-firmware)

stiffis_shell_program(firmware stiffis-firmware)
# stiffis-firmware's command line through that parser: both value spellings, and each usage
# error names the argument and exits 2 before anything is opened.
add_test(NAME cli_firmware_arguments
         COMMAND bash -c [=[fw=$0; conf=$1; fail=0
                            expect() { want_rc=$1; want=$2; shift 2
                              out=$("$fw" "$@" 2>&1); rc=$?
                              if [ $rc -ne $want_rc ] || ! grep -qF -- "$want" <<<"$out"; then
                                echo "FAIL: $* -> rc=$rc: $out"; fail=1; fi; }
                            expect 0 "" --config="$conf" --check
                            expect 2 "stiffis-firmware: unknown flag '--bogus'" --config "$conf" --bogus
                            expect 2 "stiffis-firmware: option '--config' needs a value (FILE)" --config
                            expect 2 "stiffis-firmware: flag '--check' takes no value" --check=yes
                            expect 2 "stiffis-firmware: --run-for-ms needs a positive integer, got '0'" --config "$conf" --run-for-ms=0
                            expect 2 "stiffis-firmware: --config FILE is required" --check
                            expect 2 "stiffis-firmware: unexpected argument 'extra'" --config "$conf" extra
                            expect 0 "usage: stiffis-firmware --config FILE" --help
                            exit $fail]=]
                 ${firmware} ${PROJECT_SOURCE_DIR}/firmware/stiffis.conf)
set_tests_properties(cli_firmware_arguments PROPERTIES LABELS unit)
