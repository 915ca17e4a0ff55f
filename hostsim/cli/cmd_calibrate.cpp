// `stiffis calibrate FILE.csv [--groups G] [--links L] [--leave-one-out] [--robot NAME|
// --robot-file F] [--degrees]`: identify joint stiffness (Dumas et al. 2011) and link compliance
// (virtual-joint method) from measured deflections and print the fit report.
#include <stiffis/calibration/fit.h>
#include <stiffis/calibration/leave_one_out.h>
#include <stiffis/calibration/link_parameters.h>
#include <stiffis/kinematics/chain.h>
#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/text/robot_file_writer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "csv.h"
#include "hostio/read_file.h"
#include "robot_input.h"

namespace stiffis::cli {

namespace {

constexpr const char* kEpilog =
    R"(FILE is CSV (or '-' for stdin), one measurement record per row; a FILE may also be a
pipe such as <(...) (read to its end, at most 64 MiB); a directory or device is refused.
Columns (any order):
  id                         optional label used in the report
  q1..q6                     joint angles, radians (degrees with --degrees); or q1_deg..q6_deg
                             or q1_rad..q6_rad, whose names give the unit
  fx_n, fy_n, fz_n           applied force, N, base frame, at the measured point (flange origin,
                             or the robot file's TCP)
  mx_nm, my_nm, mz_nm        optional applied moment about that point, Nm (default 0)
  d_m | d_mm                 measured deflection magnitude |dp| (metres or millimetres)
  dx_m,dy_m,dz_m | dx_mm,..  measured deflection vector, base frame
  rx_rad,.. | rx_mrad,..     optional measured small rotation (needs the vector columns)
A row with a complete vector (dx, dy, dz non-empty) uses it (3 equations, or 6 with the
rotation); otherwise its magnitude (1 equation). Any other column is an error.

Model: dX = J K^-1 J^T w = A(q, w) x, x = (1/k_1..1/k_6), A's column i = J_i (J_i^T w). Only
vectors: non-negative linear least squares. Any magnitude: bounded Levenberg-Marquardt on
|A x| = |dp| (1 + 2 * unknowns starts). --groups makes joints share one value ("1-3,4-6": the
UR's two joint sizes; '+' joins, e.g. "1+2,3,4-6"; default: six unknowns; "none": every joint
kept at the robot's stiffness). --links adds link compliance (virtual-joint method) in the
same syntax, each link at most once ("2+3": links 2 and 3 share one value): a link with a
compliance in the robot file gets a fitted multiplier of it; any other link a beam along its
DH link, of the DH length, EI1 = EI2 = EI, GJ = 0.75 EI (thin tube, nu = 1/3), axially rigid,
whose EI (N m^2) is fitted. Links not listed keep the robot file's compliance (or none).
--leave-one-out refits without each record in turn and prints each one's prediction error
and whether the measured stiffness ranking of the records is reproduced.
An underdetermined problem is refused (exit 1) with what it needs: more records, a grouping, or
measurements that see a joint (translations at the flange never see joint 6).

The report lists per joint k (Nm/rad), 1/k and the relative standard error (from the residual
and the Jacobian at the solution: > 100 % means the data do not determine that value), per
record the measured and model |dp| (mm), residual and k = |F| / |dp| (N/mm), the rms residual,
the condition number of the column-scaled problem, and a line to paste:
  --joint-stiffness k1,k2,k3,k4,k5,k6   (%.17g)
With --links, per link its EI (or multiplier) and relative standard error, and the robot-file
lines ('link i beam ...', docs/kinematics-and-stiffness.md) that give the fitted compliance.
Exit status: 0 fitted, 1 bad file or refused fit, 2 usage error.
Example:
  stiffis calibrate rules/calibration/ur5e_study_fea.csv --groups 1-3,4-6
  stiffis calibrate rules/calibration/ur5e_study_fea.csv --groups 1-6 --links 2+3 \
      --leave-one-out)";

enum class Role { kId, kForce, kMoment, kMagnitude, kVector, kRotation };

struct ColumnSpec {
  const char* name;
  Role role;
  int component;  // 0..2
  double to_si;   // factor to m, rad, N, Nm
};

constexpr ColumnSpec kColumns[] = {
    {"id", Role::kId, 0, 1},
    {"fx_n", Role::kForce, 0, 1},
    {"fy_n", Role::kForce, 1, 1},
    {"fz_n", Role::kForce, 2, 1},
    {"mx_nm", Role::kMoment, 0, 1},
    {"my_nm", Role::kMoment, 1, 1},
    {"mz_nm", Role::kMoment, 2, 1},
    {"d_m", Role::kMagnitude, 0, 1},
    {"d_mm", Role::kMagnitude, 0, 1e-3},
    {"dx_m", Role::kVector, 0, 1},
    {"dy_m", Role::kVector, 1, 1},
    {"dz_m", Role::kVector, 2, 1},
    {"dx_mm", Role::kVector, 0, 1e-3},
    {"dy_mm", Role::kVector, 1, 1e-3},
    {"dz_mm", Role::kVector, 2, 1e-3},
    {"rx_rad", Role::kRotation, 0, 1},
    {"ry_rad", Role::kRotation, 1, 1},
    {"rz_rad", Role::kRotation, 2, 1},
    {"rx_mrad", Role::kRotation, 0, 1e-3},
    {"ry_mrad", Role::kRotation, 1, 1e-3},
    {"rz_mrad", Role::kRotation, 2, 1e-3},
};

// Column index and SI factor of one quantity component, when present.
struct Bound {
  std::optional<std::size_t> column;
  double to_si = 1;
};

struct Layout {
  JointColumns joints;
  std::optional<std::size_t> id;
  std::array<Bound, 3> force, moment, vector, rotation;
  Bound magnitude;
};

bool blank(const std::string& text) {
  return text.find_first_not_of(" \t") == std::string::npos;
}

Layout read_layout(const CsvReader& in, bool degrees) {
  Layout layout;
  layout.joints = find_joint_columns(in, degrees, true);
  const std::vector<std::size_t> joint_columns = joint_column_list(layout.joints);
  std::string accepted;
  for (const ColumnSpec& spec : kColumns) {
    if (!accepted.empty()) accepted += ", ";
    accepted += spec.name;
  }
  for (std::size_t c = 0; c < in.header().size(); ++c) {
    if (std::find(joint_columns.begin(), joint_columns.end(), c) != joint_columns.end()) continue;
    const std::string& name = in.header()[c];
    const ColumnSpec* found = nullptr;
    for (const ColumnSpec& spec : kColumns) {
      if (iequals(name, spec.name)) found = &spec;
    }
    if (found == nullptr) {
      throw CsvError(in.source() + ":1: column " + std::to_string(c + 1) + " '" + name +
                     "': unknown column (accepted: q1..q6 or q1_deg.., " + accepted + ")");
    }
    if (found->role == Role::kId) {
      layout.id = c;
      continue;
    }
    Bound* slot = &layout.magnitude;
    switch (found->role) {
      case Role::kId:
        break;
      case Role::kForce:
        slot = &layout.force[static_cast<std::size_t>(found->component)];
        break;
      case Role::kMoment:
        slot = &layout.moment[static_cast<std::size_t>(found->component)];
        break;
      case Role::kMagnitude:
        break;
      case Role::kVector:
        slot = &layout.vector[static_cast<std::size_t>(found->component)];
        break;
      case Role::kRotation:
        slot = &layout.rotation[static_cast<std::size_t>(found->component)];
        break;
    }
    if (slot->column) {
      throw CsvError(in.source() + ":1: column " + std::to_string(c + 1) + " '" + name +
                     "': the same quantity as column '" + in.header()[*slot->column] +
                     "' (give one unit only)");
    }
    slot->column = c;
    slot->to_si = found->to_si;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (!layout.force[i].column) {
      throw CsvError(in.source() + ":1: no column '" + std::string("xyz").substr(i, 1) +
                     "' force: fx_n, fy_n and fz_n are required");
    }
  }
  const int vector_count = (layout.vector[0].column ? 1 : 0) + (layout.vector[1].column ? 1 : 0) +
                           (layout.vector[2].column ? 1 : 0);
  const int rotation_count = (layout.rotation[0].column ? 1 : 0) +
                             (layout.rotation[1].column ? 1 : 0) +
                             (layout.rotation[2].column ? 1 : 0);
  if (vector_count != 0 && vector_count != 3) {
    throw CsvError(in.source() + ":1: a deflection vector needs all of dx, dy, dz");
  }
  if (rotation_count != 0 && (rotation_count != 3 || vector_count != 3)) {
    throw CsvError(in.source() + ":1: a measured rotation needs all of rx, ry, rz and dx, dy, dz");
  }
  if (vector_count == 0 && !layout.magnitude.column) {
    throw CsvError(in.source() +
                   ":1: no measurement columns: give d_m or d_mm, or dx/dy/dz (_m or _mm)");
  }
  return layout;
}

double field_si(const CsvReader& in, const CsvRow& row, const Bound& bound) {
  return in.number(row, *bound.column) * bound.to_si;
}

struct RecordInfo {
  std::string id;
  double force_n = 0;
  std::size_t line = 0;
  double measured_m = 0;  // |measured translation|
};

std::string joints_text(std::uint8_t mask) {
  std::string text;
  for (int j = 0; j < 6; ++j) {
    if (!(mask & (1u << j))) continue;
    if (!text.empty()) text += ',';
    text += std::to_string(j + 1);
  }
  return text;
}

const char* method_text(calibration::FitMethod method) {
  switch (method) {
    case calibration::FitMethod::kNone:
      return "none";
    case calibration::FitMethod::kNonNegativeLeastSquares:
      return "non-negative linear least squares (deflection vectors)";
    case calibration::FitMethod::kLevenbergMarquardt:
      return "bounded Levenberg-Marquardt (magnitudes)";
  }
  return "?";
}

std::string g17(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// The fitted k, and the robot's own (not 1 / (1 / k), which may differ in the last digit) for
// the fixed joints.
kinematics::JointVector reported_stiffness(const kinematics::RobotModel& robot,
                                           const calibration::JointGroups& groups,
                                           const calibration::FitResult& fit) {
  kinematics::JointVector k = fit.stiffness_nm_per_rad;
  for (std::size_t j = 0; j < 6; ++j) {
    if (groups.group_of_joint[j] == calibration::kFixed) {
      k(static_cast<Eigen::Index>(j)) = robot.joints[j].stiffness_nm_per_rad;
    }
  }
  return k;
}

std::string group_text(std::uint8_t group) {
  return group == calibration::kFixed ? std::string("fixed") : std::to_string(group + 1);
}

std::string error_text(std::uint8_t group, double relative) {
  char text[32];
  if (group == calibration::kFixed) {
    std::snprintf(text, sizeof text, "(not fitted)");
  } else if (std::isnan(relative)) {
    std::snprintf(text, sizeof text, "n/a");
  } else {
    std::snprintf(text, sizeof text, "%.3g %%", relative * 100);
  }
  return text;
}

// The links' part of the report: what was fitted, and the robot-file lines that hold it.
void print_links(const kinematics::RobotModel& robot, const calibration::JointGroups& groups,
                 const calibration::FitResult& fit) {
  bool any = robot.compliant_link_mask() != 0;
  for (std::size_t i = 0; i < 6; ++i) any = any || groups.group_of_link[i] != calibration::kFixed;
  if (!any) return;
  std::printf(
      "\nlink   group  scale                   meaning                        rel_std_error\n");
  kinematics::RobotModel fitted = robot;
  for (std::size_t i = 0; i < 6; ++i) {
    const std::uint8_t group = groups.group_of_link[i];
    const double scale = fit.link_scale(static_cast<Eigen::Index>(i));
    char meaning[64];
    if (calibration::uses_default_link_pattern(robot, i)) {
      if (scale > 0) {
        std::snprintf(meaning, sizeof meaning, "EI = %.6g N m^2", 1 / scale);
      } else {
        std::snprintf(meaning, sizeof meaning, "rigid");
      }
    } else {
      std::snprintf(meaning, sizeof meaning, "x the robot file's compliance");
    }
    std::printf(
        "%-6zu %-6s %-23.10g %-30s %s\n", i + 1, group_text(group).c_str(), scale, meaning,
        error_text(group, fit.link_relative_standard_error(static_cast<Eigen::Index>(i))).c_str());
    fitted.links[i] = calibration::scaled_link(robot, i, scale);
  }
  fitted.set_joint_stiffness(reported_stiffness(robot, groups, fit));
  // The fitted model as a robot file; only its link lines are printed, for pasting.
  std::string text(16384, '\0');
  const int length = kinematics::write_robot_file(fitted, text.data(), text.size());
  text.resize(static_cast<std::size_t>(std::max(0, std::min<int>(length, 16383))));
  std::printf("\nrobot file link lines (rigidities N, N m^2; length m):\n");
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("link ", 0) == 0) std::printf("%s\n", line.c_str());
  }
  if (kinematics::validate_robot_model(fitted).error != kinematics::ModelError::kNone) {
    std::printf("warning: the fitted links are outside the robot file's bounds: %s\n",
                kinematics::to_string(kinematics::validate_robot_model(fitted).error));
  }
}

// Ranks records by stiffness |F| / |dp|, stiffest first, as 0-based record indices.
std::vector<int> ranking(const std::vector<double>& stiffness) {
  std::vector<int> order(stiffness.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return stiffness[static_cast<std::size_t>(a)] > stiffness[static_cast<std::size_t>(b)];
  });
  return order;
}

// Pairs the measurement tells apart (more than kTie apart) that `model` orders the same way.
struct PairCount {
  int agree = 0;
  int distinguishable = 0;
};
constexpr double kTie = 1e-3;  // 0.1 %: the study's postures 4 and 5 differ by 0.003 %

PairCount pairs_in_order(const std::vector<double>& measured, const std::vector<double>& model) {
  PairCount count;
  for (std::size_t a = 0; a < measured.size(); ++a) {
    for (std::size_t b = a + 1; b < measured.size(); ++b) {
      const double apart = (measured[a] - measured[b]) / std::max(measured[a], measured[b]);
      if (std::abs(apart) <= kTie) continue;
      ++count.distinguishable;
      if ((apart > 0) == (model[a] > model[b])) ++count.agree;
    }
  }
  return count;
}

std::string ranking_text(const std::vector<int>& order, const std::vector<RecordInfo>& info) {
  std::string text;
  for (const int r : order) {
    if (!text.empty()) text += " > ";
    const std::string& id = info[static_cast<std::size_t>(r)].id;
    text += id.empty() ? std::to_string(r + 1) : id;
  }
  return text;
}

void print_leave_one_out(const calibration::RecordSet& records, const std::vector<RecordInfo>& info,
                         const calibration::FitResult& fit,
                         const calibration::LeaveOneOutResult& loo) {
  std::printf(
      "\nleave-one-out (each record predicted by the fit of the others, same groups):\n"
      "record  %-12s measured_mm   fit_mm        loo_mm        loo_error_mm  loo_error_%%  "
      "fold\n",
      "id");
  std::vector<double> measured_k, fit_k, loo_k;
  for (int r = 0; r < records.size(); ++r) {
    const auto at = static_cast<std::size_t>(r);
    const calibration::LeaveOneOutFold& fold = loo.folds[at];
    const double measured_mm = info[at].measured_m * 1e3;
    const double fit_mm = fit.predicted_magnitude_m[at] * 1e3;
    const bool ok = fold.status == calibration::FitStatus::kOk;
    const double loo_mm = fold.predicted_magnitude_m * 1e3;
    std::printf("%-7d %-12s %-13.6g %-13.6g ", r + 1, info[at].id.c_str(), measured_mm, fit_mm);
    if (ok) {
      std::printf("%-13.6g %-+13.5g %-+12.3g fitted\n", loo_mm, fold.error * 1e3,
                  measured_mm > 0 ? 100 * fold.error * 1e3 / measured_mm : 0.0);
    } else {
      std::printf("%-13s %-13s %-12s refused: %s\n", "-", "-", "-",
                  calibration::to_string(fold.status));
    }
    measured_k.push_back(measured_mm > 0 ? info[at].force_n / measured_mm : 0.0);
    fit_k.push_back(fit_mm > 0 ? info[at].force_n / fit_mm : 0.0);
    loo_k.push_back(ok && loo_mm > 0 ? info[at].force_n / loo_mm : 0.0);
  }
  std::printf("leave-one-out rms error: %.6g mm over %d fold%s", loo.rms_error * 1e3,
              records.size() - loo.refused_folds,
              records.size() - loo.refused_folds == 1 ? "" : "s");
  if (loo.refused_folds) std::printf(" (%d refused)", loo.refused_folds);
  std::printf("\n\nranking by stiffness |F|/|dp|, stiffest first (ties: within %.1f %%):\n",
              100 * kTie);
  std::printf("  measured:      %s\n", ranking_text(ranking(measured_k), info).c_str());
  const PairCount fit_pairs = pairs_in_order(measured_k, fit_k);
  const PairCount loo_pairs = pairs_in_order(measured_k, loo_k);
  std::printf("  fit:           %s  (%d of %d distinguishable pairs in the measured order)\n",
              ranking_text(ranking(fit_k), info).c_str(), fit_pairs.agree,
              fit_pairs.distinguishable);
  std::printf("  leave-one-out: %s  (%d of %d)\n", ranking_text(ranking(loo_k), info).c_str(),
              loo_pairs.agree, loo_pairs.distinguishable);
  std::printf(
      "measured ranking reproduced: fit %s, leave-one-out %s\n",
      fit_pairs.agree == fit_pairs.distinguishable ? "yes" : "no",
      loo_pairs.agree == loo_pairs.distinguishable && loo.refused_folds == 0 ? "yes" : "no");
}

void print_report(const std::string& source, const kinematics::RobotModel& robot,
                  const std::string& groups_text, const calibration::JointGroups& groups,
                  const calibration::RecordSet& records, const std::vector<RecordInfo>& info,
                  const calibration::FitResult& fit) {
  int magnitudes = 0;
  for (int r = 0; r < records.size(); ++r) {
    magnitudes += records[r].measured.quantity == calibration::MeasuredQuantity::kMagnitude;
  }
  std::printf("stiffis calibrate: %s, robot %s, groups %s\n", source.c_str(),
              std::string(robot.name_view()).c_str(), groups_text.c_str());
  std::printf("records: %d (%s, %s)\n", records.size(), count_of(magnitudes, "magnitude").c_str(),
              count_of(records.size() - magnitudes, "vector").c_str());
  std::printf("method: %s", method_text(fit.method));
  if (fit.method == calibration::FitMethod::kLevenbergMarquardt) {
    std::printf(", %d iterations", fit.iterations);
  }
  std::printf("\nunknowns %d, equations %d, independent %d, condition number %.4g\n\n",
              fit.unknowns, fit.equations, fit.independent_equations, fit.condition_number);
  std::printf("joint  group  k_nm_per_rad            compliance_rad_per_nm   rel_std_error\n");
  for (int j = 0; j < 6; ++j) {
    const std::uint8_t group = groups.group_of_joint[static_cast<std::size_t>(j)];
    std::printf("%-6d %-6s %-23.10g %-23.10g %s\n", j + 1, group_text(group).c_str(),
                reported_stiffness(robot, groups, fit)(j), fit.compliance_rad_per_nm(j),
                error_text(group, fit.relative_standard_error(j)).c_str());
  }
  print_links(robot, groups, fit);
  std::printf(
      "\nrecord  line  %-12s measured_mm   model_mm      residual_mm   residual_%%  "
      "k_measured_n_per_mm  k_model_n_per_mm\n",
      "id");
  for (int r = 0; r < records.size(); ++r) {
    const auto at = static_cast<std::size_t>(r);
    const RecordInfo& i = info[at];
    const double measured_mm = i.measured_m * 1e3;
    const double model_mm = fit.predicted_magnitude_m[at] * 1e3;
    const double residual_mm = fit.residual[at] * 1e3;
    std::printf("%-7d %-5zu %-12s %-13.6g %-13.6g %-+13.5g %-+11.3g %-20.6g %.6g\n", r + 1, i.line,
                i.id.c_str(), measured_mm, model_mm, residual_mm,
                measured_mm > 0 ? 100 * residual_mm / measured_mm : 0.0,
                measured_mm > 0 ? i.force_n / measured_mm : 0.0,
                model_mm > 0 ? i.force_n / model_mm : 0.0);
  }
  std::printf("\nrms residual: %.6g mm\n", fit.rms_residual * 1e3);
  if (fit.at_bound_link_mask) {
    std::printf("warning: links %s ended on a bound (0 = rigid, or 1e6 x the mean)\n",
                joints_text(fit.at_bound_link_mask).c_str());
  }
  std::uint8_t poor_links = 0;
  for (int i = 0; i < 6; ++i) {
    if (fit.link_relative_standard_error(i) > 1.0) {
      poor_links = static_cast<std::uint8_t>(poor_links | (1u << i));
    }
  }
  if (poor_links) {
    std::printf(
        "warning: links %s are not determined by these records (relative standard error > "
        "100 %%)\n",
        joints_text(poor_links).c_str());
  }
  if (fit.at_bound_joint_mask) {
    std::printf(
        "warning: joints %s ended on a bound (0 = rigid: the data want no compliance "
        "there; or 1e6 x the mean): the model does not explain these records well\n",
        joints_text(fit.at_bound_joint_mask).c_str());
  }
  std::uint8_t poor = 0;
  for (int j = 0; j < 6; ++j) {
    if (fit.relative_standard_error(j) > 1.0) poor = static_cast<std::uint8_t>(poor | (1u << j));
  }
  if (poor) {
    std::printf(
        "warning: joints %s are not determined by these records (relative standard "
        "error > 100 %%): treat their values as placeholders\n",
        joints_text(poor).c_str());
  }
  std::string line = "--joint-stiffness ";
  const kinematics::JointVector k = reported_stiffness(robot, groups, fit);
  for (int j = 0; j < 6; ++j) {
    if (j) line += ',';
    line += g17(k(j));
  }
  std::printf("\n%s\n", line.c_str());
}

}  // namespace

