#include <stiffis/calibration/fit.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace stiffis::calibration {

namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;
using Index = Eigen::Index;

constexpr int kJoints = static_cast<int>(kinematics::kJointCount);

// Largest compliance the non-linear fit may reach, as a multiple of the best common value: a
// joint a million times softer than the average is a data problem, not a joint.
constexpr double kUpperBoundFactor = 1e6;

std::size_t at(Index index) {
  return static_cast<std::size_t>(index);
}

// Rows of a record used as equations (vectors) or as the linear surrogate (magnitudes: the
// three translational rows, whose rank bounds what the magnitude can determine).
int rows_of(const Record& record) {
  return record.measured.quantity == MeasuredQuantity::kTwist ? 6 : 3;
}

// Rank, condition number and the groups involved in undetermined directions.
struct RankReport {
  int rank = 0;
  double condition_number = 0;
  std::uint8_t undetermined_group_mask = 0;
};

// Of a stacked (linearised) problem, its columns normalised first. Fewer rows than columns are
// padded with zero rows, so that the missing directions count as singular values of 0.
RankReport rank_of(Matrix stacked, double tolerance) {
  RankReport report;
  const Index n = stacked.cols();
  if (n == 0) return report;
  for (Index k = 0; k < n; ++k) {
    const double norm = stacked.col(k).norm();
    if (norm > 0) stacked.col(k) /= norm;
  }
  if (stacked.rows() < n) stacked.conservativeResizeLike(Matrix::Zero(n, n));
  const Eigen::JacobiSVD<Matrix> svd(stacked, Eigen::ComputeThinV);
  const Vector& sigma = svd.singularValues();
  const double largest = sigma(0);
  const double smallest = sigma(n - 1);
  report.condition_number =
      smallest > 0 ? largest / smallest : std::numeric_limits<double>::infinity();
  unsigned mask = 0;
  for (Index i = 0; i < n; ++i) {
    if (largest > 0 && sigma(i) > tolerance * largest) {
      ++report.rank;
      continue;
    }
    // Groups that take part noticeably in this undetermined direction.
    for (Index k = 0; k < n; ++k) {
      if (std::abs(svd.matrixV()(k, i)) > 0.1) mask |= 1u << k;
    }
  }
  report.undetermined_group_mask = static_cast<std::uint8_t>(mask);
  return report;
}

// The joints (or links) of the groups in `group_mask`, as a joint (link) mask.
std::uint8_t members_of_groups(const JointGroups& groups, unsigned group_mask, bool links) {
  unsigned mask = 0;
  for (int g = 0; g < groups.group_count; ++g) {
    if (group_mask & (1u << g)) mask |= links ? groups.link_mask(g) : groups.joint_mask(g);
  }
  return static_cast<std::uint8_t>(mask);
}

std::uint8_t joints_of_groups(const JointGroups& groups, unsigned group_mask) {
  return members_of_groups(groups, group_mask, false);
}

std::uint8_t links_of_groups(const JointGroups& groups, unsigned group_mask) {
  return members_of_groups(groups, group_mask, true);
}

// The problem in scaled group unknowns u (u_k = scale_k * y_k, y the group compliances and link
// scales): each record's B = [A L] G diag(1/scale), so that every column has unit norm over the
// stacked rows, and its offset o, the fixed joints' and links' deflection. All six rows of every
// record are kept (6 * records x groups); rows_of() says which are used.
class ScaledProblem {
 public:
  ScaledProblem(const RecordSet& records, const JointGroups& groups, const FixedValues& fixed)
      : records_(records),
        b_(Matrix::Zero(6 * Index{records.size()}, groups.group_count)),
        offset_(Vector::Zero(6 * Index{records.size()})) {
    for (int r = 0; r < records.size(); ++r) {
      // A fitted column joins its group's; a fixed one adds its known deflection.
      auto add = [&](std::uint8_t group, const Vector6& column, double fixed_value) {
        if (group == kFixed) {
          offset_.segment<6>(6 * Index{r}) += column * fixed_value;
        } else {
          b_.block<6, 1>(6 * Index{r}, group) += column;
        }
      };
      const Record& record_r = records[r];
      for (int j = 0; j < kJoints; ++j) {
        add(groups.group_of_joint[at(j)], record_r.sensitivity.col(j),
            fixed.joint_compliance_rad_per_nm(j));
        add(groups.group_of_link[at(j)], record_r.link_sensitivity.col(j), fixed.link_scale(j));
      }
    }
    column_norm_sq_ = Vector::Zero(b_.cols());
    for (int r = 0; r < records.size(); ++r) {
      column_norm_sq_ += record(r).topRows(rows_of(records[r])).colwise().squaredNorm().transpose();
    }
    scale_ = Vector::Ones(b_.cols());
    for (Index k = 0; k < b_.cols(); ++k) {
      if (column_norm_sq_(k) > 0) scale_(k) = std::sqrt(column_norm_sq_(k));
    }
    b_ = b_ * scale_.cwiseInverse().asDiagonal();
  }

