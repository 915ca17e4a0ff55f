// Closed-form UR inverse kinematics: FK round trips on random postures of every preset (all
// branches, each checked by FK and by the branch its own posture reports), constructed singular
// postures, a robot file with a tool, the error statuses, zero heap, and KDL's numeric IK as an
// independent anchor (its tolerance is stated at that test).
//
// Tolerances
//  - FK of every solution: 1e-10 x reach in position, 1e-10 in rotation (Frobenius): the
//    contract. A regular solution is exact to ~1e-15 x reach; clamping at a singular boundary
//    adds <= ~1e-12 x reach (see ur_inverse_kinematics.h).
//  - Joint angles, solution vs. the posture the pose came from: 1e-10 rad / conditioning, with
//    conditioning = min(1, |sin q3|, |sin q5|, |rho| / reach). A joint error is the pose's
//    rounding (~1e-16) amplified by the inverse of the factor that vanishes at the singularity
//    it is near, so a fixed angle tolerance would either fail near singularities or be loose
//    everywhere else.

#include <gtest/gtest.h>

#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include "allocation_counter.h"
#include "kdl_chain.h"
#include "random_postures.h"

namespace stiffis::kinematics {
namespace {

// Sanitized builds (unoptimised, instrumented: ~190x slower here) sample less: 2,000 postures per
// preset took 8.9 s there, 500 take about 2 s. So do the emulated ones (qemu-user): the
// round trip took 147 s of the aarch64 suite's 1,058 s with all 100,000.
#if defined(STIFFIS_SANITIZED) || defined(STIFFIS_EMULATED)
constexpr int kRoundTripPosturesPerPreset = 500;  // readme-tests: ur-inverse 500
constexpr int kFewer = 10;                        // the other loops run a tenth
#else
constexpr int kRoundTripPosturesPerPreset = 100000;  // readme-tests: ur-inverse 100,000
constexpr int kFewer = 1;
#endif
// Relative to the reach (position); the rotation tolerance is absolute.
constexpr double kPoseTolerance = 1e-10;  // readme-tests: ur-inverse 1e-10
// Radians, divided by the conditioning (see the file comment).
constexpr double kJointTolerance = 1e-10;  // readme-tests: ur-inverse 1e-10

Chain prepared(const RobotModel& model) {
  Chain chain;
  EXPECT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
  return chain;
}

// |a - b| modulo 2 pi, in [0, pi].
double angle_distance(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
}

double joint_distance(const JointVector& a, const JointVector& b) {
  double worst = 0;
  for (Eigen::Index i = 0; i < 6; ++i) worst = std::max(worst, angle_distance(a(i), b(i)));
  return worst;
}

double shoulder_rho(const Chain& chain, const JointVector& q) {
  const auto& j = chain.model.joints;
  return j[1].a_m * std::cos(q(1)) + j[2].a_m * std::cos(q(1) + q(2)) +
         j[4].d_m * std::sin(q(1) + q(2) + q(3));
}

double conditioning(const Chain& chain, const JointVector& q) {
  return std::min({1.0, std::abs(std::sin(q(2))), std::abs(std::sin(q(4))),
                   std::abs(shoulder_rho(chain, q)) / chain.reach_m});
}

struct PoseError {
  double position = 0;  // relative to the reach
  double rotation = 0;  // Frobenius norm of R_fk - R
};

PoseError pose_error(const Chain& chain, const JointVector& q, const Pose& pose) {
  const Pose reached = forward_kinematics(chain, q);
  return {(reached.translation_m - pose.translation_m).norm() / chain.reach_m,
          (reached.rotation - pose.rotation).norm()};
}

// The number of branches that reach a regular pose, from the geometry by vector algebra rather
// than the solver's angle formulas: z1 is a horizontal unit vector with p5.z1 = d4 (two roots,
// told apart by the sign of rho = p5.(z0 x z1)); z4 is perpendicular to z1 and z6, along
// (z1 x z6) / sin q5 (two signs); the planar arm then has to reach o4 = p5 - d5 z4 from
// o1 + d4 z1, which it does on both elbows when the distance lies in [|a2| - |a3|, |a2| + |a3|]
// and on neither otherwise. Returns -1 when a distance is within 1e-9 m of an annulus edge or
// the pose is near-singular, where the count is not decidable to rounding.
int expected_branch_count(const Chain& chain, const Pose& flange) {
  const auto& j = chain.model.joints;
  const double d1 = j[0].d_m, a2 = j[1].a_m, a3 = j[2].a_m, d4 = j[3].d_m, d5 = j[4].d_m,
               d6 = j[5].d_m;
  const Vector3 z0 = Vector3::UnitZ();
  const Vector3 z6 = flange.rotation.col(2);
  const Vector3 p5 = flange.translation_m - d6 * z6;
  const Vector3 horizontal(p5.x(), p5.y(), 0);
  const double radius = horizontal.norm();
  if (radius - std::abs(d4) < 1e-6) return -1;
  const Vector3 along = horizontal / radius;
  const Vector3 across = z0.cross(along);
  const double inner = std::abs(std::abs(a2) - std::abs(a3));
  const double outer = std::abs(a2) + std::abs(a3);
  int count = 0;
  for (const double side : {1.0, -1.0}) {
    const Vector3 z1 =
        (d4 / radius) * along + side * std::sqrt(1 - (d4 / radius) * (d4 / radius)) * across;
    const Vector3 normal = z1.cross(z6);
    if (normal.norm() < 1e-6) return -1;
    for (const double wrist : {1.0, -1.0}) {
      const Vector3 z4 = wrist * normal.normalized();
      const Vector3 o4 = p5 - d5 * z4;
      const double distance = (o4 - Vector3(0, 0, d1) - d4 * z1).norm();
      if (std::abs(distance - inner) < 1e-9 || std::abs(distance - outer) < 1e-9) return -1;
      if (distance > inner && distance < outer) count += 2;
    }
  }
  return count;
}

struct RoundTripStats {
  int postures = 0;
  int solutions = 0;
  int undecided_counts = 0;  // near an annulus edge or a singularity: count not compared
  double worst_position = 0;
  double worst_rotation = 0;
  double worst_scaled_joint = 0;  // joint error x conditioning, rad
};

void round_trip(const RobotModel& model, std::uint64_t seed, RoundTripStats& stats) {
  const Chain chain = prepared(model);
  std::mt19937_64 rng(seed);
  IkSolutions all;
  for (int n = 0; n < kRoundTripPosturesPerPreset; ++n) {
    const JointVector q = test::random_posture(model, rng);
    const Pose pose = forward_kinematics(chain, q);
    ASSERT_EQ(solve_ur_ik(chain, pose, q, all), IkStatus::kOk) << model.name_view() << " " << n;
    ++stats.postures;
    stats.solutions += all.count;
    const std::uint8_t own_branch = ur_ik_branch_of(chain, q);
    bool found_own = false;
    int previous_branch = -1;
    for (std::uint8_t k = 0; k < all.count; ++k) {
      const IkSolution& s = all.solution[k];
      const PoseError error = pose_error(chain, s.q_rad, pose);
      stats.worst_position = std::max(stats.worst_position, error.position);
      stats.worst_rotation = std::max(stats.worst_rotation, error.rotation);
      ASSERT_LE(error.position, kPoseTolerance) << model.name_view() << " " << n;
      ASSERT_LE(error.rotation, kPoseTolerance) << model.name_view() << " " << n;
      ASSERT_GT(static_cast<int>(s.branch), previous_branch) << "ascending, one per branch";
      previous_branch = s.branch;
      // The solution lies on the branch it is tagged with (a singular one may sit on the edge).
      if (s.singular == 0) {
        ASSERT_EQ(ur_ik_branch_of(chain, s.q_rad), s.branch) << model.name_view() << " " << n;
      }
      if (s.branch == own_branch) {
        found_own = true;
        const double scale = conditioning(chain, q);
        const double distance = joint_distance(s.q_rad, q);
        stats.worst_scaled_joint = std::max(stats.worst_scaled_joint, distance * scale);
        ASSERT_LE(distance, kJointTolerance / scale) << model.name_view() << " " << n;
      }
    }
    ASSERT_TRUE(found_own) << model.name_view() << " posture " << n << " branch " << +own_branch;
    const int expected = expected_branch_count(chain, pose);
    if (expected < 0) {
      ++stats.undecided_counts;
    } else {
      ASSERT_EQ(all.count, expected) << model.name_view() << " posture " << n;
    }
  }
}

TEST(UrInverseKinematics, RoundTripsRandomPosturesOfEveryPresetOnAllBranches) {
  std::uint64_t seed = 1;
  for (const RobotModel& preset : ur_presets()) {
    RoundTripStats stats;
    round_trip(preset, seed++, stats);
    if (HasFatalFailure()) return;
    EXPECT_EQ(stats.postures, kRoundTripPosturesPerPreset);
    // Each posture's own branch pair reaches it, so at least 2 solutions per posture.
    EXPECT_GE(stats.solutions, 2 * stats.postures);
    // The count check must have run on nearly every posture.
    EXPECT_LT(stats.undecided_counts, stats.postures / 100) << preset.name_view();
    std::printf(
        "%s: %d postures, %d solutions (%.2f per pose), count undecided %d, worst FK "
        "error %.2e x reach / %.2e rot, worst joint error x conditioning %.2e rad\n",
        std::string(preset.name_view()).c_str(), stats.postures, stats.solutions,
        static_cast<double>(stats.solutions) / stats.postures, stats.undecided_counts,
        stats.worst_position, stats.worst_rotation, stats.worst_scaled_joint);
  }
}

// --- Singular postures, built so the factor is exactly (or to rounding) zero ---------------

// Near a singular boundary the two flagged branches differ by up to ~sqrt(1e-12) rad (see the
// header); the posture's own branch gives it back to the same.
constexpr double kSingularJointTolerance = 1e-5;

// Solves the pose of `q` with `reference` and checks every solution by FK. The solutions that
// share the posture's choice of the bits in `shared` sit on the same singular boundary: each
// must carry `flag`, and its partner across the `bit` boundary must exist and coincide. (The
// other solutions put the wrist centre, or z1, elsewhere and are in general regular: the
// elbow singularity of one q1 root is not that of the other.)
IkSolutions expect_singular(const Chain& chain, const JointVector& q, const JointVector& reference,
                            std::uint8_t flag, std::uint8_t bit, std::uint8_t shared) {
  const Pose pose = forward_kinematics(chain, q);
  const std::uint8_t own = ur_ik_branch_of(chain, q);
  IkSolutions all;
  EXPECT_EQ(solve_ur_ik(chain, pose, reference, all), IkStatus::kOk);
  int on_boundary = 0;
  for (std::uint8_t k = 0; k < all.count; ++k) {
    const IkSolution& s = all.solution[k];
    EXPECT_TRUE(s.q_rad.allFinite());
    const PoseError error = pose_error(chain, s.q_rad, pose);
    EXPECT_LE(error.position, kPoseTolerance);
    EXPECT_LE(error.rotation, kPoseTolerance);
    if ((s.branch & shared) != (own & shared)) continue;
    ++on_boundary;
    EXPECT_NE(s.singular & flag, 0) << "branch " << +s.branch << " not flagged";
    bool partner_found = false;
    for (std::uint8_t m = 0; m < all.count; ++m) {
      if (all.solution[m].branch != (s.branch ^ bit)) continue;
      partner_found = true;
      EXPECT_LE(joint_distance(all.solution[m].q_rad, s.q_rad), kSingularJointTolerance);
    }
    EXPECT_TRUE(partner_found) << "branch " << +s.branch;
  }
  // The posture's own branch and its partner, at least.
  EXPECT_GE(on_boundary, 2);
  return all;
}

const IkSolution* on_branch(const IkSolutions& all, std::uint8_t branch) {
  for (std::uint8_t k = 0; k < all.count; ++k) {
    if (all.solution[k].branch == branch) return &all.solution[k];
  }
  return nullptr;
}

TEST(UrInverseKinematics, WristSingularTakesQ6FromTheReference) {
  std::mt19937_64 rng(11);
  int followed = 0;
  int edge_cases = 0;
  for (const RobotModel& preset : ur_presets()) {
    const Chain chain = prepared(preset);
    for (const double q5 : {0.0, std::numbers::pi, -std::numbers::pi, 2 * std::numbers::pi}) {
      JointVector q = test::random_posture(preset, rng);
      q(4) = q5;
      const IkSolutions all = expect_singular(chain, q, q, kIkWristSingular, kIkBranchWristFlipped,
                                              kIkBranchShoulderRight);
      const IkSolution* own = on_branch(all, ur_ik_branch_of(chain, q));
      ASSERT_NE(own, nullptr) << preset.name_view();
      EXPECT_LE(joint_distance(own->q_rad, q), kSingularJointTolerance) << preset.name_view();
      // Another reference for q6: q6 follows it, q2..q4 absorb the difference, FK still holds.
      JointVector reference = q;
      reference(5) += 0.7;
      const IkSolutions moved = expect_singular(chain, q, reference, kIkWristSingular,
                                                kIkBranchWristFlipped, kIkBranchShoulderRight);
      const std::uint8_t own_shoulder = ur_ik_branch_of(chain, q) & kIkBranchShoulderRight;
      for (std::uint8_t k = 0; k < moved.count; ++k) {
        const IkSolution& s = moved.solution[k];
        if ((s.branch & kIkBranchShoulderRight) != own_shoulder) continue;
        const double from_reference = angle_distance(s.q_rad(5), reference(5));
        if (from_reference <= 1e-14) {
          ++followed;
        } else {
          // The reference's q6 swung o4 out of the elbow's reach: the nearest q6 that reaches
          // puts the elbow on the edge of its annulus, no farther than the posture's own q6.
          ++edge_cases;
          EXPECT_NE(s.singular & kIkElbowSingular, 0) << preset.name_view();
          EXPECT_LE(from_reference, 0.7 + 1e-12) << preset.name_view();
        }
      }
    }
  }
  // Both cases occur in these 28 postures (a fixed seed: the counts are reproducible).
  EXPECT_GT(followed, 0);
  EXPECT_GT(edge_cases, 0);
}

TEST(UrInverseKinematics, ElbowSingularGivesBothElbowsEqual) {
  std::mt19937_64 rng(12);
  for (const RobotModel& preset : ur_presets()) {
    const Chain chain = prepared(preset);
    for (const double q3 : {0.0, std::numbers::pi, -std::numbers::pi}) {
      JointVector q = test::random_posture(preset, rng);
      q(2) = q3;
      const IkSolutions all = expect_singular(chain, q, q, kIkElbowSingular, kIkBranchElbowDown,
                                              kIkBranchShoulderRight | kIkBranchWristFlipped);
      const IkSolution* own = on_branch(all, ur_ik_branch_of(chain, q));
      ASSERT_NE(own, nullptr) << preset.name_view();
      EXPECT_LE(joint_distance(own->q_rad, q), kSingularJointTolerance) << preset.name_view();
    }
  }
}

// A posture with rho = a2 c2 + a3 c23 + d5 s234 = 0: q2, q3 drawn until |a2 c2 + a3 c23| < |d5|,
// then q4 puts s234 where it cancels.
JointVector shoulder_singular_posture(const RobotModel& model, std::mt19937_64& rng) {
  const auto& j = model.joints;
  for (;;) {
    JointVector q = test::random_posture(model, rng);
    const double arm = j[1].a_m * std::cos(q(1)) + j[2].a_m * std::cos(q(1) + q(2));
    if (std::abs(arm) >= 0.9 * std::abs(j[4].d_m)) continue;
    q(3) = std::asin(-arm / j[4].d_m) - q(1) - q(2);
    return q;
  }
}

TEST(UrInverseKinematics, ShoulderSingularGivesBothShouldersEqual) {
  std::mt19937_64 rng(13);
  for (const RobotModel& preset : ur_presets()) {
    const Chain chain = prepared(preset);
    for (int n = 0; n < 4; ++n) {
      const JointVector q = shoulder_singular_posture(preset, rng);
      ASSERT_LT(std::abs(shoulder_rho(chain, q)), 1e-15);
      const IkSolutions all =
          expect_singular(chain, q, q, kIkShoulderSingular, kIkBranchShoulderRight, 0);
      const IkSolution* own = on_branch(all, ur_ik_branch_of(chain, q));
      ASSERT_NE(own, nullptr) << preset.name_view();
      EXPECT_LE(joint_distance(own->q_rad, q), kSingularJointTolerance) << preset.name_view();
    }
  }
}

TEST(UrInverseKinematics, WristCentreOnAxis1TakesQ1FromTheReference) {
  // d4 = 0 puts the wrist centre on axis 1 when rho = 0: every q1 reaches it.
  RobotModel model = *find_ur_preset("ur5e");
  model.joints[3].d_m = 0;
  const Chain chain = prepared(model);
  ASSERT_TRUE(chain.ur_structure);
  std::mt19937_64 rng(14);
  for (int n = 0; n < 4; ++n) {
    const JointVector q = shoulder_singular_posture(model, rng);
    JointVector reference = q;
    reference(0) += 0.9;
    const IkSolutions all =
        expect_singular(chain, q, reference, kIkShoulderSingular, kIkBranchShoulderRight, 0);
    for (std::uint8_t k = 0; k < all.count; ++k) {
      EXPECT_LE(angle_distance(all.solution[k].q_rad(0), reference(0)), 1e-14);
    }
  }
}

TEST(UrInverseKinematics, FoldedArmWithEqualLinksTakesQ2FromTheReference) {
  // |a2| = |a3| folded (q3 = pi) puts o4 on axis 2: every q2 reaches it.
  RobotModel model = *find_ur_preset("ur5e");
  model.joints[2].a_m = model.joints[1].a_m;
  const Chain chain = prepared(model);
  std::mt19937_64 rng(15);
  for (int n = 0; n < 4; ++n) {
    JointVector q = test::random_posture(model, rng);
    q(2) = std::numbers::pi;
    JointVector reference = q;
    reference(1) += 0.6;
    const IkSolutions all =
        expect_singular(chain, q, reference, kIkElbowSingular, kIkBranchElbowDown,
                        kIkBranchShoulderRight | kIkBranchWristFlipped);
    const IkSolution* own = on_branch(all, ur_ik_branch_of(chain, q));
    ASSERT_NE(own, nullptr);
    EXPECT_LE(angle_distance(own->q_rad(1), reference(1)), 1e-14);
  }
}

// --- Robot files, branches, wrapping --------------------------------------------------------

TEST(UrInverseKinematics, RobotFileWithUrGeometryAndTool) {
  // Not a preset: UR geometry with other lengths, degrees and millimetres, a tool, and limits
  // that are not +-2 pi.
  constexpr std::string_view kFile =
      "stiffis-robot 1\n"
      "name custom_ur\n"
      "length-unit mm\n"
      "angle-unit deg\n"
      "joint 1  0     140   90  0  -360 360  3e5\n"
      "joint 2  -500  0     0   0  -270 270  3e5\n"
      "joint 3  -420  0     0   0  -180 180  2e5\n"
      "joint 4  0     120   90  0  -360 360  5e4\n"
      "joint 5  0     105  -90  0  -360 360  5e4\n"
      "joint 6  0     95    0   0  -360 360  4e4\n"
      "tool 10 -20 150  15 -30 45\n"
      "end\n";
  RobotModel model;
  RobotFileError error;
  ASSERT_TRUE(parse_robot_file(kFile, model, error)) << static_cast<int>(error.code);
  const Chain chain = prepared(model);
  ASSERT_TRUE(chain.ur_structure);
  ASSERT_TRUE(model.has_tool);
  std::mt19937_64 rng(16);
  IkSolutions all;
  int solutions = 0;
  constexpr int kPostures = 2000 / kFewer;
  for (int n = 0; n < kPostures; ++n) {
    const JointVector q = test::random_posture(model, rng);
    const Pose pose = forward_kinematics(chain, q);
    ASSERT_EQ(solve_ur_ik(chain, pose, q, all), IkStatus::kOk);
    solutions += all.count;
    const IkSolution* own = on_branch(all, ur_ik_branch_of(chain, q));
    ASSERT_NE(own, nullptr) << n;
    EXPECT_LE(joint_distance(own->q_rad, q), kJointTolerance / conditioning(chain, q)) << n;
    for (std::uint8_t k = 0; k < all.count; ++k) {
      const IkSolution& s = all.solution[k];
      const PoseError e = pose_error(chain, s.q_rad, pose);
      ASSERT_LE(e.position, kPoseTolerance);
      ASSERT_LE(e.rotation, kPoseTolerance);
      for (Eigen::Index i = 0; i < 6; ++i) {
        const JointDh& joint = model.joints[static_cast<std::size_t>(i)];
        ASSERT_GE(s.q_rad(i), joint.min_rad);
        ASSERT_LE(s.q_rad(i), joint.max_rad);
      }
    }
  }
  // The +-180 deg elbow limit drops the wraps of q3 that a +-360 deg one would keep, but not
  // whole branches: still more than the posture's own two per pose.
  EXPECT_GT(solutions, 2 * kPostures);
}

TEST(UrInverseKinematics, ShoulderBitIsTheSideOfTheD4Offset) {
  // The header's geometric reading of bit 2 for d4 > 0: 0 when d4 z1 points to the + side of
  // the plane of axis 1 and the wrist centre (normal z0 x p5), from the frames themselves.
  std::mt19937_64 rng(22);
  for (const RobotModel& preset : ur_presets()) {
    const Chain chain = prepared(preset);
    ASSERT_GT(preset.joints[3].d_m, 0);
    for (int n = 0; n < 2000 / kFewer; ++n) {
      const JointVector q = test::random_posture(preset, rng);
      std::array<Pose, kJointCount> frames;
      link_poses(chain, q, frames);
      const Vector3 p5 = frames[4].translation_m;
      const Vector3 z1 = frames[0].rotation.col(2);
      const double side = z1.dot(Vector3::UnitZ().cross(Vector3(p5.x(), p5.y(), 0)));
      if (std::abs(side) < 1e-9) continue;  // on the plane: the boundary, either reading
      const bool left = (ur_ik_branch_of(chain, q) & kIkBranchShoulderRight) == 0;
      ASSERT_EQ(left, side > 0) << preset.name_view() << " posture " << n;
    }
  }
}

TEST(UrInverseKinematics, BranchSolverMatchesTheFullSolveOnEveryBranch) {
  std::mt19937_64 rng(17);
  for (const RobotModel& preset : ur_presets()) {
    const Chain chain = prepared(preset);
    for (int n = 0; n < 300 / kFewer; ++n) {
      const JointVector q = test::random_posture(preset, rng);
      const Pose pose = forward_kinematics(chain, q);
      const JointVector reference = test::random_posture(preset, rng);
      IkSolutions all;
      ASSERT_EQ(solve_ur_ik(chain, pose, reference, all), IkStatus::kOk);
      for (std::uint8_t branch = 0; branch < kMaxIkSolutions; ++branch) {
        IkSolution one;
        one.q_rad.setConstant(42);
        const IkStatus status = solve_ur_ik_branch(chain, pose, branch, reference, one);
        const IkSolution* full = on_branch(all, branch);
        if (full == nullptr) {
          EXPECT_EQ(status, IkStatus::kUnreachable) << preset.name_view();
          EXPECT_EQ(one.q_rad, JointVector::Constant(42)) << "written although not kOk";
          continue;
        }
        ASSERT_EQ(status, IkStatus::kOk) << preset.name_view();
        EXPECT_EQ(one.branch, branch);
        EXPECT_EQ(one.singular, full->singular);
        EXPECT_EQ(one.q_rad, full->q_rad) << "the same arithmetic on both paths";
      }
    }
  }
}

TEST(UrInverseKinematics, WrapsEachJointNearestTheReferenceWithinLimits) {
  const RobotModel& preset = *find_ur_preset("ur10e");
  const Chain chain = prepared(preset);
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> anywhere(-12.0, 12.0);
  IkSolutions all;
  for (int n = 0; n < 2000 / kFewer; ++n) {
    const JointVector q = test::random_posture(preset, rng);
    JointVector reference;
    for (Eigen::Index i = 0; i < 6; ++i) reference(i) = anywhere(rng);  // outside limits too
    ASSERT_EQ(solve_ur_ik(chain, forward_kinematics(chain, q), reference, all), IkStatus::kOk);
    for (std::uint8_t k = 0; k < all.count; ++k) {
      for (Eigen::Index i = 0; i < 6; ++i) {
        const double value = all.solution[k].q_rad(i);
        const JointDh& joint = preset.joints[static_cast<std::size_t>(i)];
        ASSERT_GE(value, joint.min_rad);
        ASSERT_LE(value, joint.max_rad);
        // No other 2 pi multiple within the limits is nearer the reference.
        for (const double other : {value - 2 * std::numbers::pi, value + 2 * std::numbers::pi}) {
          if (other < joint.min_rad || other > joint.max_rad) continue;
          ASSERT_LE(std::abs(value - reference(i)), std::abs(other - reference(i)) + 1e-12)
              << "joint " << i + 1;
        }
      }
    }
  }
}

// --- Errors -----------------------------------------------------------------------------------

TEST(UrInverseKinematics, RefusesAChainWithoutTheUrStructure) {
  std::mt19937_64 rng(19);
  const Chain general = prepared(test::random_arm(rng));
  ASSERT_FALSE(general.ur_structure);
  IkSolutions all;
  all.count = 3;
  IkSolution one;
  const JointVector zero = JointVector::Zero();
  EXPECT_EQ(solve_ur_ik(general, Pose{}, zero, all), IkStatus::kNotUrStructure);
  EXPECT_EQ(all.count, 0) << "cleared first";
  EXPECT_EQ(solve_ur_ik_branch(general, Pose{}, 0, zero, one), IkStatus::kNotUrStructure);
  EXPECT_EQ(ur_ik_branch_of(general, zero), 0);
  // UR alphas and offsets but no elbow link: the 2R would divide by a2 a3 = 0.
  RobotModel no_elbow = *find_ur_preset("ur5");
  no_elbow.joints[2].a_m = 0;
  const Chain flat = prepared(no_elbow);
  ASSERT_TRUE(flat.ur_structure);
  EXPECT_EQ(solve_ur_ik(flat, forward_kinematics(flat, zero), zero, all),
            IkStatus::kNotUrStructure);
  EXPECT_STREQ(to_string(IkStatus::kNotUrStructure),
               "robot is not of the UR structure (closed-form IK needs it)");
}

TEST(UrInverseKinematics, RefusesNonFiniteOrNonRotationInput) {
  const Chain chain = prepared(*find_ur_preset("ur5e"));
  const JointVector q = (JointVector() << 0.1, -1.2, 1.3, -1.4, -1.5, 0.6).finished();
  const Pose good = forward_kinematics(chain, q);
  IkSolutions all;
  IkSolution one;
  const auto refused = [&](const Pose& pose, const JointVector& reference) {
    EXPECT_EQ(solve_ur_ik_branch(chain, pose, 0, reference, one), IkStatus::kNotFinite);
    return solve_ur_ik(chain, pose, reference, all) == IkStatus::kNotFinite && all.count == 0;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Pose bad = good;
  bad.translation_m.y() = nan;
  EXPECT_TRUE(refused(bad, q));
  bad = good;
  bad.rotation(2, 1) = inf;
  EXPECT_TRUE(refused(bad, q));
  JointVector bad_reference = q;
  bad_reference(3) = nan;
  EXPECT_TRUE(refused(good, bad_reference));
  bad = good;
  bad.rotation *= 1.001;  // not orthonormal
  EXPECT_TRUE(refused(bad, q));
  bad = good;
  bad.rotation.col(0) = -bad.rotation.col(0);  // orthonormal, but a reflection
  EXPECT_TRUE(refused(bad, q));
  bad = good;
  bad.rotation(0, 1) += 2e-9;  // beyond the 1e-9 orthonormality tolerance
  EXPECT_TRUE(refused(bad, q));
  bad = good;
  bad.rotation(0, 1) += 1e-13;  // rounding-sized: accepted
  EXPECT_EQ(solve_ur_ik(chain, bad, q, all), IkStatus::kOk);
}

TEST(UrInverseKinematics, ReportsPosesOutOfReach) {
  const Chain chain = prepared(*find_ur_preset("ur5e"));
  const JointVector zero = JointVector::Zero();
  IkSolutions all;
  IkSolution one;
  Pose far;
  far.translation_m = Vector3(2.0, 0.5, 0.3);  // beyond |a2| + |a3| + the wrist
  EXPECT_EQ(solve_ur_ik(chain, far, zero, all), IkStatus::kUnreachable);
  EXPECT_EQ(all.count, 0);
  EXPECT_EQ(solve_ur_ik_branch(chain, far, 5, zero, one), IkStatus::kUnreachable);
  // Wrist centre inside the cylinder of radius d4 around axis 1: no q1 root at all.
  Pose inside;
  inside.translation_m = Vector3(0.01, 0.02, 0.4 - 0.0996);  // z6 = z0: p5 = (0.01, 0.02, 0.4)
  inside.rotation = Matrix3::Identity();
  EXPECT_EQ(solve_ur_ik(chain, inside, zero, all), IkStatus::kUnreachable);
  // Far enough for squares of the coordinates to overflow: still unreachable, never NaN.
  for (const double huge : {1e150, 1e200, 1e300}) {
    Pose overflowing;
    overflowing.translation_m = Vector3(huge, 0.3 * huge, -huge);
    EXPECT_EQ(solve_ur_ik(chain, overflowing, zero, all), IkStatus::kUnreachable) << huge;
    EXPECT_EQ(solve_ur_ik_branch(chain, overflowing, 0, zero, one), IkStatus::kUnreachable);
  }
  EXPECT_STREQ(to_string(IkStatus::kUnreachable), "pose out of reach");
}

TEST(UrInverseKinematics, ReportsPosesReachedOnlyOutsideTheLimits) {
  RobotModel model = *find_ur_preset("ur5e");
  const JointVector q = (JointVector() << 0.3, -1.2, 1.3, -1.4, -1.5, 0.6).finished();
  IkSolutions all;
  {
    const Chain chain = prepared(model);
    ASSERT_EQ(solve_ur_ik(chain, forward_kinematics(chain, q), q, all), IkStatus::kOk);
  }
  // A 0.01 rad window on joint 1 that contains no q1 of any solution (mod 2 pi).
  double window = 0;
  for (double start = -3.1; start < 3.1; start += 0.01) {
    bool clear = true;
    for (std::uint8_t k = 0; k < all.count; ++k) {
      if (angle_distance(all.solution[k].q_rad(0), start + 0.005) < 0.01) clear = false;
    }
    if (clear) {
      window = start;
      break;
    }
  }
  model.joints[0].min_rad = window;
  model.joints[0].max_rad = window + 0.01;
  const Chain limited = prepared(model);
  const Pose pose = forward_kinematics(limited, q);
  EXPECT_EQ(solve_ur_ik(limited, pose, q, all), IkStatus::kOutsideLimits);
  EXPECT_EQ(all.count, 0);
  IkSolution one;
  one.q_rad.setConstant(42);
  EXPECT_EQ(solve_ur_ik_branch(limited, pose, ur_ik_branch_of(limited, q), q, one),
            IkStatus::kOutsideLimits);
  EXPECT_EQ(one.q_rad, JointVector::Constant(42)) << "written although not kOk";
  EXPECT_STREQ(to_string(IkStatus::kOutsideLimits), "pose reached only outside the joint limits");
}

TEST(UrInverseKinematics, RefusesABranchIndexAboveSeven) {
  const Chain chain = prepared(*find_ur_preset("ur3"));
  const JointVector q = JointVector::Constant(0.4);
  IkSolution one;
  EXPECT_EQ(solve_ur_ik_branch(chain, forward_kinematics(chain, q), 8, q, one),
            IkStatus::kInvalidBranch);
  EXPECT_STREQ(to_string(IkStatus::kInvalidBranch), "branch index above 7");
}

TEST(UrInverseKinematics, SolvingAllocatesNothing) {
  const Chain chain = prepared(*find_ur_preset("ur16e"));
  std::mt19937_64 rng(20);
  std::vector<Pose> poses;
  std::vector<JointVector> references;
  for (int n = 0; n < 1000; ++n) {
    const JointVector q = test::random_posture(chain.model, rng);
    poses.push_back(forward_kinematics(chain, q));
    references.push_back(q);
  }
  IkSolutions all;
  IkSolution one;
  int solved = 0;
  test::AllocationScope scope;
  for (std::size_t n = 0; n < poses.size(); ++n) {
    solved += solve_ur_ik(chain, poses[n], references[n], all) == IkStatus::kOk;
    const std::uint8_t branch = ur_ik_branch_of(chain, references[n]);
    solved += solve_ur_ik_branch(chain, poses[n], branch, references[n], one) == IkStatus::kOk;
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(solved, 2000);
}

// --- KDL's numeric IK, the independent anchor --------------------------------------------------

// Levenberg-Marquardt (KDL::ChainIkSolverPos_LMA) with unit weights, stopping at a twist error
// norm of 1e-12 (m and rad). KDL measures the rotation error with Rotation::GetRot(), which
// returns 0 for any rotation whose antisymmetric part is below KDL::epsilon (1e-6 by default):
// with that, converged results were up to 1e-6 rad off in rotation. The test lowers
// KDL::epsilon to 1e-15 while it runs. Converged, a result is then within ~1e-12 / conditioning
// rad of an exact solution (the worst seen here is 2.2e-9 rad). It matches one of ours when
// every joint agrees to 1e-7 rad (mod 2 pi): a 45-fold margin over that, and four decades below
// the spacing of distinct solutions on the postures kept (conditioning >= 1e-3, so branches
// across a boundary are >= ~1e-3 rad apart). Postures nearer a singularity are skipped: there
// the numeric solver's joint error grows without bound while the pose error stays tiny.
constexpr double kKdlEpsilon = 1e-12;  // readme-tests: ur-inverse 1e-12
constexpr double kKdlMatch = 1e-7;     // readme-tests: ur-inverse 1e-7
constexpr double kKdlMinConditioning = 1e-3;
#if defined(STIFFIS_SANITIZED) || defined(STIFFIS_EMULATED)
constexpr int kKdlPosesPerPreset = 5;
#else
constexpr int kKdlPosesPerPreset = 40;  // readme-tests: ur-inverse 40
#endif
constexpr int kKdlRandomStarts = 4;  // readme-tests: ur-inverse 4

KDL::Frame kdl_frame(const Pose& pose) {
  const Matrix3& r = pose.rotation;
  const Vector3& t = pose.translation_m;
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.x(), t.y(), t.z()));
}

// The solution of `all` nearest `q` (mod 2 pi), and its distance.
std::pair<const IkSolution*, double> nearest(const IkSolutions& all, const JointVector& q) {
  std::pair<const IkSolution*, double> best{nullptr, 1e9};
  for (std::uint8_t k = 0; k < all.count; ++k) {
    const double distance = joint_distance(all.solution[k].q_rad, q);
    if (distance < best.second) best = {&all.solution[k], distance};
  }
  return best;
}

// KDL::epsilon lowered for one scope (see above), restored after.
class KdlEpsilon {
 public:
  explicit KdlEpsilon(double value) : saved_(KDL::epsilon) { KDL::epsilon = value; }
  ~KdlEpsilon() { KDL::epsilon = saved_; }
  KdlEpsilon(const KdlEpsilon&) = delete;
  KdlEpsilon& operator=(const KdlEpsilon&) = delete;

