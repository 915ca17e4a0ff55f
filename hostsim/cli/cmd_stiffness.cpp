// `stiffis stiffness --robot NAME|--robot-file FILE [...] < q.csv`: the stiffness kernel's
// deflection, stiffness indices and singularity report per posture, as CSV.
#include <iostream>
#include <string>
#include <vector>

#include <stiffis/stiffness/kernel.h>
#include "args.h"
#include "commands.h"
#include "csv.h"
#include "robot_input.h"

namespace stiffis::cli {

namespace {

constexpr const char* kEpilog =
    R"(Reads CSV on stdin with columns q1..q6 (radians, or degrees with --degrees), one posture per
row; other columns are passed through. Writes CSV on stdout: every input column as read, then
(numbers %.17g; the working load is --force at the end frame origin, base frame):
  dx_mm, dy_mm, dz_mm         translational deflection C w under the load, base frame, mm
  deflection_mm               its magnitude |dp|, mm
  working_stiffness_n_per_mm  |F| / |dp| (the study's Hooke's-law stiffness)
  force_stiffness_n_per_mm    directional stiffness along the force, 1 / (u^T C_t u), u = F/|F|
  normal_stiffness_n_per_mm   along --normal, 1 / (n^T C_t n)
  min_stiffness_n_per_mm      1 / largest eigenvalue of C_t (the softest direction)
  max_stiffness_n_per_mm      1 / smallest eigenvalue of C_t (capped at 1e12)
  condition_number            Frobenius condition number of C_t, (1/3)|C_t|_F |C_t^-1|_F
  manipulability_m3           Yoshikawa manipulability of the translational Jacobian
  elbow_sin, wrist_sin        |sin q3|, |sin q5| (UR arms; 1 otherwise)
  shoulder_radius_m           a2 cos q2 + a3 cos(q2+q3) + d5 sin(q2+q3+q4), signed (UR arms)
  det_j                       det J, m^3
  singular                    1 when near a singularity (|sin| < 0.05, |radius| < 10 mm, or
                              |det J| / reach^3 < 1e-4 for non-UR arms), else 0
  flags                       '|'-separated, empty when none: elbow, wrist, shoulder,
                              determinant (which singularity), translational-singular (C_t
                              numerically singular; capped values), no-force, cct (CCT
                              compliance used), cct-not-pd (K_theta - K_C not positive
                              definite under this load: conventional compliance used)
C = J K_theta^-1 J^T, or with --cct the conservative congruence compliance
J (K_theta - K_C)^-1 J^T for the working load (Chen & Kao 2000). Near a singularity every value
is still finite and flagged.
Each row is checked completely before it is written; a bad row stops the run with its line and
column (exit 1), the rows before it already written.
Exit status: 0 ok, 1 bad robot file or input row, 2 usage error.
Example:
  printf 'q1,q2,q3,q4,q5,q6\n-4.62,44.72,-2.26,40.28,60.17,12.15\n' |
    stiffis stiffness --robot ur5e --degrees)";

const char* const kComputedColumns[] = {"dx_mm",
                                        "dy_mm",
                                        "dz_mm",
                                        "deflection_mm",
                                        "working_stiffness_n_per_mm",
                                        "force_stiffness_n_per_mm",
                                        "normal_stiffness_n_per_mm",
                                        "min_stiffness_n_per_mm",
                                        "max_stiffness_n_per_mm",
                                        "condition_number",
                                        "manipulability_m3",
                                        "elbow_sin",
                                        "wrist_sin",
                                        "shoulder_radius_m",
                                        "det_j",
                                        "singular",
                                        "flags"};

std::string flags_text(const stiffness::Output& out) {
  std::string text;
  auto add = [&text](bool on, const char* word) {
    if (!on) return;
    if (!text.empty()) text += '|';
    text += word;
  };
  const std::uint8_t s = out.singularity.flags;
  add(s & kinematics::kSingularElbow, "elbow");
  add(s & kinematics::kSingularWrist, "wrist");
  add(s & kinematics::kSingularShoulder, "shoulder");
  add(s & kinematics::kSingularDeterminant, "determinant");
  add(out.flags & stiffness::kFlagTranslationalSingular, "translational-singular");
  add(out.flags & stiffness::kFlagNoWorkingForce, "no-force");
  add(out.flags & stiffness::kFlagCctApplied, "cct");
  add(out.flags & stiffness::kFlagCctNotPositiveDefinite, "cct-not-pd");
  return text;
}

}  // namespace