int run_calibrate(int argc, char** argv) {
  ArgParser parser("stiffis calibrate",
                   "FILE.csv [--groups G] [--links L] [--leave-one-out] [--robot NAME|--robot-file "
                   "FILE] [--degrees]",
                   "Identify joint stiffness (Nm/rad) and link compliance from measured "
                   "deflections under known loads (Dumas et al. 2011; links in the virtual-joint "
                   "method) and print the fit report.");
  parser.positional("FILE", "measurement records, CSV ('-' for stdin)");
  parser.option("groups", "G",
                "joints sharing one value, e.g. 1-3,4-6 (default: 1,2,3,4,5,6; none: all fixed)");
  parser.option("links", "L", "links to fit, sharing values as --groups, e.g. 2+3 (default: none)");
  parser.flag("leave-one-out", "also predict each record from a fit of the others");
  parser.option(
      "robot", "NAME",
      std::string("Universal Robots preset (default ur5e): ") + kinematics::ur_preset_names());
  parser.option("robot-file", "FILE",
                "robot file (any 6R arm in standard DH; see docs/kinematics-and-stiffness.md)");
  parser.flag("degrees", "q1..q6 columns are in degrees (q1_deg.. columns always are)");
  parser.epilog(kEpilog);
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    kinematics::RobotModel robot;
    if (args.has("robot") || args.has("robot-file")) {
      robot = load_robot(args);
    } else {
      robot = *kinematics::find_ur_preset("ur5e");
    }
    kinematics::Chain chain;
    if (kinematics::prepare_chain(robot, chain).error != kinematics::ModelError::kNone) {
      throw std::runtime_error("robot model invalid");
    }
    calibration::JointGroups groups = calibration::JointGroups::each_joint_alone();
    const std::string groups_text = args.value_or("groups", "1,2,3,4,5,6");
    if (args.has("groups")) {
      const calibration::GroupsParse parse = calibration::parse_joint_groups(groups_text, groups);
      if (parse.error != calibration::GroupsError::kNone) {
        std::string message = "--groups '" + groups_text + "': " + to_string(parse.error);
        if (parse.joint) message += " (joint " + std::to_string(parse.joint) + ")";
        message += " at character " + std::to_string(parse.position + 1);
        throw UsageError(message);
      }
    }
    std::string report_groups = groups_text;
    if (args.has("links")) {
      const std::string links_text = args.value_or("links", "");
      const calibration::GroupsParse parse = calibration::parse_link_groups(links_text, groups);
      if (parse.error != calibration::GroupsError::kNone) {
        std::string message = "--links '" + links_text + "': ";
        switch (parse.error) {
          case calibration::GroupsError::kBadJoint:
            message += "expected a link number 1..6";
            break;
          case calibration::GroupsError::kJointRepeated:
            message += "link " + std::to_string(parse.joint) + " listed twice";
            break;
          default:
            message += to_string(parse.error);
        }
        message += " at character " + std::to_string(parse.position + 1);
        throw UsageError(message);
      }
      report_groups += ", links " + links_text;
    }
    if (groups.group_count == 0) {
      throw UsageError("--groups none: nothing to fit; give --links, or joint groups");
    }

    const std::string path = args.positionals().at(0);
    std::istringstream file;
    if (path != "-") {
      std::string text;
      std::string reason;
      if (!hostio::read_file(path, hostio::kCsvFileLimit, text, reason)) {
        throw std::runtime_error(path + ": cannot read: " + reason);
      }
      file.str(std::move(text));
    }
    std::istream& stream = path == "-" ? std::cin : file;
    CsvReader in(stream, path == "-" ? "stdin" : path);
    const Layout layout = read_layout(in, args.has("degrees"));

    calibration::RecordSet records;
    std::vector<RecordInfo> info;
    CsvRow row;
    while (in.next(row)) {
      const kinematics::JointVector q = read_joint_angles(in, row, layout.joints, robot);
      calibration::Vector6 wrench = calibration::Vector6::Zero();
      for (std::size_t i = 0; i < 3; ++i) {
        wrench(static_cast<Eigen::Index>(i)) = field_si(in, row, layout.force[i]);
        if (layout.moment[i].column && !blank(row.fields[*layout.moment[i].column])) {
          wrench(static_cast<Eigen::Index>(i + 3)) = field_si(in, row, layout.moment[i]);
        }
      }
      calibration::Measurement m;
      bool have_vector = layout.vector[0].column.has_value();
      for (std::size_t i = 0; i < 3 && have_vector; ++i) {
        have_vector = !blank(row.fields[*layout.vector[i].column]);
      }
      RecordInfo record_info;
      record_info.line = row.line;
      record_info.force_n = wrench.head<3>().norm();
      if (layout.id) record_info.id = row.fields[*layout.id];
      if (have_vector) {
        m.quantity = calibration::MeasuredQuantity::kTranslation;
        for (std::size_t i = 0; i < 3; ++i) {
          m.deflection(static_cast<Eigen::Index>(i)) = field_si(in, row, layout.vector[i]);
        }
        bool have_rotation = layout.rotation[0].column.has_value();
        for (std::size_t i = 0; i < 3 && have_rotation; ++i) {
          have_rotation = !blank(row.fields[*layout.rotation[i].column]);
        }
        if (have_rotation) {
          m.quantity = calibration::MeasuredQuantity::kTwist;
          for (std::size_t i = 0; i < 3; ++i) {
            m.deflection(static_cast<Eigen::Index>(i + 3)) = field_si(in, row, layout.rotation[i]);
          }
        }
        record_info.measured_m = m.deflection.head<3>().norm();
        if (layout.magnitude.column && !blank(row.fields[*layout.magnitude.column])) {
          const double stated_m = field_si(in, row, layout.magnitude);
          const double apart =
              calibration::magnitude_disagreement(stated_m, m.deflection.head<3>());
          if (apart > calibration::kMagnitudeTolerance) {
            std::fprintf(stderr,
                         "%s: warning: %.6g mm, but |(dx, dy, dz)| is %.6g mm (%.0f %% apart, "
                         "tolerance %.0f %%); the vector is used\n",
                         in.where(row, *layout.magnitude.column).c_str(), stated_m * 1e3,
                         record_info.measured_m * 1e3, 100 * apart,
                         100 * calibration::kMagnitudeTolerance);
          }
        }
      } else if (layout.magnitude.column && !blank(row.fields[*layout.magnitude.column])) {
        m.magnitude_m = field_si(in, row, layout.magnitude);
        if (m.magnitude_m < 0) {
          throw CsvError(in.where(row, *layout.magnitude.column) +
                         ": a deflection magnitude cannot be negative");
        }
        record_info.measured_m = m.magnitude_m;
      } else {
        throw CsvError(in.source() + ":" + std::to_string(row.line) +
                       ": no measurement in this row (dx, dy, dz or d empty)");
      }
      const calibration::AddStatus added = records.add(chain, q, wrench, m);
      if (added != calibration::AddStatus::kOk) {
        throw CsvError(in.source() + ":" + std::to_string(row.line) + ": " +
                       calibration::to_string(added));
      }
      info.push_back(record_info);
    }

    calibration::FitResult fit;
    const calibration::FixedValues fixed = calibration::fixed_values_of(robot);
    const calibration::FitStatus status =
        calibration::fit_stiffness(records, groups, fixed, calibration::FitOptions{}, fit);
    char message[1024];
    (void)calibration::describe_fit(fit, message, sizeof message);
    if (status != calibration::FitStatus::kOk && status != calibration::FitStatus::kNotConverged) {
      std::fprintf(stderr, "stiffis calibrate: %s: %s\n", in.source().c_str(), message);
      return 1;
    }
    print_report(in.source(), robot, report_groups, groups, records, info, fit);
    if (args.has("leave-one-out")) {
      calibration::LeaveOneOutResult loo;
      calibration::leave_one_out(records, groups, fixed, calibration::FitOptions{}, loo);
      print_leave_one_out(records, info, fit, loo);
    }
    if (status == calibration::FitStatus::kNotConverged) {
      std::fflush(stdout);
      std::fprintf(stderr, "stiffis calibrate: %s\n", message);
      return 1;
    }
    return 0;
  });
}

}  // namespace stiffis::cli
