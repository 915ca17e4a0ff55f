#pragma once
// Which joints share one stiffness value in a fit. Universal Robots arms use two joint sizes
// (shoulder/elbow and wrist), so "1-3,4-6" is the natural grouping when few measurements exist.
//
// Text form (the CLI's --groups): groups separated by ','; a group is joints or ranges joined by
// '+': "1-3,4-6", "1+2,3,4-6", "1,2,3,4,5,6". Every joint 1..6 must appear exactly once; blanks
// are ignored. Groups are numbered in order of appearance.
//
// Cost: parsing is O(text length), joint_mask() O(joints). Memory: no heap, values only.
// Re-entrant: no shared state. Errors: a refused text leaves the output untouched.

#include <stiffis/kinematics/types.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace stiffis::calibration {

/// Assignment of each joint to a group of joints sharing one stiffness value.
struct JointGroups {
  /// 0-based group of each joint.
  std::array<std::uint8_t, kinematics::kJointCount> group_of_joint{0, 1, 2, 3, 4, 5};
  /// Number of distinct groups (unknowns of the fit).
  int group_count = static_cast<int>(kinematics::kJointCount);

  /// Every joint its own value (six unknowns): the default.
  [[nodiscard]] static JointGroups each_joint_alone() { return JointGroups{}; }
  /// Bit mask (bit j = joint j+1) of the joints in `group`.
  [[nodiscard]] std::uint8_t joint_mask(int group) const;
};

/// Why a --groups text was refused.
enum class GroupsError : std::uint8_t {
  kNone,           ///< parsed
  kEmpty,          ///< no joints at all
  kBadJoint,       ///< a joint number outside 1..6 or not a number
  kBadRange,       ///< a range whose end is below its start ("4-2")
  kJointRepeated,  ///< a joint listed twice
  kJointMissing,   ///< a joint in no group
  kEmptyGroup,     ///< ",," or a trailing ',' / '+'
};

/// Result of parse_joint_groups().
struct GroupsParse {
  GroupsError error = GroupsError::kNone;  ///< kNone on success
  std::size_t position = 0;  ///< 0-based offset in the text where the problem was found
  int joint = 0;             ///< the joint concerned (1..6) for kJointRepeated / kJointMissing
};

/// Parses `text` into `groups`; on error `groups` is untouched.
[[nodiscard]] GroupsParse parse_joint_groups(std::string_view text, JointGroups& groups);

/// Short English description, e.g. "joint listed twice".
[[nodiscard]] const char* to_string(GroupsError error);

}  // namespace stiffis::calibration
