#pragma once
// Internal to the engine (not part of the contract): the one way into a Workspace's plan and
// scratch, for the engine's own files and for tests that check what reset() compiled.

#include <stiffis/fuzzy/engine.h>

namespace stiffis::fuzzy::detail {

struct WorkspaceAccess {
  static Plan& plan(Workspace& ws) { return ws.plan_; }
  static const Plan& plan(const Workspace& ws) { return ws.plan_; }
  static Scratch& scratch(Workspace& ws) { return ws.scratch_; }
  static EvalReport& report(Workspace& ws) { return ws.report_; }
};

/// reset() with every fast strategy switched off: rules by their RPN, every output by the
/// general sampled or exact path over the aggregated set, nothing cached. The reference the
/// tests compare the fast strategies with (same definitions, different rounding).
void reset_reference(const System& system, Workspace& ws);

}  // namespace stiffis::fuzzy::detail
