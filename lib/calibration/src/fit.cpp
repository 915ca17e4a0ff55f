#include <stiffis/calibration/fit.h>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stiffis::calibration {

namespace {

using Vector = Eigen::Matrix<double, kJointCount, 1>;
using Square = Eigen::Matrix<double, kJointCount, kJointCount>;
// Problems with n < 6 unknowns use the top-left n x n block of fixed 6x6 types; the unused
// diagonal is padded with 1 where a decomposition needs a regular matrix. (Eigen's dynamic
// types, even with a fixed maximum size, may take temporaries from the heap.)

// Largest compliance the non-linear fit may reach, as a multiple of the best common value: a
// joint a million times softer than the average is a data problem, not a joint.
constexpr double kUpperBoundFactor = 1e6;

std::size_t at(int index) {
  return static_cast<std::size_t>(index);
}

// Upper-triangular factor R and Q^T b of a stacked least-squares system, built one row at a
// time with Givens rotations: the stacked matrix itself is never stored.
class TriangularAccumulator {
 public:
  explicit TriangularAccumulator(int unknowns) : n_(unknowns) {}

  void add_row(Vector row, double rhs) {
    for (int k = 0; k < n_; ++k) {
      if (row(k) == 0.0) continue;
      const double radius = std::hypot(r_(k, k), row(k));
      const double cosine = r_(k, k) / radius;
      const double sine = row(k) / radius;
      for (int j = k; j < n_; ++j) {
        const double upper = r_(k, j);
        r_(k, j) = cosine * upper + sine * row(j);
        row(j) = -sine * upper + cosine * row(j);
      }
      const double upper_rhs = c_(k);
      c_(k) = cosine * upper_rhs + sine * rhs;
      rhs = -sine * upper_rhs + cosine * rhs;
    }
    residual_squared_ += rhs * rhs;
  }

  [[nodiscard]] const Square& r() const { return r_; }
  [[nodiscard]] const Vector& c() const { return c_; }
  // R with the unused diagonal set to 1. With unit-norm columns the largest singular value of R
  // is >= 1 and the smallest <= 1, so the padding changes neither rank nor condition number.
  [[nodiscard]] Square padded_r() const {
    Square padded = r_;
    for (int k = n_; k < kJointCount; ++k) padded(k, k) = 1;
    return padded;
  }
  // Back substitution R z = c; a zero pivot gives 0 for that unknown.
  [[nodiscard]] Vector solve() const {
    Vector z = Vector::Zero();
    for (int k = n_ - 1; k >= 0; --k) {
      double sum = c_(k);
      for (int j = k + 1; j < n_; ++j) sum -= r_(k, j) * z(j);
      z(k) = r_(k, k) != 0 ? sum / r_(k, k) : 0.0;
    }
    return z;
  }