 private:
  double saved_;
};

TEST(UrInverseKinematics, EverySolutionKdlNumericIkConvergesToIsOneOfOurs) {
  const KdlEpsilon resolution(1e-15);  // readme-tests: ur-inverse 1e-15
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> nudge(-0.05, 0.05);  // readme-tests: ur-inverse 0.05
  int seeded_runs = 0, seeded_converged = 0, seeded_back = 0;
  int random_runs = 0, random_converged = 0;
  int skipped = 0;
  double worst_match = 0;
  std::uint8_t branches_reached_from_random = 0;  // bit b: branch b was found from a random start
  for (const RobotModel& preset : ur_presets()) {
    RobotModel model = preset;
    if (model.name_view() == "ur10e") {  // one preset with a tool: KDL solves for the TCP too
      model.has_tool = true;
      model.tool = test::typical_tool();
    }
    const Chain chain = prepared(model);
    const KDL::Chain reference = test::kdl_chain(model);
    KDL::ChainIkSolverPos_LMA lma(reference, Eigen::Matrix<double, 6, 1>::Ones(), kKdlEpsilon);
    KDL::JntArray seed(6), result(6);
    for (int n = 0; n < kKdlPosesPerPreset;) {
      const JointVector q = test::random_posture(model, rng);
      if (conditioning(chain, q) < kKdlMinConditioning) {
        ++skipped;
        continue;
      }
      ++n;
      const Pose pose = forward_kinematics(chain, q);
      IkSolutions all;
      ASSERT_EQ(solve_ur_ik(chain, pose, q, all), IkStatus::kOk);
      bool all_regular = true;
      for (std::uint8_t k = 0; k < all.count; ++k) {
        all_regular =
            all_regular && conditioning(chain, all.solution[k].q_rad) >= kKdlMinConditioning;
      }
      const KDL::Frame goal = kdl_frame(pose);
      const auto check = [&](const JointVector& start) {
        for (int i = 0; i < 6; ++i) seed(static_cast<unsigned>(i)) = start(i);
        if (lma.CartToJnt(seed, goal, result) != 0) return static_cast<const IkSolution*>(nullptr);
        JointVector found;
        for (int i = 0; i < 6; ++i) found(i) = result(static_cast<unsigned>(i));
        // A near-singular result is not compared (see above), nor counted as converged.
        if (conditioning(chain, found) < kKdlMinConditioning) {
          return static_cast<const IkSolution*>(nullptr);
        }
        const auto [match, distance] = nearest(all, found);
        EXPECT_LE(distance, kKdlMatch) << model.name_view() << " KDL found a solution we miss";
        worst_match = std::max(worst_match, distance);
        return distance <= kKdlMatch ? match : nullptr;
      };
      for (std::uint8_t k = 0; k < all.count && all_regular; ++k) {
        JointVector start = all.solution[k].q_rad;
        for (Eigen::Index i = 0; i < 6; ++i) start(i) += nudge(rng);
        ++seeded_runs;
        const IkSolution* match = check(start);
        if (match == nullptr) continue;
        ++seeded_converged;
        seeded_back += match == &all.solution[k];
      }
      for (int r = 0; r < kKdlRandomStarts; ++r) {
        ++random_runs;
        const IkSolution* match = check(test::random_posture(model, rng));
        if (match == nullptr) continue;
        ++random_converged;
        branches_reached_from_random |= static_cast<std::uint8_t>(1u << match->branch);
      }
    }
  }
  std::printf(
      "KDL LMA: seeded near ours %d runs, %d converged, %d back to the seed's solution; "
      "random starts %d runs, %d converged, branches reached 0x%02x; %d near-singular "
      "postures skipped; worst KDL-to-ours distance %.2e rad\n",
      seeded_runs, seeded_converged, seeded_back, random_runs, random_converged,
      branches_reached_from_random, skipped, worst_match);
  // Started 0.05 rad from a solution, Levenberg-Marquardt returns to it: most runs must (a
  // solver that never converged would make the comparison empty).
  EXPECT_GT(seeded_back, seeded_runs * 9 / 10);
  EXPECT_GT(random_converged, random_runs / 4);
}

}  // namespace
}  // namespace stiffis::kinematics
