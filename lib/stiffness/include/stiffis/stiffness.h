#pragma once
// stiffis::stiffness: the Jacobian stiffness kernel (compliance J K^-1 J^T, deflection under the
// working wrench, stiffness indices, optional CCT) at fixed cost, no heap; the kernel is in
// kernel.h, its building blocks in compliance.h, link compliance (virtual-joint method) in
// link_compliance.h.

#include <stiffis/stiffness/compliance.h>
#include <stiffis/stiffness/kernel.h>
#include <stiffis/stiffness/link_compliance.h>
