stiffis_add_test(calibration_test joint_groups_test.cpp fit_synthetic_test.cpp fit_refusal_test.cpp
                 study_default_test.cpp link_fit_test.cpp
                 LIBS stiffis_calibration stiffis_stiffness stiffis_kinematics)