 private:
  int n_;
  Square r_ = Square::Zero();
  Vector c_ = Vector::Zero();
  double residual_squared_ = 0;
};

// Rank, condition number and the joints involved in undetermined directions of R.
struct RankReport {
  int rank = 0;
  double condition_number = 0;
  std::uint8_t undetermined_group_mask = 0;
};

RankReport rank_of(const Square& padded_r, int n, double tolerance) {
  RankReport report;
  if (n == 0) return report;
  const Eigen::JacobiSVD<Square, Eigen::NoQRPreconditioner> svd(padded_r, Eigen::ComputeFullV);
  const Vector sigma = svd.singularValues();
  const double largest = sigma(0);
  const double smallest = sigma(kJointCount - 1);
  report.condition_number =
      smallest > 0 ? largest / smallest : std::numeric_limits<double>::infinity();
  unsigned mask = 0;
  for (int i = 0; i < kJointCount; ++i) {
    if (largest > 0 && sigma(i) > tolerance * largest) {
      ++report.rank;
      continue;
    }
    // Groups that take part noticeably in this undetermined direction (padding excluded).
    for (int k = 0; k < n; ++k) {
      if (std::abs(svd.matrixV()(k, i)) > 0.1) mask |= 1u << k;
    }
  }
  report.rank -= kJointCount - n;  // the padding's singular values are 1, always counted
  report.undetermined_group_mask = static_cast<std::uint8_t>(mask);
  return report;
}

std::uint8_t joints_of_groups(const JointGroups& groups, unsigned group_mask) {
  unsigned mask = 0;
  for (int g = 0; g < groups.group_count; ++g) {
    if (group_mask & (1u << g)) mask |= groups.joint_mask(g);
  }
  return static_cast<std::uint8_t>(mask);
}

// Rows of a record used as equations (vectors) or as the linear surrogate (magnitudes: the
// three translational rows, whose rank bounds what the magnitude can determine).
int rows_of(const Record& record) {
  return record.measured.quantity == MeasuredQuantity::kTwist ? 6 : 3;
}

// The problem in scaled group unknowns u (u_k = scale_k * y_k, y the group compliances): each
// record's B = A G diag(1/scale), so that every column has unit norm over the stacked rows.
class ScaledProblem {
 public:
  ScaledProblem(const RecordSet& records, const JointGroups& groups)
      : records_(records), groups_(groups) {
    Vector column_sq = Vector::Zero();
    for (int r = 0; r < records.size(); ++r) {
      const Eigen::Matrix<double, 6, kJointCount> b = grouped(records[r]);
      for (int row = 0; row < rows_of(records[r]); ++row) {
        column_sq += b.row(row).transpose().cwiseAbs2();
      }
    }
    scale_ = Vector::Ones();
    for (int k = 0; k < groups.group_count; ++k) {
      if (column_sq(k) > 0) scale_(k) = std::sqrt(column_sq(k));
    }
    column_norm_sq_ = column_sq;
  }

  // A G: column k the sum of the sensitivity columns of the joints in group k.
  [[nodiscard]] Eigen::Matrix<double, 6, kJointCount> grouped(const Record& record) const {
    Eigen::Matrix<double, 6, kJointCount> b = Eigen::Matrix<double, 6, kJointCount>::Zero();
    for (int j = 0; j < kJointCount; ++j) {
      b.col(groups_.group_of_joint[at(j)]) += record.sensitivity.col(j);
    }
    return b;
  }
  [[nodiscard]] Eigen::Matrix<double, 6, kJointCount> scaled(int index) const {
    Eigen::Matrix<double, 6, kJointCount> b = grouped(records_[index]);
    for (int k = 0; k < kJointCount; ++k) b.col(k) /= scale_(k);
    return b;
  }
  [[nodiscard]] const Vector& column_norm_sq() const { return column_norm_sq_; }
  [[nodiscard]] const Vector& scale() const { return scale_; }
  [[nodiscard]] int unknowns() const { return groups_.group_count; }
  [[nodiscard]] const RecordSet& records() const { return records_; }

