#pragma once
// The fuzzy inference engine, all of its public headers: a read-only System (system.h) filled
// by a loader (stiffis/ruleformat) or by hand and checked by validate(), a per-instance
// Workspace, reset() once and evaluate() per cycle (engine.h). No heap, no exceptions, no OS
// calls; capacities fixed at compile time (capacity.h).

#include <stiffis/fuzzy/capacity.h>
#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>
#include <stiffis/fuzzy/operators.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/fuzzy/term_centroid.h>