  // The scaled 6 x groups block of record r.
  [[nodiscard]] Eigen::Block<const Matrix, 6, Eigen::Dynamic> record(int r) const {
    return b_.middleRows<6>(6 * Index{r});
  }
  // The fixed part's deflection of record r.
  [[nodiscard]] Eigen::VectorBlock<const Vector, 6> offset(int r) const {
    return offset_.segment<6>(6 * Index{r});
  }
  [[nodiscard]] const Vector& column_norm_sq() const { return column_norm_sq_; }
  [[nodiscard]] const Vector& scale() const { return scale_; }
  [[nodiscard]] int unknowns() const { return static_cast<int>(b_.cols()); }
  [[nodiscard]] const RecordSet& records() const { return records_; }
  [[nodiscard]] int equations() const {
    int count = 0;
    for (int r = 0; r < records_.size(); ++r)
      count += equation_count(records_[r].measured.quantity);
    return count;
  }

  // The used rows stacked, and the measured values of the vector rows (0 for magnitudes'
  // surrogate rows): the linear least-squares problem min |B u - d|.
  void linear(Matrix& b, Vector& d) const {
    Index rows = 0;
    for (int r = 0; r < records_.size(); ++r) rows += rows_of(records_[r]);
    b.resize(rows, b_.cols());
    d.resize(rows);
    Index row = 0;
    for (int r = 0; r < records_.size(); ++r) {
      const Record& record_r = records_[r];
      const int used = rows_of(record_r);
      b.middleRows(row, used) = record(r).topRows(used);
      if (record_r.measured.quantity == MeasuredQuantity::kMagnitude) {
        d.segment(row, used).setZero();
      } else {
        d.segment(row, used) = (record_r.measured.deflection - offset(r)).head(used);
      }
      row += used;
    }
  }

  // Residuals (predicted - measured, one per equation) at u and, if wanted, their Jacobian
  // d(residuals)/du. A magnitude's row is the unit predicted translation times B's top rows.
  void residuals(const Vector& u, Vector& residual, Matrix* jacobian) const {
    residual.resize(equations());
    if (jacobian != nullptr) jacobian->setZero(residual.size(), b_.cols());
    Index row = 0;
    for (int r = 0; r < records_.size(); ++r) {
      const Record& record_r = records_[r];
      const auto b = record(r);
      const Vector6 predicted = b * u + offset(r);
      if (record_r.measured.quantity == MeasuredQuantity::kMagnitude) {
        const double magnitude = predicted.head<3>().norm();
        residual(row) = magnitude - record_r.measured.magnitude_m;
        if (jacobian != nullptr && magnitude > 0) {
          jacobian->row(row) = predicted.head<3>().transpose() * b.topRows<3>() / magnitude;
        }
        ++row;
      } else {
        const int used = rows_of(record_r);
        // Evaluated whole before the head is taken: aarch64 g++ 12 at -O3 reported `predicted`
        // as maybe used uninitialized inside the fused head(used) of the difference.
        const Vector6 difference = predicted - record_r.measured.deflection;
        residual.segment(row, used) = difference.head(used);
        if (jacobian != nullptr) jacobian->middleRows(row, used) = b.topRows(used);
        row += used;
      }
    }
  }

 private:
  const RecordSet& records_;
  Matrix b_;
  Vector offset_;
  Vector scale_;
  Vector column_norm_sq_;
};