 private:
  const RecordSet& records_;
  const JointGroups& groups_;
  Vector scale_ = Vector::Ones();
  Vector column_norm_sq_ = Vector::Zero();
};

// Lawson-Hanson NNLS on min |R u - c|, u >= 0, R upper triangular n x n of full rank.
Vector solve_nonnegative(const Square& r, const Vector& c, int n) {
  Vector u = Vector::Zero();
  std::array<bool, kJointCount> passive{};
  const double tolerance = 1e-12 * (r.topLeftCorner(n, n).norm() * c.head(n).norm() + 1e-300);
  for (int outer = 0; outer < 3 * n; ++outer) {
    const Vector gradient = r.transpose() * (c - r * u);
    int best = -1;
    double best_value = tolerance;
    for (int k = 0; k < n; ++k) {
      if (!passive[at(k)] && gradient(k) > best_value) {
        best = k;
        best_value = gradient(k);
      }
    }
    if (best < 0) break;
    passive[at(best)] = true;
    for (int inner = 0; inner <= n; ++inner) {
      // Unconstrained least squares on the passive columns.
      std::array<int, kJointCount> column{};
      int m = 0;
      for (int k = 0; k < n; ++k) {
        if (passive[at(k)]) column[at(m++)] = k;
      }
      TriangularAccumulator sub(m);
      for (int row = 0; row < n; ++row) {
        Vector packed = Vector::Zero();
        for (int i = 0; i < m; ++i) packed(i) = r(row, column[at(i)]);
        sub.add_row(packed, c(row));
      }
      const Vector z_passive = sub.solve();
      Vector z = Vector::Zero();
      for (int i = 0; i < m; ++i) z(column[at(i)]) = z_passive(i);
      bool feasible = true;
      for (int i = 0; i < m; ++i) feasible = feasible && z(column[at(i)]) > 0;
      if (feasible) {
        u = z;
        break;
      }
      // Step towards z until the first passive variable hits zero; it becomes active.
      double alpha = 1;
      for (int i = 0; i < m; ++i) {
        const int k = column[at(i)];
        if (z(k) <= 0) alpha = std::min(alpha, u(k) / (u(k) - z(k)));
      }
      u += alpha * (z - u);
      for (int i = 0; i < m; ++i) {
        const int k = column[at(i)];
        if (u(k) <= 1e-15 * u.cwiseAbs().maxCoeff()) {
          u(k) = 0;
          passive[at(k)] = false;
        }
      }
    }
  }
  return u;
}

// Residuals of the scaled problem at u: the cost (sum of squares) and the Gauss-Newton normal
// equations J^T J, J^T r with J = d(residuals)/du.
struct Evaluation {
  double cost = 0;
  Square normal = Square::Zero();
  Vector gradient = Vector::Zero();
};

Evaluation evaluate(const ScaledProblem& problem, const Vector& u) {
  Evaluation e;
  const RecordSet& records = problem.records();
  for (int r = 0; r < records.size(); ++r) {
    const Record& record = records[r];
    const Eigen::Matrix<double, 6, kJointCount> b = problem.scaled(r);
    const Vector6 predicted = b * u;
    if (record.measured.quantity == MeasuredQuantity::kMagnitude) {
      const double magnitude = predicted.head<3>().norm();
      const double residual = magnitude - record.measured.magnitude_m;
      e.cost += residual * residual;
      if (magnitude > 0) {
        const Vector row =
            (predicted.head<3>().transpose() * b.topRows<3>()).transpose() / magnitude;
        e.normal += row * row.transpose();
        e.gradient += row * residual;
      }
    } else {
      for (int i = 0; i < rows_of(record); ++i) {
        const double residual = predicted(i) - record.measured.deflection(i);
        e.cost += residual * residual;
        const Vector row = b.row(i).transpose();
        e.normal += row * row.transpose();
        e.gradient += row * residual;
      }
    }
  }
  return e;
}

struct LmOutcome {
  Vector u = Vector::Zero();
  double cost = 0;
  int iterations = 0;
  bool converged = false;
};

// Projected Levenberg-Marquardt on lower <= u <= upper: variables on a bound whose gradient
// pushes them outwards are held there (active set), the others take the damped Gauss-Newton
// step, clipped to the box. Terminates on a tiny step, a negligible decrease, a vanishing
// projected gradient, or when no damping gives descent; otherwise after max_iterations.
LmOutcome levenberg_marquardt(const ScaledProblem& problem, Vector u, const Vector& upper,
                              int max_iterations) {
  const int n = problem.unknowns();
  LmOutcome out;
  double lambda = 1e-3;
  Evaluation current = evaluate(problem, u);
  const double initial_cost = current.cost;
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    std::array<bool, kJointCount> held{};
    double projected_gradient = 0;
    for (int k = 0; k < n; ++k) {
      held[at(k)] =
          (u(k) <= 0 && current.gradient(k) > 0) || (u(k) >= upper(k) && current.gradient(k) < 0);
      if (!held[at(k)])
        projected_gradient = std::max(projected_gradient, std::abs(current.gradient(k)));
    }
    if (projected_gradient <= 1e-15 * std::sqrt(current.normal.trace() * (initial_cost + 1e-300))) {
      out.converged = true;
      break;
    }
    bool accepted = false;
    Evaluation trial;
    Vector u_trial = u;
    double step_size = 0;
    // Bounded: lambda grows by 4 per rejection and is capped at 1e12.
    while (lambda <= 1e12) {
      Square system = current.normal;
      Vector rhs = -current.gradient;
      for (int k = 0; k < kJointCount; ++k) {
        if (k >= n || held[at(k)]) {
          system.row(k).setZero();
          system.col(k).setZero();
          system(k, k) = 1;
          rhs(k) = 0;
        } else {
          system(k, k) = system(k, k) * (1 + lambda) + 1e-300;
        }
      }
      const Vector step = system.ldlt().solve(rhs);
      u_trial = (u + step).cwiseMax(0.0).cwiseMin(upper);
      step_size = (u_trial - u).cwiseAbs().maxCoeff();
      trial = evaluate(problem, u_trial);
      if (trial.cost < current.cost) {
        accepted = true;
        break;
      }
      lambda *= 4;
    }
    if (!accepted) {  // no damping gives descent: a minimum to machine precision
      out.converged = true;
      break;
    }
    const double decrease = current.cost - trial.cost;
    u = u_trial;
    current = trial;
    lambda = std::max(lambda / 3, 1e-12);
    if (step_size <= 1e-13 * u.cwiseAbs().maxCoeff() || decrease <= 1e-14 * trial.cost) {
      out.converged = true;
      ++out.iterations;
      break;
    }
  }
  out.u = u;
  out.cost = current.cost;
  return out;
}

