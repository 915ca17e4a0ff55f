# Kinematics: differential tests against Orocos KDL (required: the anchor must run, never skip),
# finite-difference checks of J and dJ/dq, presets, singularity formula, robot file format, and
# the closed-form UR inverse kinematics.
find_package(orocos_kdl REQUIRED)

# The closed-form UR IK test: FK round trips, singular postures, statuses, heap, and KDL's
# numeric IK.
stiffis_add_test(kinematics_test kdl_differential_test.cpp jacobian_test.cpp presets_test.cpp
                 robot_file_test.cpp ur_inverse_kinematics_test.cpp
                 LIBS stiffis_kinematics stiffis_text ${orocos_kdl_LIBRARIES})
target_include_directories(kinematics_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