// Least squares on the columns `passive` of r (the others held at 0), by Householder QR.
Vector solve_on(const Matrix& r, const Vector& c, const std::vector<Index>& passive) {
  Vector z = Vector::Zero(r.cols());
  if (passive.empty()) return z;
  const Matrix sub = r(Eigen::all, passive);
  const Vector z_passive = sub.householderQr().solve(c);
  for (std::size_t i = 0; i < passive.size(); ++i) z(passive[i]) = z_passive(Index(i));
  return z;
}

// Lawson-Hanson NNLS, min |B u - d| with u >= 0, B of full column rank. One Householder QR
// reduces it to the n x n triangular R and c = (Q^T d)_1..n: |B u - d|^2 = |R u - c|^2 + const,
// so the active-set iterations work on n rows, not on every equation.
Vector solve_nonnegative(const Matrix& b, const Vector& d) {
  const Index n = b.cols();
  const Eigen::HouseholderQR<Matrix> qr(b);
  const Matrix r = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
  const Vector c = (qr.householderQ().transpose() * d).head(n);
  Vector u = Vector::Zero(n);
  std::vector<bool> passive(at(n), false);
  const double tolerance = 1e-12 * (r.norm() * c.norm() + 1e-300);
  for (Index outer = 0; outer < 3 * n; ++outer) {
    const Vector gradient = r.transpose() * (c - r * u);
    Index best = -1;
    double best_value = tolerance;
    for (Index k = 0; k < n; ++k) {
      if (!passive[at(k)] && gradient(k) > best_value) {
        best = k;
        best_value = gradient(k);
      }
    }
    if (best < 0) break;
    passive[at(best)] = true;
    for (Index inner = 0; inner <= n; ++inner) {
      std::vector<Index> columns;
      for (Index k = 0; k < n; ++k) {
        if (passive[at(k)]) columns.push_back(k);
      }
      const Vector z = solve_on(r, c, columns);
      bool feasible = true;
      for (const Index k : columns) feasible = feasible && z(k) > 0;
      if (feasible) {
        u = z;
        break;
      }
      // Step towards z until the first passive variable hits zero; it becomes active.
      double alpha = 1;
      for (const Index k : columns) {
        if (z(k) <= 0) alpha = std::min(alpha, u(k) / (u(k) - z(k)));
      }
      u += alpha * (z - u);
      for (const Index k : columns) {
        if (u(k) <= 1e-15 * u.cwiseAbs().maxCoeff()) {
          u(k) = 0;
          passive[at(k)] = false;
        }
      }
    }
  }
  return u;
}

// The residuals as a function of the free unknowns (the held ones fixed), for Eigen's LM.
struct FreeResiduals : Eigen::DenseFunctor<double> {
  FreeResiduals(const ScaledProblem& problem, const Vector& fixed, std::vector<Index> free)
      : Eigen::DenseFunctor<double>(static_cast<int>(free.size()), problem.equations()),
        problem_(problem),
        fixed_(fixed),
        free_(std::move(free)) {}

  [[nodiscard]] Vector expand(const InputType& v) const {
    Vector u = fixed_;
    for (std::size_t i = 0; i < free_.size(); ++i) u(free_[i]) = v(Index(i));
    return u;
  }
  int operator()(const InputType& v, ValueType& residual) const {
    problem_.residuals(expand(v), residual, nullptr);
    return 0;
  }
  int df(const InputType& v, JacobianType& jacobian) const {
    Vector residual;
    Matrix full;
    problem_.residuals(expand(v), residual, &full);
    jacobian = full(Eigen::all, free_);
    return 0;
  }

  const ScaledProblem& problem_;
  Vector fixed_;
  std::vector<Index> free_;
};

struct LmOutcome {
  Vector u;
  double cost = 0;
  int iterations = 0;
  bool converged = true;
};

