// `stiffis plan`: the stiffness-optimal postures along a tool path (lib/planner's dynamic
// programme over IK branch and tool-axis rotation), as a joint trajectory hostsim can play.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/planner/path_plan.h>
#include "args.h"
#include "commands.h"
#include "csv.h"
#include "hostio/read_file.h"
#include "hostio/replace_file.h"
#include "plot/plan_plot.h"
#include "plot/raster_canvas.h"
#include "plot/svg_canvas.h"
#include "robot_input.h"
#include "rule_stability.h"
#include "sim/trajectory.h"
#include "tool_path.h"

namespace stiffis::cli {

namespace {

using kinematics::JointVector;
using kinematics::Scalar;
using kinematics::Vector3;

constexpr double kDegToRad = std::numbers::pi / 180.0;

constexpr const char* kEpilog =
    R"(The path: --path FILE, a CSV of end-frame poses (TCP; the flange without a tool), one per
row, columns x_mm,y_mm,z_mm (base frame, mm) and the orientation either as qw,qx,qy,qz (unit
quaternion, w first) or as roll_deg,pitch_deg,yaw_deg (R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes
x, y, z as in ROS/URDF); or --raster polish, hostsim's polishing raster (+-100 mm along x, +-50 mm
along y, on the plane 150 mm nearer the base than the start posture's end frame, its orientation
kept), --points points over --seconds (default 400 over 16 s, one whole sweep).
The tool axis is the end frame's z. At every point the planner tries each IK branch (8) and each
rotation about the tool axis of --tool-axis-free MIN:MAX:STEP (deg; a span of 360 deg or more
drops the repeated end: -180:180:5 is 72 rotations), keeps those within the joint limits and
--singularity-margin, and chooses by dynamic programming, exactly over that grid, one branch for
the whole path and a rotation per point so that the weakest point (--aggregate min: max-min, then
the greatest mean) or the mean (--aggregate mean) is best, with no joint moving more than
--max-joint-step-deg between consecutive points.
Objectives: working = |F| / |dp| under the point's force, normal = 1 / (n^T C_t n) along the tool
axis, min = the softest translational direction, stability = the --rules file's 'stability'
output (its inputs stiffness, deformation and damping get the working stiffness, |dp| in mm and
--damping). Units N/mm, or the rule file's.
The force on the tool (--force): fx,fy,fz (N, base frame, every point), feed:N (N newtons against
the direction of motion) or normal:N (N newtons along -z of the tool: the part pushing back).
The baseline: at the first point the IK solution nearest --start (default: the study's posture 3,
hostsim's polishing start) with the tool-axis rotation 0, then that branch at rotation 0 along the
path (no margin, no step bound: what a plan that ignores stiffness does).
--place X_MM,Y_MM also tries the part moved on a grid over [-X, X] x [-Y, Y] (steps of
--place-step mm) and keeps the best placement (the baseline stays at the part's own place).
Outputs:
  --out FILE      the trajectory: q1..q6 in degrees, one row per point, the CSV hostsim plays
                  (stiffis-hostsim --trajectory csv:FILE)
  --report FILE   per point: point, x_mm, y_mm, z_mm, branch, tool_axis_deg, objective,
                  baseline_objective (empty where the baseline has no solution), gain_percent
  --plot FILE     .svg or .png: plan and baseline objective along the path
  stdout          one summary line: the min and mean objective of plan and baseline and the gains
  stderr          a progress bar while evaluating, when stderr is a terminal
Exit status: 0 ok, 1 bad input or no feasible plan (the message says where), 2 usage error.
Example:
  stiffis plan --robot ur5e --tool 0,100,150 --raster polish --out plan.csv --plot plan.png)";

struct ToolAxisGrid {
  std::vector<Scalar> rotation_rad;
};

ToolAxisGrid parse_tool_axis(const std::string& text) {
  const std::string what = "--tool-axis-free";
  const std::size_t a = text.find(':');
  const std::size_t b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    throw UsageError(what + ": expected MIN:MAX:STEP in degrees, got '" + text + "'");
  }
  const double lo = parse_double_arg(text.substr(0, a), what + " MIN");
  const double hi = parse_double_arg(text.substr(a + 1, b - a - 1), what + " MAX");
  const double step = parse_double_arg(text.substr(b + 1), what + " STEP");
  if (hi < lo) throw UsageError(what + ": MAX " + text.substr(a + 1, b - a - 1) + " below MIN");
  if (!(step > 0)) throw UsageError(what + ": STEP must be > 0 deg");
  const double span = hi - lo;
  const bool full_turn = span >= 360.0 - 1e-9;
  const double count_real = std::floor(span / step + 1e-9) + 1;
  if (count_real > 10 * planner::kMaxPathSamples) {
    throw UsageError(what + ": more than " + std::to_string(planner::kMaxPathSamples) +
                     " rotations");
  }
  ToolAxisGrid grid;
  for (long k = 0; k < static_cast<long>(count_real); ++k) {
    const double deg = lo + static_cast<double>(k) * step;
    if (full_turn && deg >= lo + 360.0 - 1e-9) break;
    grid.rotation_rad.push_back(deg * kDegToRad);
  }
  if (grid.rotation_rad.size() > planner::kMaxPathSamples) {
    throw UsageError(what + ": " + std::to_string(grid.rotation_rad.size()) +
                     " rotations, at most " + std::to_string(planner::kMaxPathSamples));
  }
  return grid;
}

enum class ForceMode { kConstant, kFeed, kNormal };
struct ForceSpec {
  ForceMode mode = ForceMode::kConstant;
  Vector3 force_n = Vector3(0, -50, 0);  // the study's load
  double magnitude_n = 50;
};

ForceSpec parse_force(const std::string& text) {
  ForceSpec spec;
  for (const auto& [prefix, mode] :
       {std::pair{"feed:", ForceMode::kFeed}, std::pair{"normal:", ForceMode::kNormal}}) {
    const std::string p = prefix;
    if (text.rfind(p, 0) == 0) {
      spec.mode = mode;
      spec.magnitude_n = parse_double_arg(text.substr(p.size()), "--force " + p + "N");
      if (!(spec.magnitude_n >= 0)) throw UsageError("--force " + p + "N: N must be >= 0");
      return spec;
    }
  }
  const std::vector<double> f =
      parse_number_list(text, 3, "--force (fx,fy,fz, feed:N or normal:N)");
  spec.force_n = Vector3(f[0], f[1], f[2]);
  return spec;
}

planner::Objective parse_objective(const std::string& text) {
  if (text == "working") return planner::Objective::kWorkingStiffness;
  if (text == "normal") return planner::Objective::kNormalStiffness;
  if (text == "min") return planner::Objective::kMinTranslationalStiffness;
  if (text == "stability") return planner::Objective::kStability;
  throw UsageError("--objective: unknown '" + text + "' (working, normal, min, stability)");
}

kinematics::Pose parse_tool(const std::string& text) {
  std::vector<double> v;
  std::size_t commas = 0;
  for (char c : text) commas += c == ',' ? 1 : 0;
  if (commas == 2) {
    v = parse_number_list(text, 3, "--tool (x,y,z mm[,roll,pitch,yaw deg])");
    v.resize(6, 0.0);
  } else {
    v = parse_number_list(text, 6, "--tool (x,y,z mm[,roll,pitch,yaw deg])");
  }
  kinematics::Pose tool;
  tool.translation_m = Vector3(v[0], v[1], v[2]) * 1e-3;
  tool.rotation = rotation_from_rpy_deg(v[3], v[4], v[5]);
  return tool;
}

// Where the points came from, for messages: "plan.csv:5" (CSV rows start on line 2) or
// "point 4".
struct PointNames {
  bool from_csv = false;
  std::string source;
  [[nodiscard]] std::string name(std::size_t point) const {
    return from_csv
               ? source + ":" + std::to_string(point + 2) + " (point " + std::to_string(point) + ")"
               : "point " + std::to_string(point);
  }
};

// One kernel model per point: the force (and for kNormalStiffness the surface normal, the tool
// axis) changes along the path.
std::vector<stiffness::Model> point_models(const kinematics::RobotModel& robot,
                                           const ToolPath& path, const ForceSpec& force,
                                           const PointNames& names) {
  const std::vector<Vector3> feed = feed_directions(path);
  std::vector<stiffness::Model> models(path.pose.size());
  for (std::size_t i = 0; i < path.pose.size(); ++i) {
    stiffness::Settings settings;
    const Vector3 tool_axis = path.pose[i].rotation.col(2);
    Vector3 f = force.force_n;
    if (force.mode == ForceMode::kFeed) f = -force.magnitude_n * feed[i];
    if (force.mode == ForceMode::kNormal) f = -force.magnitude_n * tool_axis;
    settings.working_wrench << f, Vector3::Zero();
    settings.surface_normal = tool_axis;
    const stiffness::ModelStatus status = stiffness::prepare_model(robot, settings, models[i]);
    if (status.robot.error != kinematics::ModelError::kNone) {
      throw std::runtime_error(std::string("robot model invalid: ") +
                               to_string(status.robot.error));
    }
    if (!status.settings_valid) {
      throw std::runtime_error(names.name(i) + ": force refused by the kernel: " +
                               stiffness::to_string(status.settings_error));
    }
  }
  return models;
}

// Draws "[#####.....]  42 %" on stderr while the workers run, only on a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::size_t total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}
  void show(std::size_t done) {
    if (!enabled_ || total_ == 0) return;
    const int percent = static_cast<int>(100 * done / total_);
    if (percent == last_) return;
    last_ = percent;
    char bar[41];
    for (int k = 0; k < 40; ++k) bar[k] = k < percent * 40 / 100 ? '#' : '.';
    bar[40] = '\0';
    std::fprintf(stderr, "\rstiffis plan: [%s] %3d %%", bar, percent);
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && last_ >= 0) std::fprintf(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool enabled_;
  int last_ = -1;
};

struct Evaluation {
  std::vector<planner::PathCandidate> cells;  // points x 8 x samples
  std::size_t samples = 0;
};

// Every point's candidates, the rotations split between `threads` workers (each follows its own
// cells along the path, so the result does not depend on the thread count).
Evaluation evaluate_path(const std::vector<stiffness::Model>& models, const ToolPath& path,
                         const std::vector<Scalar>& rotations,
                         const planner::PathPointSettings& settings, const BoundRules* rules,
                         const JointVector& start, unsigned threads, ProgressBar* progress) {
  const std::size_t points = path.pose.size();
  const std::size_t samples = rotations.size();
  Evaluation result{std::vector<planner::PathCandidate>(points * planner::kPathBranches * samples),
                    samples};
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(samples)));
  std::atomic<std::size_t> done{0};
  std::vector<std::string> errors(threads);
  const auto work = [&](unsigned t) {
    const std::size_t first = samples * t / threads;
    const std::size_t count = samples * (t + 1) / threads - first;
    const std::span<const Scalar> mine(rotations.data() + first, count);
    std::vector<planner::PathCandidate> previous(planner::kPathBranches * count);
    std::vector<planner::PathCandidate> current(previous.size());
    std::unique_ptr<RuleStability> stability;
    planner::StabilityEvaluator evaluator;
    planner::PathPointSettings mine_settings = settings;
    if (rules != nullptr) {
      stability = std::make_unique<RuleStability>(*rules);
      evaluator = stability->evaluator();
      mine_settings.evaluator = &evaluator;
    }
    stiffness::Workspace ws;
    for (std::size_t i = 0; i < points; ++i) {
      const planner::PathStatus status = planner::evaluate_path_point(
          models[i], ws, path.pose[i], mine, mine_settings,
          i == 0 ? std::span<const planner::PathCandidate>() : previous, start, current);
      if (status != planner::PathStatus::kOk) {
        errors[t] = planner::to_string(status);
        return;
      }
      for (std::size_t b = 0; b < planner::kPathBranches; ++b) {
        for (std::size_t s = 0; s < count; ++s) {
          result.cells[planner::candidate_index(i, b, first + s, samples)] =
              current[planner::candidate_index(0, b, s, count)];
        }
      }
      std::swap(previous, current);
      done.fetch_add(1, std::memory_order_relaxed);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
  if (progress != nullptr) {
    std::atomic<bool> finished{false};
    std::thread watcher([&] {
      while (!finished.load()) {
        progress->show(done.load() / threads);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
    work(0);
    for (auto& th : pool) th.join();
    finished = true;
    watcher.join();
  } else {
    work(0);
    for (auto& th : pool) th.join();
  }
  if (progress != nullptr) {
    progress->show(points);
    progress->finish();
  }
  for (const std::string& e : errors) {
    if (!e.empty()) throw std::runtime_error(e);
  }
  return result;
}

struct PlanOutcome {
  planner::PathPlanResult result;
  std::vector<std::uint16_t> sample_of_point;
  Evaluation evaluation;
  Vector3 placement_m = Vector3::Zero();
};

// Why no plan exists: the first point with no feasible cell, else the step bound.
std::string no_plan_reason(const Evaluation& e, std::size_t points, const PointNames& names,
                           double step_deg) {
  for (std::size_t i = 0; i < points; ++i) {
    bool any = false;
    for (std::size_t c = 0; c < planner::kPathBranches * e.samples && !any; ++c) {
      any = e.cells[i * planner::kPathBranches * e.samples + c].feasible;
    }
    if (!any) {
      return names.name(i) +
             ": no branch and tool-axis rotation reaches it within the joint limits and "
             "--singularity-margin";
    }
  }
  char text[160];
  std::snprintf(text, sizeof text,
                "every branch breaks the joint-step bound somewhere (--max-joint-step-deg %g): "
                "allow a larger step, a finer --tool-axis-free grid or more --points",
                step_deg);
  return text;
}

bool better(const planner::PathPlanResult& a, const planner::PathPlanResult& b,
            planner::Aggregate aggregate) {
  if (aggregate == planner::Aggregate::kMean) return a.objective_mean > b.objective_mean;
  return a.objective_min > b.objective_min ||
         (a.objective_min == b.objective_min && a.objective_mean > b.objective_mean);
}

std::string write_csv_text(const std::function<void(CsvWriter&)>& body) {
  std::ostringstream text;
  {
    CsvWriter w(text);
    body(w);
  }
  return text.str();
}

void write_file(const std::string& path, const std::string& contents) {
  std::string reason;
  if (!hostio::replace_file(path, contents, reason)) {
    throw std::runtime_error(path + ": cannot write: " + reason);
  }
}

std::string percent_text(double plan, double baseline) {
  if (!std::isfinite(baseline) || baseline == 0) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f %%", 100.0 * (plan - baseline) / std::abs(baseline));
  return text;
}

int run(const ParsedArgs& args) {
  // --- the arm, its tool, the start posture
  kinematics::RobotModel robot = load_robot(args);
  if (auto text = args.value("tool")) {
    robot.has_tool = true;
    robot.tool = parse_tool(*text);
  }
  JointVector start;
  if (auto text = args.value("start")) {
    const std::vector<double> q = parse_number_list(*text, 6, "--start");
    for (Eigen::Index j = 0; j < 6; ++j) {
      start(j) = q[static_cast<std::size_t>(j)] * (args.has("degrees") ? kDegToRad : 1.0);
    }
  } else {
    const auto& posture3 = hostsim::study_postures()[2];
    for (Eigen::Index j = 0; j < 6; ++j) {
      start(j) = posture3.q_deg[static_cast<std::size_t>(j)] * kDegToRad;
    }
  }
  kinematics::Chain chain;
  if (const kinematics::ModelCheck check = kinematics::prepare_chain(robot, chain);
      check.error != kinematics::ModelError::kNone) {
    throw std::runtime_error(std::string("robot model invalid: ") + to_string(check.error));
  }
  if (!chain.ur_structure) {
    throw std::runtime_error(
        "the robot is not of the UR structure (parallel axes 2, 3, 4 and an "
        "offset wrist): the planner's closed-form IK does not apply");
  }

  // --- the path
  const bool raster = args.has("raster");
  if (raster == args.has("path"))
    throw UsageError("give exactly one of --path FILE or --raster polish");
  ToolPath path;
  PointNames names;
  if (raster) {
    if (args.value_or("raster", "") != "polish") {
      throw UsageError("--raster: unknown '" + args.value_or("raster", "") + "' (polish)");
    }
    const auto points = static_cast<std::size_t>(
        parse_integer_arg(args.value_or("points", "400"), "--points", 1, 1000000));
    const double seconds = parse_double_arg(args.value_or("seconds", "16"), "--seconds");
    if (!(seconds > 0)) throw UsageError("--seconds: must be > 0");
    path = polish_raster(kinematics::forward_kinematics(chain, start), points, seconds);
  } else {
    if (args.has("points") || args.has("seconds")) {
      throw UsageError("--points and --seconds belong to --raster");
    }
    const std::string file = *args.value("path");
    std::string text;
    std::string reason;
    if (!hostio::read_file(file, hostio::kCsvFileLimit, text, reason)) {
      throw std::runtime_error(file + ": cannot read: " + reason);
    }
    std::istringstream in(std::move(text));
    path = read_tool_path_csv(in, file);
    names = {true, file};
  }
  const std::size_t points = path.pose.size();

  // --- what is optimised, and the constraints
  const ToolAxisGrid grid = parse_tool_axis(args.value_or("tool-axis-free", "-180:180:5"));
  const ForceSpec force = parse_force(args.value_or("force", "0,-50,0"));
  planner::PathPointSettings point_settings;
  point_settings.objective = parse_objective(args.value_or("objective", "working"));
  std::optional<BoundRules> rules;
  if (point_settings.objective == planner::Objective::kStability) {
    if (!args.has("rules")) throw UsageError("--objective stability needs --rules FILE");
    const double damping = parse_double_arg(args.value_or("damping", "0.05"), "--damping");
    if (!(damping >= 0)) throw UsageError("--damping: must be >= 0");
    rules = bind_rule_file(*args.value("rules"), damping);
  } else if (args.has("rules") || args.has("damping")) {
    throw UsageError("--rules and --damping belong to --objective stability");
  }
  {
    const std::vector<double> margin = [&] {
      const std::string text = args.value_or("singularity-margin", "0.05,10");
      return text.find(',') == std::string::npos
                 ? std::vector<double>{parse_double_arg(text, "--singularity-margin"), 10.0}
                 : parse_number_list(text, 2, "--singularity-margin (SIN[,RADIUS_MM])");
    }();
    if (!(margin[0] >= 0 && margin[0] < 1) || !(margin[1] >= 0)) {
      throw UsageError("--singularity-margin: SIN in [0, 1) and RADIUS_MM >= 0");
    }
    point_settings.margin.elbow_sin = margin[0];
    point_settings.margin.wrist_sin = margin[0];
    point_settings.margin.shoulder_radius_m = margin[1] * 1e-3;
  }
  planner::PathPlanSettings plan_settings;
  const std::string aggregate = args.value_or("aggregate", "min");
  if (aggregate == "min") {
    plan_settings.aggregate = planner::Aggregate::kWeakestPoint;
  } else if (aggregate == "mean") {
    plan_settings.aggregate = planner::Aggregate::kMean;
  } else {
    throw UsageError("--aggregate: unknown '" + aggregate + "' (min, mean)");
  }
  const double step_deg =
      parse_double_arg(args.value_or("max-joint-step-deg", "5"), "--max-joint-step-deg");
  if (!(step_deg > 0)) throw UsageError("--max-joint-step-deg: must be > 0");
  plan_settings.max_joint_step_rad = step_deg * kDegToRad;
  std::vector<Vector3> placements{Vector3::Zero()};
  if (auto text = args.value("place")) {
    const std::vector<double> half = parse_number_list(*text, 2, "--place (X_MM,Y_MM)");
    const double step = parse_double_arg(args.value_or("place-step", "50"), "--place-step");
    if (!(half[0] >= 0 && half[1] >= 0)) throw UsageError("--place: X_MM and Y_MM must be >= 0");
    if (!(step > 0)) throw UsageError("--place-step: must be > 0");
    placements.clear();
    for (double x = -half[0]; x <= half[0] + 1e-9; x += step) {
      for (double y = -half[1]; y <= half[1] + 1e-9; y += step) {
        placements.push_back(Vector3(x, y, 0) * 1e-3);
      }
    }
  }
  const unsigned threads = static_cast<unsigned>(parse_integer_arg(
      args.value_or("threads", std::to_string(std::max(
                                   1u, std::min(2u, std::thread::hardware_concurrency())))),
      "--threads", 1, 64));
  const std::string out_path = args.value_or("out", "");
  if (out_path.empty()) throw UsageError("--out FILE (the trajectory CSV) is required");
  const std::string plot_path = args.value_or("plot", "");
  if (!plot_path.empty() && !iends_with(plot_path, ".svg") && !iends_with(plot_path, ".png")) {
    throw UsageError("--plot " + plot_path + ": expected a .svg or .png file");
  }

  // --- plan every placement, keep the best
  double evaluation_seconds = 0;  // IK and kernel calls
  double dp_seconds = 0;          // the programme itself
  ProgressBar progress(points * placements.size());
  std::optional<PlanOutcome> best;
  std::string last_failure;
  std::size_t placement_index = 0;
  for (const Vector3& offset : placements) {
    const ToolPath placed = shifted(path, offset);
    const std::vector<stiffness::Model> models = point_models(robot, placed, force, names);
    PlanOutcome outcome;
    outcome.placement_m = offset;
    ProgressBar* bar = placements.size() == 1 ? &progress : nullptr;
    const auto evaluation_started = std::chrono::steady_clock::now();
    outcome.evaluation = evaluate_path(models, placed, grid.rotation_rad, point_settings,
                                       rules ? &*rules : nullptr, start, threads, bar);
    const auto dp_started = std::chrono::steady_clock::now();
    evaluation_seconds += std::chrono::duration<double>(dp_started - evaluation_started).count();
    progress.show(++placement_index * points);
    std::vector<std::uint16_t> predecessor(
        planner::path_predecessor_cells(points, grid.rotation_rad.size()));
    std::vector<Scalar> values(planner::path_value_cells(grid.rotation_rad.size()));
    outcome.sample_of_point.assign(points, 0);
    const planner::PathStatus status = planner::plan_path(
        outcome.evaluation.cells, points, static_cast<std::uint16_t>(grid.rotation_rad.size()),
        plan_settings, predecessor, values, outcome.sample_of_point, outcome.result);
    dp_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - dp_started).count();
    if (status != planner::PathStatus::kOk) {
      last_failure = status == planner::PathStatus::kNoFeasiblePath
                         ? no_plan_reason(outcome.evaluation, points, names, step_deg)
                         : planner::to_string(status);
      continue;
    }
    if (!best || better(outcome.result, best->result, plan_settings.aggregate))
      best = std::move(outcome);
  }
  if (placements.size() > 1) progress.finish();
  if (!best) {
    throw std::runtime_error("no feasible plan: " + last_failure);
  }

  // --- the baseline: rotation 0, the branch nearest the start posture, at the part's place
  std::vector<double> baseline(points, std::numeric_limits<double>::quiet_NaN());
  std::size_t baseline_missing = points;
  std::uint8_t baseline_branch = 0;
  {
    const std::vector<stiffness::Model> models = point_models(robot, path, force, names);
    planner::PathPointSettings baseline_settings = point_settings;
    baseline_settings.margin = kinematics::SingularityThresholds{0, 0, 0, 0};
    const Evaluation e = evaluate_path(models, path, {0.0}, baseline_settings,
                                       rules ? &*rules : nullptr, start, 1, nullptr);
    std::uint8_t& branch = baseline_branch;
    if (planner::nearest_branch(std::span(e.cells).first(planner::kPathBranches), start, branch)) {
      baseline_missing = 0;
      for (std::size_t i = 0; i < points; ++i) {
        const planner::PathCandidate& c = e.cells[planner::candidate_index(i, branch, 0, 1)];
        if (c.feasible) {
          baseline[i] = c.objective;
        } else {
          ++baseline_missing;
        }
      }
    }
  }

  // --- outputs
  std::size_t feasible_candidates = 0;
  for (const planner::PathCandidate& c : best->evaluation.cells) feasible_candidates += c.feasible;
  const std::size_t used_threads = std::min<std::size_t>(threads, grid.rotation_rad.size());
  const std::size_t samples = best->evaluation.samples;
  std::vector<double> plan(points);
  std::vector<const planner::PathCandidate*> chosen(points);
  for (std::size_t i = 0; i < points; ++i) {
    chosen[i] = &best->evaluation.cells[planner::candidate_index(
        i, best->result.branch, best->sample_of_point[i], samples)];
    plan[i] = chosen[i]->objective;
  }
  write_file(out_path, write_csv_text([&](CsvWriter& w) {
               w.row({"q1", "q2", "q3", "q4", "q5", "q6"});
               for (std::size_t i = 0; i < points; ++i) {
                 for (Eigen::Index j = 0; j < 6; ++j) w.field(chosen[i]->q_rad(j) / kDegToRad);
                 w.end_row();
               }
             }));
  if (auto report = args.value("report")) {
    write_file(*report, write_csv_text([&](CsvWriter& w) {
      w.row({"point", "x_mm", "y_mm", "z_mm", "branch", "tool_axis_deg", "objective",
             "baseline_objective", "gain_percent"});
      for (std::size_t i = 0; i < points; ++i) {
        w.field(static_cast<double>(i));
        for (int k = 0; k < 3; ++k) {
          w.field((path.pose[i].translation_m(k) + best->placement_m(k)) * 1e3);
        }
        w.field(static_cast<double>(best->result.branch));
        w.field(grid.rotation_rad[best->sample_of_point[i]] / kDegToRad);
        w.field(plan[i]);
        if (std::isfinite(baseline[i])) {
          w.field(baseline[i]);
          w.field(100.0 * (plan[i] - baseline[i]) / std::abs(baseline[i]));
        } else {
          w.field("");
          w.field("");
        }
        w.end_row();
      }
    }));
  }
  double baseline_min = std::numeric_limits<double>::infinity();
  double baseline_sum = 0;
  for (double v : baseline) {
    baseline_min = std::min(baseline_min, v);
    baseline_sum += v;
  }
  const bool baseline_complete = baseline_missing == 0;
  const double baseline_mean = baseline_sum / static_cast<double>(points);
  const char* unit = planner::objective_unit(point_settings.objective);
  const std::string objective_name = planner::to_string(point_settings.objective);
  const auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", v);
    return std::string(text);
  };
  const auto number2 = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", v);
    return std::string(text);
  };
  const std::string baseline_min_text = baseline_complete ? number(baseline_min) : "incomplete";
  const std::string baseline_mean_text = baseline_complete ? number(baseline_mean) : "incomplete";
  const std::string summary =
      "plan: " + std::to_string(points) + " points, branch " + std::to_string(best->result.branch) +
      (baseline_missing < points ? " (baseline " + std::to_string(baseline_branch) + ")" : "") +
      ", " + count_of(static_cast<long long>(samples), "tool-axis rotation") + "; " +
      objective_name + (*unit ? std::string(" ") + unit : "") + ": min " +
      number(best->result.objective_min) + " (baseline " + baseline_min_text + ", " +
      (baseline_complete ? percent_text(best->result.objective_min, baseline_min) : "n/a") +
      "), mean " + number(best->result.objective_mean) + " (baseline " + baseline_mean_text + ", " +
      (baseline_complete ? percent_text(best->result.objective_mean, baseline_mean) : "n/a") + ")";
  std::cout << summary;
  if (placements.size() > 1) {
    std::cout << "; placement " << number(best->placement_m.x() * 1e3) << ","
              << number(best->placement_m.y() * 1e3) << " mm";
  }
  if (!baseline_complete) {
    std::cout << "; the baseline has no solution at " << baseline_missing << " of " << points
              << " points";
  }
  std::cout << "; " << points * planner::kPathBranches * samples * placements.size()
            << " candidates (points x 8 branches x rotations, " << feasible_candidates
            << " of the plan's placement feasible) evaluated in " << number2(evaluation_seconds)
            << " s (" << used_threads << (used_threads == 1 ? " thread" : " threads")
            << "), programme " << number2(dp_seconds) << " s\n";
  if (!plot_path.empty()) {
    plot::PlanFigure figure;
    figure.title = "stiffis plan: " + objective_name + " along " + path.source;
    figure.subtitle = summary;  // the raster font has no ';'
    for (char& c : figure.subtitle) c = c == ';' ? ',' : c;
    figure.y_label = objective_name + (*unit ? std::string(" (") + unit + ")" : std::string());
    figure.plan = plan;
    figure.baseline = baseline;
    if (iends_with(plot_path, ".svg")) {
      plot::SvgCanvas canvas(1200, 675);
      plot::draw_plan(canvas, figure);
      write_file(plot_path, canvas.document());
    } else {
      plot::RasterCanvas canvas(1200, 675);
      plot::draw_plan(canvas, figure);
      write_file(plot_path, canvas.png_data());
    }
  }
  return 0;
}

}  // namespace

