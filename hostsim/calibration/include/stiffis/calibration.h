#pragma once
// stiffis::calibration (host only): joint- and link-stiffness identification from measured
// deflections (Dumas et al. 2011; links in the virtual-joint method). Records, joint and link
// groups, the links' fitted patterns, the fit and its leave-one-out check; see each header's
// contract.

#include <stiffis/calibration/fit.h>
#include <stiffis/calibration/joint_groups.h>
#include <stiffis/calibration/leave_one_out.h>
#include <stiffis/calibration/link_parameters.h>
#include <stiffis/calibration/record_set.h>