// Eigen's LM inside an active set for 0 <= u <= upper: each round minimises over the free
// unknowns; a minimiser outside the box is cut back, along the segment from the feasible start,
// to where the first unknown reaches its bound, which is then held; when the minimiser is
// inside, a held unknown whose gradient points into the box is released. Each round holds or
// releases at least one unknown, and the rounds are bounded by 3 * unknowns.
LmOutcome bounded_levenberg_marquardt(const ScaledProblem& problem, Vector u, const Vector& upper,
                                      int max_evaluations) {
  const Index n = problem.unknowns();
  LmOutcome out;
  std::vector<bool> held(at(n), false);
  for (Index round = 0; round < 3 * n; ++round) {
    std::vector<Index> free;
    for (Index k = 0; k < n; ++k) {
      if (!held[at(k)]) free.push_back(k);
    }
    if (!free.empty()) {
      FreeResiduals functor(problem, u, free);
      Eigen::LevenbergMarquardt<FreeResiduals> lm(functor);
      // MINPACK's own stopping rules, tightened to a relative step of 1e-13 and a relative
      // cost decrease of 1e-14: the values then converge to ~1e-7 of the cost's curvature.
      lm.setXtol(1e-13);
      lm.setFtol(1e-14);
      lm.setGtol(0);
      lm.setMaxfev(max_evaluations);
      Vector v = u(free);
      const Eigen::LevenbergMarquardtSpace::Status status = lm.minimize(v);
      out.iterations += static_cast<int>(lm.iterations());
      if (status == Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation) {
        out.converged = false;
      }
      const Vector candidate = functor.expand(v);
      double alpha = 1;
      for (const Index k : free) {
        if (candidate(k) < 0) alpha = std::min(alpha, u(k) / (u(k) - candidate(k)));
        if (candidate(k) > upper(k))
          alpha = std::min(alpha, (upper(k) - u(k)) / (candidate(k) - u(k)));
      }
      if (alpha < 1) {
        u += alpha * (candidate - u);
        for (const Index k : free) {
          if (u(k) <= 1e-15 * upper(k)) {
            u(k) = 0;
            held[at(k)] = true;
          } else if (u(k) >= upper(k) * (1 - 1e-15)) {
            u(k) = upper(k);
            held[at(k)] = true;
          }
        }
        continue;
      }
      u = candidate;
    }
    // Inside the box: release the held unknown whose gradient most wants it back inside.
    Vector residual;
    Matrix jacobian;
    problem.residuals(u, residual, &jacobian);
    const Vector gradient = jacobian.transpose() * residual;
    const double scale = 1e-12 * jacobian.norm() * residual.norm();
    Index release = -1;
    double strongest = scale;
    for (Index k = 0; k < n; ++k) {
      if (!held[at(k)]) continue;
      const double inward = u(k) <= 0 ? -gradient(k) : gradient(k);
      if (inward > strongest) {
        release = k;
        strongest = inward;
      }
    }
    if (release < 0) break;
    held[at(release)] = false;
  }
  Vector residual;
  problem.residuals(u, residual, nullptr);
  out.u = u;
  out.cost = residual.squaredNorm();
  return out;
}

void fill_residuals(const RecordSet& records, FitResult& result) {
  double sum_sq = 0;
  result.residual.assign(at(records.size()), 0.0);
  result.predicted_magnitude_m.assign(at(records.size()), 0.0);
  for (int r = 0; r < records.size(); ++r) {
    const Record& record = records[r];
    const Vector6 predicted =
        predicted_deflection(record, result.compliance_rad_per_nm, result.link_scale);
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
  Vector residual;
  Matrix jacobian;
  problem.residuals(u, residual, &jacobian);
  const int redundancy = result.equations - n;
  const double variance = redundancy > 0 ? residual.squaredNorm() / redundancy
                                         : std::numeric_limits<double>::quiet_NaN();
  const Matrix normal = jacobian.transpose() * jacobian;
  const Eigen::LDLT<Matrix> factor(normal);
  const double smallest_pivot = factor.vectorD().minCoeff();
  const double largest_pivot = factor.vectorD().maxCoeff();
  const bool invertible = factor.info() == Eigen::Success && smallest_pivot > 1e-14 * largest_pivot;
  auto relative_error = [&](int g) {
    if (g == kFixed) return 0.0;
    double relative = std::numeric_limits<double>::infinity();
    if (invertible && u(g) > 0) {
      const double covariance = factor.solve(Vector::Unit(n, g))(g);
      relative = std::sqrt(variance * covariance) / u(g);
    }
    return relative;
  };
  for (int j = 0; j < kJoints; ++j) {
    result.relative_standard_error(j) = relative_error(groups.group_of_joint[at(j)]);
    result.link_relative_standard_error(j) = relative_error(groups.group_of_link[at(j)]);
  }
}

// Fills the per-joint and per-link values from scaled group values u and the fixed ones.
void set_values(const ScaledProblem& problem, const JointGroups& groups, const FixedValues& fixed,
                const Vector& u, FitResult& result) {
  for (int j = 0; j < kJoints; ++j) {
    const int link_group = groups.group_of_link[at(j)];
    result.link_scale(j) =
        link_group == kFixed ? fixed.link_scale(j) : u(link_group) / problem.scale()(link_group);
    const int g = groups.group_of_joint[at(j)];
    const double compliance =
        g == kFixed ? fixed.joint_compliance_rad_per_nm(j) : u(g) / problem.scale()(g);
    result.compliance_rad_per_nm(j) = compliance;
    result.stiffness_nm_per_rad(j) =
        compliance > 0 ? 1.0 / compliance : std::numeric_limits<double>::infinity();
  }
}

}  // namespace

