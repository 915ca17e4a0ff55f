# The `stiffis` rule-file CLI: its shared helpers in-process, and the built binary end to end.
set(cli_dir ${PROJECT_SOURCE_DIR}/hostsim/cli)

stiffis_add_test(cli_args_csv_test args_csv_test.cpp ${cli_dir}/args.cpp ${cli_dir}/csv.cpp)
target_include_directories(cli_args_csv_test PRIVATE ${cli_dir})
