#pragma once
// Which joints (and links) share one value in a fit. Universal Robots arms use two joint sizes
// (shoulder/elbow and wrist), so "1-3,4-6" is the natural grouping when few measurements exist.
// A joint or link in no group is fixed: the fit keeps the robot model's value for it (its
// deflection is a known part of every prediction). Links are fixed unless listed.
//
// Text form (the CLI's --groups and --links): groups separated by ','; a group is joints (links)
// or ranges joined by '+': "1-3,4-6", "1+2,3,4-6", "1,2,3,4,5,6". In --groups every joint 1..6
// must appear exactly once, or the text is "none" (every joint fixed); in --links each link at
// most once. Blanks are ignored. Groups are numbered in order of appearance, link groups after
// the joint groups.
//
// Cost: parsing is O(text length), joint_mask() O(joints). Memory: no heap, values only.
// Re-entrant: no shared state. Errors: a refused text leaves the output untouched.

#include <stiffis/kinematics/types.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace stiffis::calibration {

/// The group of a joint or link that is not fitted (kept at the robot model's value).
inline constexpr std::uint8_t kFixed = 0xFF;
/// Most unknowns of one fit: one per joint and one per link.
inline constexpr int kMaxGroups = 2 * static_cast<int>(kinematics::kJointCount);

/// Assignment of each joint and link to a group sharing one value (or kFixed).
struct JointGroups {
  /// 0-based group of each joint, or kFixed.
  std::array<std::uint8_t, kinematics::kJointCount> group_of_joint{0, 1, 2, 3, 4, 5};
  /// 0-based group of each link's compliance scale (see link_parameters.h), or kFixed.
  std::array<std::uint8_t, kinematics::kJointCount> group_of_link{kFixed, kFixed, kFixed,
                                                                  kFixed, kFixed, kFixed};
  /// Number of distinct groups (unknowns of the fit), joint and link groups together.
  int group_count = static_cast<int>(kinematics::kJointCount);

  /// Every joint its own value (six unknowns), links fixed: the default.
  [[nodiscard]] static JointGroups each_joint_alone() { return JointGroups{}; }
  /// Bit mask (bit j = joint j+1) of the joints in `group`.
  [[nodiscard]] std::uint8_t joint_mask(int group) const;
  /// Bit mask (bit i = link i+1) of the links in `group`.
  [[nodiscard]] std::uint8_t link_mask(int group) const;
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
  kTooManyGroups,  ///< joint and link groups together above kMaxGroups (cannot happen from text)
};

/// Result of parse_joint_groups().
struct GroupsParse {
  GroupsError error = GroupsError::kNone;  ///< kNone on success
  std::size_t position = 0;  ///< 0-based offset in the text where the problem was found
  int joint = 0;             ///< the joint concerned (1..6) for kJointRepeated / kJointMissing
};

/// Parses `text` ("none" or every joint once) into the joint groups of `groups`; its link groups
/// are cleared (all fixed). On error `groups` is untouched.
[[nodiscard]] GroupsParse parse_joint_groups(std::string_view text, JointGroups& groups);

/// Parses `text` (links 1..6, each at most once; `joint` in GroupsParse is the link) into link
/// groups numbered after the joint groups already in `groups`. On error `groups` is untouched.
[[nodiscard]] GroupsParse parse_link_groups(std::string_view text, JointGroups& groups);

/// Short English description, e.g. "joint listed twice".
[[nodiscard]] const char* to_string(GroupsError error);

}  // namespace stiffis::calibration
