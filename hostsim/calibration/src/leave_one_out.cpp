#include <stiffis/calibration/leave_one_out.h>

#include <cmath>

namespace stiffis::calibration {

void leave_one_out(const RecordSet& records, const JointGroups& groups, const FixedValues& fixed,
                   const FitOptions& options, LeaveOneOutResult& result) {
  result = LeaveOneOutResult{};
  result.folds.resize(static_cast<std::size_t>(records.size()));
  double sum_sq = 0;
  int fitted = 0;
  for (int r = 0; r < records.size(); ++r) {
    LeaveOneOutFold& fold = result.folds[static_cast<std::size_t>(r)];
    fold.status = fit_stiffness(records.without(r), groups, fixed, options, fold.fit);
    if (fold.status != FitStatus::kOk) {
      ++result.refused_folds;
      continue;
    }
    const Record& record = records[r];
    const Vector6 predicted =
        predicted_deflection(record, fold.fit.compliance_rad_per_nm, fold.fit.link_scale);
    fold.predicted_magnitude_m = predicted.head<3>().norm();
    if (record.measured.quantity == MeasuredQuantity::kMagnitude) {
      fold.error = fold.predicted_magnitude_m - record.measured.magnitude_m;
    } else {
      const int rows = record.measured.quantity == MeasuredQuantity::kTwist ? 6 : 3;
      fold.error = (predicted - record.measured.deflection).head(rows).norm();
    }
    sum_sq += fold.error * fold.error;
    ++fitted;
  }
  result.rms_error = fitted > 0 ? std::sqrt(sum_sq / fitted) : 0;
}

}  // namespace stiffis::calibration