// Condition and rank of the Jacobian of the residuals with respect to the scaled compliances
// u at the solution (columns normalised), the local identifiability of a non-linear fit.
RankReport local_rank(const ScaledProblem& problem, const Vector& u, double tolerance) {
  const RecordSet& records = problem.records();
  const int n = problem.unknowns();
  Vector column_sq = Vector::Zero();
  auto for_each_row = [&](auto&& visit) {
    for (int r = 0; r < records.size(); ++r) {
      const Record& record = records[r];
      const Eigen::Matrix<double, 6, kJointCount> b = problem.scaled(r);
      if (record.measured.quantity == MeasuredQuantity::kMagnitude) {
        const Eigen::Matrix<double, 3, 1> predicted = b.topRows<3>() * u;
        const double magnitude = predicted.norm();
        Vector row = Vector::Zero();
        if (magnitude > 0) row = (predicted.transpose() * b.topRows<3>()).transpose() / magnitude;
        visit(row);
      } else {
        for (int i = 0; i < rows_of(record); ++i) visit(Vector(b.row(i).transpose()));
      }
    }
  };
  for_each_row([&](const Vector& row) { column_sq += row.cwiseAbs2(); });
  TriangularAccumulator acc(n);
  for_each_row([&](const Vector& row) {
    Vector normalised = Vector::Zero();
    for (int k = 0; k < n; ++k) {
      normalised(k) = column_sq(k) > 0 ? row(k) / std::sqrt(column_sq(k)) : 0.0;
    }
    acc.add_row(normalised, 0);
  });
  return rank_of(acc.padded_r(), n, tolerance);
}

void fill_residuals(const RecordSet& records, FitResult& result) {
  double sum_sq = 0;
  for (int r = 0; r < records.size(); ++r) {
    const Record& record = records[r];
    const Vector6 predicted = predicted_deflection(record, result.compliance_rad_per_nm);
    result.predicted_magnitude_m[at(r)] = predicted.head<3>().norm();
    if (record.measured.quantity == MeasuredQuantity::kMagnitude) {
      result.residual[at(r)] = predicted.head<3>().norm() - record.measured.magnitude_m;
      sum_sq += result.residual[at(r)] * result.residual[at(r)];
    } else {
      const int rows = rows_of(record);
      const double norm_sq = (predicted - record.measured.deflection).head(rows).squaredNorm();
      result.residual[at(r)] = std::sqrt(norm_sq);
      sum_sq += norm_sq;
    }
  }
  result.rms_residual = result.equations > 0 ? std::sqrt(sum_sq / result.equations) : 0;
}