FixedValues fixed_values_of(const kinematics::RobotModel& robot) {
  FixedValues fixed;
  fixed.joint_compliance_rad_per_nm = robot.joint_stiffness().cwiseInverse();
  for (int j = 0; j < kJoints; ++j) {
    fixed.link_scale(j) = robot.links[at(j)].kind == kinematics::LinkComplianceKind::kRigid ? 0 : 1;
  }
  return fixed;
}

FitStatus fit_joint_stiffness(const RecordSet& records, const JointGroups& groups,
                              const FitOptions& options, FitResult& result) {
  return fit_stiffness(records, groups, FixedValues{}, options, result);
}

FitStatus fit_stiffness(const RecordSet& records, const JointGroups& groups,
                        const FixedValues& fixed, const FitOptions& options, FitResult& result) {
  result = FitResult{};
  const int n = groups.group_count;
  result.unknowns = n;
  bool groups_valid = n >= 1 && n <= kMaxGroups && fixed.joint_compliance_rad_per_nm.allFinite() &&
                      fixed.link_scale.allFinite();
  for (int j = 0; j < kJoints; ++j) {
    const std::uint8_t joint_group = groups.group_of_joint[at(j)];
    const std::uint8_t link_group = groups.group_of_link[at(j)];
    groups_valid = groups_valid && (joint_group == kFixed || joint_group < n) &&
                   (link_group == kFixed || link_group < n);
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

  const ScaledProblem problem(records, groups, fixed);
  // A group whose column is zero in every measured row changes nothing that was measured.
  {
    unsigned unloaded = 0;
    const double largest = problem.column_norm_sq().maxCoeff();
    for (int k = 0; k < n; ++k) {
      if (!(problem.column_norm_sq()(k) > 1e-24 * largest)) unloaded |= 1u << k;
    }
    result.unobservable_joint_mask = joints_of_groups(groups, unloaded);
    result.unobservable_link_mask = links_of_groups(groups, unloaded);
  }

  // Rank of the stacked linear sensitivity, columns normalised.
  Matrix linear_b;
  Vector linear_d;
  problem.linear(linear_b, linear_d);
  const RankReport linear_rank = rank_of(linear_b, options.rank_tolerance);
  result.independent_equations = std::min(linear_rank.rank, result.equations);
  result.condition_number = linear_rank.condition_number;

  auto needed_records = [&](int deficit) {
    return (deficit + fewest_equations_per_record - 1) / fewest_equations_per_record;
  };
  if (result.unobservable_joint_mask != 0 || result.unobservable_link_mask != 0) {
    return result.status = FitStatus::kJointUnobservable;
  }
  if (result.equations < n) {
    result.more_records_needed = needed_records(n - result.equations);
    return result.status = FitStatus::kTooFewEquations;
  }
  if (linear_rank.rank < n) {
    result.more_records_needed = needed_records(n - linear_rank.rank);
    result.undetermined_joint_mask = joints_of_groups(groups, linear_rank.undetermined_group_mask);
    result.undetermined_link_mask = links_of_groups(groups, linear_rank.undetermined_group_mask);
    return result.status = FitStatus::kRankDeficient;
  }
  if (!any_deflection) return result.status = FitStatus::kZeroDeflection;

  if (all_vectors) {
    result.method = FitMethod::kNonNegativeLeastSquares;
    const Vector u = solve_nonnegative(linear_b, linear_d);
    set_values(problem, groups, fixed, u, result);
    for (int k = 0; k < n; ++k) {
      if (u(k) == 0) {
        result.at_bound_joint_mask |= groups.joint_mask(k);
        result.at_bound_link_mask |= groups.link_mask(k);
      }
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
    const Vector6 unit_prediction = problem.record(r).rowwise().sum();
    const Record& record = records[r];
    if (record.measured.quantity == MeasuredQuantity::kMagnitude) {
      const double p = unit_prediction.head<3>().norm();
      // What the fixed part leaves to explain, to first order.
      numerator += p * (record.measured.magnitude_m - problem.offset(r).head<3>().norm());
      fallback_numerator += p * record.measured.magnitude_m;
      denominator += p * p;
    } else {
      const int rows = rows_of(record);
      numerator += unit_prediction.head(rows).dot(
          (record.measured.deflection - problem.offset(r)).head(rows));
      fallback_numerator +=
          unit_prediction.head(rows).norm() * record.measured.deflection.head(rows).norm();
      denominator += unit_prediction.head(rows).squaredNorm();
    }
  }
  const double common = numerator > 0 ? numerator / denominator : fallback_numerator / denominator;
  const Vector upper = Vector::Constant(n, common * kUpperBoundFactor);

  LmOutcome best;
  best.cost = std::numeric_limits<double>::infinity();
  for (int start = 0; start < 1 + 2 * n; ++start) {
    Vector u0 = Vector::Constant(n, common);
    if (start > 0) u0((start - 1) / 2) *= start % 2 == 1 ? 10.0 : 0.1;
    LmOutcome outcome = bounded_levenberg_marquardt(problem, u0, upper, options.max_evaluations);
    if (outcome.cost < best.cost) best = std::move(outcome);
  }
  const Vector& u = best.u;
  for (int k = 0; k < n; ++k) {
    if (u(k) <= 0 || u(k) >= upper(k)) {
      result.at_bound_joint_mask |= groups.joint_mask(k);
      result.at_bound_link_mask |= groups.link_mask(k);
    }
  }
  set_values(problem, groups, fixed, u, result);
  result.iterations = best.iterations;
  fill_residuals(records, result);
  set_standard_errors(problem, groups, u, result);
  Vector residual;
  Matrix jacobian;
  problem.residuals(u, residual, &jacobian);
  const RankReport at_solution = rank_of(jacobian, options.rank_tolerance);
  result.condition_number = at_solution.condition_number;
  result.independent_equations = at_solution.rank;
  if (at_solution.rank < n) {
    result.more_records_needed = needed_records(n - at_solution.rank);
    result.undetermined_joint_mask = joints_of_groups(groups, at_solution.undetermined_group_mask);
    result.undetermined_link_mask = links_of_groups(groups, at_solution.undetermined_group_mask);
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
  for (int j = 0; j < kJoints; ++j) count += (mask >> j) & 1;
  int written = 0;
  for (int j = 0; j < kJoints; ++j) {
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
      if (result.unobservable_joint_mask == 0) {
        put("underdetermined: the scale of link(s) ");
        used = append_joints(buffer, size, used, result.unobservable_link_mask);
        put(" changes no measured value in any record (a link with a = d = 0 and no compliance "
            "of its own has no pattern to scale, or no load bends it); leave it out of --links or "
            "give it a compliance in the robot file");
        break;
      }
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
      if (result.undetermined_link_mask != 0) {
        put(" and links ");
        used = append_joints(buffer, size, used, result.undetermined_link_mask);
      }
      put(" deflect the loaded point in ways these records cannot tell apart: add at least %d "
          "more record%s in other postures or load directions, or put those joints (links) in one "
          "group with --groups (--links)",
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