int run_stiffness(int argc, char** argv) {
  ArgParser parser("stiffis stiffness",
                   "--robot NAME|--robot-file FILE [--joint-stiffness k1,..,k6] "
                   "[--force fx,fy,fz] [--normal nx,ny,nz] [--cct] [--degrees] < q.csv",
                   "Cartesian compliance, deflection under the working load, stiffness indices "
                   "and singularity factors of every posture read from CSV on stdin.");
  add_robot_options(parser);
  parser.option("joint-stiffness", "k1,..,k6",
                "joint stiffness, Nm/rad (default: the robot's; ur5e: fitted to the study)");
  parser.option("force", "fx,fy,fz",
                "working force at the end frame, base frame, N "
                "(default 0,-50,0: the study's 50 N along -Y)");
  parser.option("normal", "nx,ny,nz", "surface normal for normal_stiffness (default 0,1,0)");
  parser.flag("cct", "use the conservative congruence (CCT) compliance for the working load");
  parser.epilog(kEpilog);
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    kinematics::RobotModel robot = load_robot(args);
    if (auto text = args.value("joint-stiffness")) {
      const std::vector<double> k = parse_number_list(*text, 6, "--joint-stiffness");
      for (std::size_t j = 0; j < 6; ++j) {
        if (!(k[j] > 0)) {
          throw UsageError("--joint-stiffness: joint " + std::to_string(j + 1) +
                           ": must be > 0 Nm/rad");
        }
        robot.joints[j].stiffness_nm_per_rad = k[j];
      }
    }
    stiffness::Settings settings;
    if (auto text = args.value("force")) {
      const std::vector<double> f = parse_number_list(*text, 3, "--force");
      settings.working_wrench << f[0], f[1], f[2], 0, 0, 0;
    }
    if (auto text = args.value("normal")) {
      const std::vector<double> n = parse_number_list(*text, 3, "--normal");
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) throw UsageError("--normal: must not be zero");
      settings.surface_normal = kinematics::Vector3(n[0], n[1], n[2]);
    }
    settings.complementary_stiffness = args.has("cct");
    stiffness::Model model;
    const stiffness::ModelStatus status = stiffness::prepare_model(robot, settings, model);
    if (status.robot.error != kinematics::ModelError::kNone) {
      throw std::runtime_error(
          std::string("robot model invalid: ") + to_string(status.robot.error) +
          (status.robot.joint ? " (joint " + std::to_string(status.robot.joint) + ")"
                              : std::string()));
    }
    if (!status.settings_valid) {
      throw UsageError(std::string("invalid --force/--normal: ") +
                       stiffness::to_string(status.settings_error));
    }

    CsvReader in(std::cin, "stdin");
    const JointColumns columns = find_joint_columns(in, args.has("degrees"));
    CsvWriter out(std::cout, true);
    for (const std::string& name : in.header()) out.field(name);
    for (const char* name : kComputedColumns) out.field(name);
    out.end_row();
    stiffness::Workspace ws;
    CsvRow row;
    while (in.next(row)) {
      const kinematics::JointVector q = read_joint_angles(in, row, columns, robot);
      stiffness::Output o;
      const stiffness::Status s = stiffness::compute(model, ws, q, o);
      if (s != stiffness::Status::kOk && s != stiffness::Status::kNearSingular) {
        throw CsvError(
            in.where(
                row,
                columns.column[ws.last_rejected_joint > 0 ? ws.last_rejected_joint - 1u : 0u]) +
            ": " + to_string(s));
      }
      for (const std::string& field : row.fields) out.field(field);
      for (int i = 0; i < 3; ++i) out.field(o.deflection(i) * 1e3);
      out.field(o.deflection_mm);
      out.field(o.working_stiffness_n_per_mm);
      out.field(o.force_direction_stiffness_n_per_mm);
      out.field(o.normal_stiffness_n_per_mm);
      out.field(o.min_stiffness_n_per_mm);
      out.field(o.max_stiffness_n_per_mm);
      out.field(o.condition_number);
      out.field(o.manipulability);
      out.field(o.singularity.elbow_sin);
      out.field(o.singularity.wrist_sin);
      out.field(o.singularity.shoulder_radius_m);
      out.field(o.singularity.determinant);
      out.field((o.flags & stiffness::kFlagNearSingular) ? "1" : "0");
      out.field(flags_text(o));
      out.end_row();
    }
    return 0;
  });
}

}  // namespace stiffis::cli
