#pragma once
// Leave-one-out cross-validation of a fit: each record in turn is left out, the same groups are
// fitted to the others, and the left-out record is predicted. With few records (the study's
// five) the in-sample residual flatters a model with more unknowns; the leave-one-out error is
// what a posture the fit has not seen would get.
//
// Cost: records x one fit_stiffness() (fit.h) on records - 1 records. Memory: host heap, a copy
// of the records per fold and O(records) results. Re-entrant. Errors: a fold whose fit is
// refused is reported by its status and left out of the rms; nothing is thrown but
// std::bad_alloc.

#include <stiffis/calibration/fit.h>

#include <vector>

namespace stiffis::calibration {

/// One fold: the record left out and what the others predict for it.
struct LeaveOneOutFold {
  FitStatus status = FitStatus::kNoRecords;  ///< of the fit without this record
  double predicted_magnitude_m = 0;          ///< predicted |dp| for the left-out record, m
  /// Magnitude records: predicted - measured |dp| (m, signed); vector records: |predicted -
  /// measured| over the measured rows (m, rad).
  double error = 0;
  FitResult fit{};  ///< the fold's fit (values, standard errors)
};

/// Every fold, in record order.
struct LeaveOneOutResult {
  std::vector<LeaveOneOutFold> folds;  ///< one per record
  double rms_error = 0;                ///< over the folds that fitted (kOk), m (rad)
  int refused_folds = 0;               ///< folds whose fit was refused or did not converge
};

/// Runs every fold of `records` with `groups` and `fixed`; overwrites `result`.
void leave_one_out(const RecordSet& records, const JointGroups& groups, const FixedValues& fixed,
                   const FitOptions& options, LeaveOneOutResult& result);

}  // namespace stiffis::calibration