// Relative standard errors of the group values from the Gauss-Newton covariance at u.
void set_standard_errors(const ScaledProblem& problem, const JointGroups& groups, const Vector& u,
                         FitResult& result) {
  const int n = problem.unknowns();
  const Evaluation at_solution = evaluate(problem, u);
  const int redundancy = result.equations - n;
  const double variance =
      redundancy > 0 ? at_solution.cost / redundancy : std::numeric_limits<double>::quiet_NaN();
  Square normal = at_solution.normal;
  for (int k = n; k < kJointCount; ++k) normal(k, k) = 1;
  const Eigen::LDLT<Square> factor(normal);
  double smallest_pivot = std::numeric_limits<double>::infinity();
  double largest_pivot = 0;
  for (int k = 0; k < kJointCount; ++k) {
    smallest_pivot = std::min(smallest_pivot, factor.vectorD()(k));
    largest_pivot = std::max(largest_pivot, factor.vectorD()(k));
  }
  const bool invertible = factor.info() == Eigen::Success && smallest_pivot > 1e-14 * largest_pivot;
  for (int j = 0; j < kJointCount; ++j) {
    const int g = groups.group_of_joint[at(j)];
    double relative = std::numeric_limits<double>::infinity();
    if (invertible && u(g) > 0) {
      Vector unit = Vector::Zero();
      unit(g) = 1;
      const double covariance = factor.solve(unit)(g);
      relative = std::sqrt(variance * covariance) / u(g);
    }
    result.relative_standard_error(j) = relative;
  }
}

// Fills the per-joint values from scaled group values u.
void set_values(const ScaledProblem& problem, const JointGroups& groups, const Vector& u,
                FitResult& result) {
  for (int j = 0; j < kJointCount; ++j) {
    const int g = groups.group_of_joint[at(j)];
    const double compliance = u(g) / problem.scale()(g);
    result.compliance_rad_per_nm(j) = compliance;
    result.stiffness_nm_per_rad(j) =
        compliance > 0 ? 1.0 / compliance : std::numeric_limits<double>::infinity();
  }
}

}  // namespace

