# Universal Robots UR5e, the link-compliance model fitted to the study's FE table: an option, not
# the preset (docs/kinematics-and-stiffness.md#link-compliance-virtual-joint-method).
# Geometry: the ur5e preset's (UR's published DH table). Every joint at the robot file's largest
# stiffness, 1e9 Nm/rad (practically rigid); links 2 and 3 (upper arm, forearm) are cantilevers
# along their DH links sharing one fitted EI, GJ = 0.75 EI (thin tube, nu = 1/3), axially rigid:
#   build/bin/stiffis calibrate rules/calibration/ur5e_study_fea.csv \
#       --robot-file <this file> --groups none --links 2+3 --leave-one-out
# gives EI = 2.91841e5 N m^2 (relative standard error 13 %), rms residual 0.0110 mm and a
# leave-one-out rms error of 0.0135 mm, against 0.00956 and 0.0136 mm for the joint-only preset
# (--groups 1-3,4-6) and 0.0117 mm for one common joint value (--groups 1-6). It does not rank
# the five postures as the FE model does (neither does the preset). tests/calibration refits it.
stiffis-robot 1
name ur5e_links
length-unit m
angle-unit deg
#     i  a        d       alpha  theta_offset  min   max   stiffness_nm_per_rad
joint 1  0        0.1625   90    0             -360  360   1e9
joint 2  -0.425   0        0     0             -360  360   1e9
joint 3  -0.3922  0        0     0             -360  360   1e9
joint 4  0        0.1333   90    0             -360  360   1e9
joint 5  0        0.0997  -90    0             -360  360   1e9
joint 6  0        0.0996   0     0             -360  360   1e9
#    i  beam  length  EA     GJ         EI1        EI2        (length m; EA N; GJ, EI N m^2)
link 2  beam  0.425   rigid  2.18881e5  2.91841e5  2.91841e5
link 3  beam  0.3922  rigid  2.18881e5  2.91841e5  2.91841e5
end
