# Kinematics: differential tests against Orocos KDL (required: the anchor must run, never skip),
# finite-difference checks of J and dJ/dq, presets, singularity formula, robot file format, and
# the closed-form UR inverse kinematics.
find_package(orocos_kdl REQUIRED)

stiffis_add_test(kinematics_kdl_differential_test kdl_differential_test.cpp
                 LIBS stiffis_kinematics ${orocos_kdl_LIBRARIES})
target_include_directories(kinematics_kdl_differential_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})

stiffis_add_test(kinematics_jacobian_test jacobian_test.cpp LIBS stiffis_kinematics)
stiffis_add_test(kinematics_presets_test presets_test.cpp LIBS stiffis_kinematics)
stiffis_add_test(kinematics_robot_file_test robot_file_test.cpp LIBS stiffis_kinematics stiffis_text)
# Closed-form UR IK: FK round trips, singular postures, statuses, heap, and KDL's numeric IK.
stiffis_add_test(kinematics_ur_inverse_kinematics_test ur_inverse_kinematics_test.cpp
                 LIBS stiffis_kinematics ${orocos_kdl_LIBRARIES})
target_include_directories(kinematics_ur_inverse_kinematics_test SYSTEM PRIVATE
                           ${orocos_kdl_INCLUDE_DIRS})