FitStatus fit_joint_stiffness(const RecordSet& records, const JointGroups& groups,
                              const FitOptions& options, FitResult& result) {
  result = FitResult{};
  const int n = groups.group_count;
  result.unknowns = n;
  bool groups_valid = n >= 1 && n <= kJointCount;
  for (int j = 0; j < kJointCount; ++j) {
    groups_valid = groups_valid && groups.group_of_joint[at(j)] < n;
  }
  if (!groups_valid) return result.status = FitStatus::kInvalidGroups;
  if (records.size() == 0) return result.status = FitStatus::kNoRecords;

  bool all_vectors = true;
  int fewest_equations_per_record = 6;
  bool any_deflection = false;
  for (int r = 0; r < records.size(); ++r) {
    const Measurement& m = records[r].measured;
    const int count = equation_count(m.quantity);
    result.equations += count;
    fewest_equations_per_record = std::min(fewest_equations_per_record, count);
    if (m.quantity == MeasuredQuantity::kMagnitude) {
      all_vectors = false;
      any_deflection = any_deflection || m.magnitude_m > 0;
    } else {
      any_deflection = any_deflection || m.deflection.head(rows_of(records[r])).norm() > 0;
    }
  }

  const ScaledProblem problem(records, groups);
  // A group whose column is zero in every measured row changes nothing that was measured.
  {
    unsigned unloaded = 0;
    double largest = 0;
    for (int k = 0; k < n; ++k) largest = std::max(largest, problem.column_norm_sq()(k));
    for (int k = 0; k < n; ++k) {
      if (!(problem.column_norm_sq()(k) > 1e-24 * largest)) unloaded |= groups.joint_mask(k);
    }
    result.unobservable_joint_mask = static_cast<std::uint8_t>(unloaded);
  }

  // Rank of the stacked linear sensitivity, columns normalised.
  TriangularAccumulator linear(n);
  for (int r = 0; r < records.size(); ++r) {
    const Eigen::Matrix<double, 6, kJointCount> b = problem.scaled(r);
    const bool vector = records[r].measured.quantity != MeasuredQuantity::kMagnitude;
    for (int i = 0; i < rows_of(records[r]); ++i) {
      linear.add_row(b.row(i).transpose(), vector ? records[r].measured.deflection(i) : 0.0);
    }
  }
  const RankReport linear_rank = rank_of(linear.padded_r(), n, options.rank_tolerance);
  result.independent_equations = std::min(linear_rank.rank, result.equations);
  result.condition_number = linear_rank.condition_number;

  auto needed_records = [&](int deficit) {
    return (deficit + fewest_equations_per_record - 1) / fewest_equations_per_record;
  };
  if (result.unobservable_joint_mask != 0) return result.status = FitStatus::kJointUnobservable;
  if (result.equations < n) {
    result.more_records_needed = needed_records(n - result.equations);
    return result.status = FitStatus::kTooFewEquations;
  }
  if (linear_rank.rank < n) {
    result.more_records_needed = needed_records(n - linear_rank.rank);
    result.undetermined_joint_mask = joints_of_groups(groups, linear_rank.undetermined_group_mask);
    return result.status = FitStatus::kRankDeficient;
  }
  if (!any_deflection) return result.status = FitStatus::kZeroDeflection;

  if (all_vectors) {
    result.method = FitMethod::kNonNegativeLeastSquares;
    const Vector u = solve_nonnegative(linear.r(), linear.c(), n);
    set_values(problem, groups, u, result);
    for (int k = 0; k < n; ++k) {
      if (u(k) == 0) result.at_bound_joint_mask |= groups.joint_mask(k);
    }
    fill_residuals(records, result);
    set_standard_errors(problem, groups, u, result);
    return result.status = FitStatus::kOk;
  }

  // Non-linear: start from the best single common value c0 (u_k = c0 for all groups), which is
  // a one-dimensional linear least-squares problem.
  result.method = FitMethod::kLevenbergMarquardt;
  double numerator = 0;
  double denominator = 0;
  double fallback_numerator = 0;
  for (int r = 0; r < records.size(); ++r) {
    const Vector6 unit_prediction = problem.scaled(r) * Vector::Ones();
    const Record& record = records[r];
    if (record.measured.quantity == MeasuredQuantity::kMagnitude) {
      const double p = unit_prediction.head<3>().norm();
      numerator += p * record.measured.magnitude_m;
      fallback_numerator += p * record.measured.magnitude_m;
      denominator += p * p;
    } else {
      const int rows = rows_of(record);
      numerator += unit_prediction.head(rows).dot(record.measured.deflection.head(rows));
      fallback_numerator +=
          unit_prediction.head(rows).norm() * record.measured.deflection.head(rows).norm();
      denominator += unit_prediction.head(rows).squaredNorm();
    }
  }
  const double common = numerator > 0 ? numerator / denominator : fallback_numerator / denominator;
  Vector upper = Vector::Zero();
  upper.head(n).setConstant(common * kUpperBoundFactor);

  LmOutcome best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int start = 0; start < 1 + 2 * n; ++start) {
    Vector u0 = Vector::Zero();
    u0.head(n).setConstant(common);
    if (start > 0) u0((start - 1) / 2) *= start % 2 == 1 ? 10.0 : 0.1;
    const LmOutcome outcome = levenberg_marquardt(problem, u0, upper, options.max_iterations);
    if (outcome.cost < best.cost) best = outcome;
  }
  const Vector u = best.u;
  for (int k = 0; k < n; ++k) {
    if (u(k) <= 0 || u(k) >= upper(k)) result.at_bound_joint_mask |= groups.joint_mask(k);
  }
  set_values(problem, groups, u, result);
  result.iterations = best.iterations;
  fill_residuals(records, result);
  set_standard_errors(problem, groups, u, result);
  const RankReport at_solution = local_rank(problem, u, options.rank_tolerance);
  result.condition_number = at_solution.condition_number;
  result.independent_equations = at_solution.rank;
  if (at_solution.rank < n) {
    result.more_records_needed = needed_records(n - at_solution.rank);
    result.undetermined_joint_mask = joints_of_groups(groups, at_solution.undetermined_group_mask);
    return result.status = FitStatus::kRankDeficient;
  }
  return result.status = best.converged ? FitStatus::kOk : FitStatus::kNotConverged;
}

const char* to_string(FitStatus status) {
  switch (status) {
    case FitStatus::kOk:
      return "fitted";
    case FitStatus::kInvalidGroups:
      return "invalid joint groups";
    case FitStatus::kNoRecords:
      return "no records";
    case FitStatus::kZeroDeflection:
      return "every measured deflection is zero";
    case FitStatus::kJointUnobservable:
      return "a joint's compliance changes no measured value";
    case FitStatus::kTooFewEquations:
      return "too few equations for the unknowns";
    case FitStatus::kRankDeficient:
      return "the records do not determine every unknown";
    case FitStatus::kNotConverged:
      return "the non-linear fit did not converge";
  }
  return "unknown status";
}

