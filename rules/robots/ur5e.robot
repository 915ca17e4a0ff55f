# Universal Robots UR5e in standard (distal) Denavit-Hartenberg parameters:
#   A_i = Rz(theta_i + theta_offset_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
# Geometry: Universal Robots' published DH table. Joint stiffness: the ur5e preset's default
# (lib/kinematics/ur5e_joint_stiffness.h, fitted by `stiffis calibrate` to the study's FE table;
# not an official figure); tests/kinematics checks this file equals the preset, so update both
# together. Stiffness is always Nm/rad; limits are joint angles in angle-unit.
stiffis-robot 1
name ur5e
length-unit m
angle-unit deg
#     i  a        d       alpha  theta_offset  min   max   stiffness_nm_per_rad
joint 1  0        0.1625   90    0             -360  360   3.96488e5
joint 2  -0.425   0        0     0             -360  360   3.96488e5
joint 3  -0.3922  0        0     0             -360  360   3.96488e5
joint 4  0        0.1333   90    0             -360  360   1.57536e6
joint 5  0        0.0997  -90    0             -360  360   1.57536e6
joint 6  0        0.0996   0     0             -360  360   1.57536e6
# No tool: the end frame is the flange. A TCP would be, e.g.:
# tool  0 0 0.05  0 0 0        # x y z (length-unit), roll pitch yaw (angle-unit)
end
