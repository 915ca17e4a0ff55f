#include <stiffis/text/robot_file_writer.h>

#include <cmath>
#include <cstdio>

#include <stiffis/kinematics/robot_file.h>

namespace stiffis::kinematics {

// printf's %.17g takes a double: in the float build each Scalar argument is promoted, exactly,
// which is what the text wants (the float's own value). Text is not in the cycle.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdouble-promotion"
int write_robot_file(const RobotModel& model, char* buffer, std::size_t buffer_size) {
  std::size_t used = 0;
  int total = 0;
  // Appends one snprintf's output, tracking the full length even once the buffer is full.
  auto append = [&](int written) {
    if (written < 0) return;
    total += written;
    const auto w = static_cast<std::size_t>(written);
    used = used + w < buffer_size ? used + w : (buffer_size > 0 ? buffer_size - 1 : 0);
  };
  auto rest = [&]() { return buffer_size > used ? buffer_size - used : 0; };
  auto at = [&]() { return buffer_size > 0 ? buffer + used : buffer; };
  const std::string_view name = model.name_view();
  append(std::snprintf(at(), rest(),
                       "stiffis-robot 1\nname %.*s\nlength-unit m\nangle-unit rad\n"
                       "#     i a d alpha theta_offset min max stiffness_nm_per_rad\n",
                       static_cast<int>(name.size()), name.data()));
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointDh& j = model.joints[i];
    append(std::snprintf(at(), rest(), "joint %zu %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                         i + 1, j.a_m, j.d_m, j.alpha_rad, j.theta_offset_rad, j.min_rad, j.max_rad,
                         j.stiffness_nm_per_rad));
  }
  if (model.has_tool) {
    const Matrix3& r = model.tool.rotation;
    const Scalar pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
    const Scalar roll = std::atan2(r(2, 1), r(2, 2));
    const Scalar yaw = std::atan2(r(1, 0), r(0, 0));
    const Vector3& t = model.tool.translation_m;
    append(std::snprintf(at(), rest(), "tool %.17g %.17g %.17g %.17g %.17g %.17g\n", t.x(), t.y(),
                         t.z(), roll, pitch, yaw));
  }
  auto rigidity = [](Scalar value, char(&text)[32]) {
    if (value == kInfinitelyRigid) {
      std::snprintf(text, sizeof text, "rigid");
    } else {
      std::snprintf(text, sizeof text, "%.17g", value);
    }
    return text;
  };
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const LinkCompliance& link = model.links[i];
    if (link.kind == LinkComplianceKind::kBeam) {
      const BeamSection& b = link.beam;
      char ea[32], gj[32], ei1[32], ei2[32];
      append(std::snprintf(at(), rest(), "link %zu beam %.17g %s %s %s %s\n", i + 1, b.length_m,
                           rigidity(b.axial_rigidity_n, ea), rigidity(b.torsional_rigidity_nm2, gj),
                           rigidity(b.bending_rigidity_1_nm2, ei1),
                           rigidity(b.bending_rigidity_2_nm2, ei2)));
    } else if (link.kind == LinkComplianceKind::kMatrix) {
      for (Eigen::Index r = 0; r < 6; ++r) {
        const auto row = link.matrix.row(r);
        append(std::snprintf(at(), rest(), "link %zu row %d %.17g %.17g %.17g %.17g %.17g %.17g\n",
                             i + 1, static_cast<int>(r + 1), row(0), row(1), row(2), row(3), row(4),
                             row(5)));
      }
    }
  }
  append(std::snprintf(at(), rest(), "end\n"));
  return total;
}
#pragma GCC diagnostic pop

}  // namespace stiffis::kinematics