namespace {

// Appends "4, 5 and 6" for the joints in `mask`.
int append_joints(char* buffer, std::size_t size, int used, std::uint8_t mask) {
  int count = 0;
  for (int j = 0; j < kJointCount; ++j) count += (mask >> j) & 1;
  int written = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (!((mask >> j) & 1)) continue;
    const char* separator = written == 0 ? "" : (written == count - 1 ? " and " : ", ");
    const std::size_t offset = used < 0 || at(used) >= size ? size : at(used);
    const int n = std::snprintf(buffer + (offset < size ? offset : size - 1),
                                offset < size ? size - offset : 1, "%s%d", separator, j + 1);
    used += n;
    ++written;
  }
  return used;
}

}  // namespace

int describe_fit(const FitResult& result, char* buffer, std::size_t size) {
  if (size == 0) return 0;
  int used = 0;
  auto put = [&](const char* format, auto... values) {
    const std::size_t offset = at(used) < size ? at(used) : size - 1;
    // Every call passes a literal; without arguments it goes through "%s" so that clang's
    // -Wformat-security can see that too.
    if constexpr (sizeof...(values) == 0) {
      used += std::snprintf(buffer + offset, size - offset, "%s", format);
    } else {
      used += std::snprintf(buffer + offset, size - offset, format, values...);
    }
  };
  switch (result.status) {
    case FitStatus::kOk:
      put("fitted %d unknowns from %d equations (condition number %.3g)", result.unknowns,
          result.equations, result.condition_number);
      break;
    case FitStatus::kInvalidGroups:
      put("invalid joint groups (1..6 groups, each joint in one)");
      break;
    case FitStatus::kNoRecords:
      put("no records to fit");
      break;
    case FitStatus::kZeroDeflection:
      put("every measured deflection is zero: the joints look rigid, nothing can be fitted");
      break;
    case FitStatus::kJointUnobservable: {
      const bool several =
          (result.unobservable_joint_mask & (result.unobservable_joint_mask - 1)) != 0;
      put("underdetermined: the compliance of joint%s ", several ? "s" : "");
      used = append_joints(buffer, size, used, result.unobservable_joint_mask);
      put(" changes no measured value in any record (no load puts torque on %s, or only "
          "translations are measured at a point on %s axis, as joint 6 at the flange), so %s "
          "stiffness cannot be identified; load %s with a moment and measure rotations or a point "
          "off the axis (a TCP), or share %s value with other joints, e.g. --groups 1-3,4-6",
          several ? "them" : "it", several ? "their" : "its", several ? "their" : "its",
          several ? "them" : "it", several ? "their" : "its");
      break;
    }
    case FitStatus::kTooFewEquations:
      put("underdetermined: %d unknown%s (one per joint group) but only %d equation%s (1 per "
          "magnitude record, 3 per deflection vector, 6 per twist); add at least %d more "
          "record%s in other postures, or share values between joints with --groups",
          result.unknowns, result.unknowns == 1 ? "" : "s", result.equations,
          result.equations == 1 ? "" : "s", result.more_records_needed,
          result.more_records_needed == 1 ? "" : "s");
      if (result.equations >= 2) {
        put(" (e.g. --groups 1-3,4-6: 2 unknowns, the UR's two joint sizes)");
      } else {
        put(" (e.g. --groups 1-6: 1 unknown)");
      }
      break;
    case FitStatus::kRankDeficient:
      put("underdetermined: %d unknowns but the records determine only %d independent "
          "combination%s (condition number %.3g); joints ",
          result.unknowns, result.independent_equations,
          result.independent_equations == 1 ? "" : "s", result.condition_number);
      used = append_joints(buffer, size, used, result.undetermined_joint_mask);
      put(" deflect the loaded point in ways these records cannot tell apart: add at least %d "
          "more record%s in other postures or load directions, or put those joints in one group "
          "with --groups",
          result.more_records_needed, result.more_records_needed == 1 ? "" : "s");
      break;
    case FitStatus::kNotConverged:
      put("the non-linear fit did not converge in its iteration limit; the values are the best "
          "found (rms residual %.3g)",
          result.rms_residual);
      break;
  }
  return used;
}

}  // namespace stiffis::calibration
