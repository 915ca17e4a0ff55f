# Runs the built `stiffis` binary (kin, stiffness, calibrate) and compares with in-process results.
stiffis_add_test(cli_robot_test cli_robot_test.cpp
                 LIBS stiffis_stiffness stiffis_kinematics stiffis_calibration stiffis_text)
add_dependencies(cli_robot_test stiffis)