int run_plan(int argc, char** argv) {
  ArgParser parser("stiffis plan",
                   "--robot NAME|--robot-file FILE (--path FILE | --raster polish) --out FILE "
                   "[options]",
                   "Plans the IK branch and the rotation about the tool axis along a tool path "
                   "for the greatest stiffness (or stability), and writes the joint trajectory.");
  add_robot_options(parser);
  parser.option("tool", "x,y,z[,r,p,y]",
                "tool on the flange: offset mm, roll/pitch/yaw deg "
                "(default: the robot's)");
  parser.option("start", "q1,..,q6",
                "start posture for the baseline (rad; deg with --degrees; "
                "default: the study's posture 3)");
  parser.option("path", "FILE", "tool path CSV (see below)");
  parser.option("raster", "polish", "hostsim's polishing raster instead of a file");
  parser.option("points", "N", "raster points (default 400)");
  parser.option("seconds", "S", "raster duration the points span (default 16)");
  parser.option("force", "fx,fy,fz|feed:N|normal:N", "force on the tool (default 0,-50,0)");
  parser.option("tool-axis-free", "MIN:MAX:STEP",
                "rotations about the tool axis, deg "
                "(default -180:180:5, 72 rotations)");
  parser.option("objective", "working|normal|min|stability",
                "what is maximised (default "
                "working)");
  parser.option("rules", "FILE", "rule file for --objective stability");
  parser.option("damping", "RATIO", "damping input for --objective stability (default 0.05)");
  parser.option("aggregate", "min|mean", "weakest point (default) or mean along the path");
  parser.option("max-joint-step-deg", "DEG", "largest joint move between points (default 5)");
  parser.option("singularity-margin", "SIN[,RADIUS_MM]",
                "least |sin q3|, |sin q5| and shoulder radius (default 0.05,10)");
  parser.option("place", "X_MM,Y_MM", "also try the part moved over this grid");
  parser.option("place-step", "MM", "grid step of --place (default 50)");
  parser.option("threads", "N", "worker threads (default: 2 or the cores, if fewer)");
  parser.option("out", "FILE", "trajectory CSV, q1..q6 in degrees (required)");
  parser.option("report", "FILE", "per-point CSV of plan and baseline");
  parser.option("plot", "FILE", "plan and baseline along the path, .svg or .png");
  parser.epilog(kEpilog);
  return run_command(parser, argc, argv, run);
}

}  // namespace stiffis::cli
