# The `stiffis` rule-file CLI: its shared helpers in-process, and the built binary end to end.
set(cli_dir ${PROJECT_SOURCE_DIR}/hostsim/cli)

stiffis_add_test(cli_args_csv_test args_csv_test.cpp ${cli_dir}/args.cpp ${cli_dir}/csv.cpp
                 LIBS stiffis_hostio stiffis_ruleformat)
target_include_directories(cli_args_csv_test PRIVATE ${cli_dir})

# The checker, rule views and term shapes in-process, over Systems built in code.
stiffis_add_test(cli_lint_test lint_test.cpp ${cli_dir}/args.cpp ${cli_dir}/lint/lint.cpp
                 ${cli_dir}/lint/rule_view.cpp ${cli_dir}/lint/term_shape.cpp
                 ${cli_dir}/lint/trend_spec.cpp LIBS stiffis_ruleformat)
target_include_directories(cli_lint_test PRIVATE ${cli_dir})

# The built binary end to end; compares with the engine in-process.
stiffis_add_test(cli_binary_test cli_binary_test.cpp ${cli_dir}/args.cpp ${cli_dir}/csv.cpp
                 LIBS stiffis_ruleformat stiffis_fuzzy stiffis_hostio)
target_include_directories(cli_binary_test PRIVATE ${cli_dir})
add_dependencies(cli_binary_test stiffis)

# The shared host file I/O (firmware/hostio) in-process: bounded reads, atomic replacement.
stiffis_add_test(cli_hostio_test hostio_test.cpp LIBS stiffis_hostio)

# Every program's file safety end to end: write errors, unbounded or odd input files, and
# replacing an output file (symlinks, modes, hard links).
stiffis_add_test(cli_file_safety_test file_safety_test.cpp)
add_dependencies(cli_file_safety_test stiffis stiffis-firmware)
