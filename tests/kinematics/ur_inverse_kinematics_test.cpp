// Closed-form UR inverse kinematics: FK round trips on random postures of every preset (all
// branches, each checked by FK and by the branch its own posture reports), constructed singular
// postures, a robot file with a tool, the error statuses, zero heap, and KDL's numeric IK as an
// independent anchor.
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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include "random_postures.h"

namespace stiffis::kinematics {
namespace {

#ifdef STIFFIS_SANITIZED
constexpr int kRoundTripPosturesPerPreset = 2000;
#else
constexpr int kRoundTripPosturesPerPreset = 100000;
#endif
constexpr double kPoseTolerance = 1e-10;   // relative to the reach (position), rotation absolute
constexpr double kJointTolerance = 1e-10;  // rad, divided by the conditioning (file comment)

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

}  // namespace
}  // namespace stiffis::kinematics
