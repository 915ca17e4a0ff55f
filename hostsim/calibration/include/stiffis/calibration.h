#pragma once
// stiffis::calibration (host only): joint-stiffness identification from measured deflections
// (Dumas et al. 2011). Records, joint groups and the fit; see each header's contract.

#include <stiffis/calibration/fit.h>
#include <stiffis/calibration/joint_groups.h>
#include <stiffis/calibration/record_set.h>
