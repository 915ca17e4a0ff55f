#include <stiffis/calibration/joint_groups.h>

namespace stiffis::calibration {

namespace {
constexpr int kJoints = static_cast<int>(kinematics::kJointCount);
}  // namespace

namespace {
std::uint8_t mask_of(const std::array<std::uint8_t, kinematics::kJointCount>& group_of, int group) {
  unsigned mask = 0;
  for (int j = 0; j < kJoints; ++j) {
    if (group_of[static_cast<std::size_t>(j)] == group) mask |= 1u << j;
  }
  return static_cast<std::uint8_t>(mask);
}
}  // namespace

std::uint8_t JointGroups::joint_mask(int group) const {
  return mask_of(group_of_joint, group);
}

std::uint8_t JointGroups::link_mask(int group) const {
  return mask_of(group_of_link, group);
}

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

// Reads one joint number at `pos` (after blanks); 0 when there is none or it is out of range.
int read_joint(std::string_view text, std::size_t& pos) {
  while (pos < text.size() && is_blank(text[pos])) ++pos;
  if (pos >= text.size() || text[pos] < '0' || text[pos] > '9') return 0;
  int value = 0;
  while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') {
    value = value * 10 + (text[pos] - '0');
    if (value > kJoints) return 0;
    ++pos;
  }
  while (pos < text.size() && is_blank(text[pos])) ++pos;
  return value;
}

// Groups of joints (or links) 1..6 into `slots`, numbered from `first_group`; every one listed
// unless `allow_missing`. Returns the number of groups read in `count`.
GroupsParse parse_groups(std::string_view text, bool allow_missing, int first_group,
                         std::array<std::uint8_t, kinematics::kJointCount>& slots, int& count) {
  constexpr std::uint8_t kUnassigned = kFixed;
  std::array<std::uint8_t, kinematics::kJointCount> parsed_slots;
  parsed_slots.fill(kUnassigned);
  int group = 0;
  std::size_t pos = 0;
  bool any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!is_blank(text[i])) any = true;
  }
  if (!any) return {GroupsError::kEmpty, 0, 0};
  while (true) {
    // One group: part ('+' part)*
    while (true) {
      const std::size_t part_start = pos;
      while (pos < text.size() && is_blank(text[pos])) ++pos;
      if (pos >= text.size() || text[pos] == ',' || text[pos] == '+') {
        return {GroupsError::kEmptyGroup, part_start, 0};
      }
      const std::size_t first_pos = pos;
      const int first = read_joint(text, pos);
      if (first == 0) return {GroupsError::kBadJoint, first_pos, 0};
      int last = first;
      if (pos < text.size() && text[pos] == '-') {
        ++pos;
        const std::size_t last_pos = pos;
        last = read_joint(text, pos);
        if (last == 0) return {GroupsError::kBadJoint, last_pos, 0};
        if (last < first) return {GroupsError::kBadRange, first_pos, 0};
      }
      for (int joint = first; joint <= last; ++joint) {
        auto& slot = parsed_slots[static_cast<std::size_t>(joint - 1)];
        if (slot != kUnassigned) return {GroupsError::kJointRepeated, first_pos, joint};
        slot = static_cast<std::uint8_t>(first_group + group);
      }
      if (pos < text.size() && text[pos] == '+') {
        ++pos;
        continue;
      }
      break;
    }
    ++group;
    if (pos >= text.size()) break;
    if (text[pos] != ',') return {GroupsError::kBadJoint, pos, 0};
    ++pos;
    if (pos >= text.size()) return {GroupsError::kEmptyGroup, pos, 0};
  }
  for (int j = 0; j < kJoints && !allow_missing; ++j) {
    if (parsed_slots[static_cast<std::size_t>(j)] == kUnassigned) {
      return {GroupsError::kJointMissing, text.size(), j + 1};
    }
  }
  if (first_group + group > kMaxGroups) return {GroupsError::kTooManyGroups, 0, 0};
  slots = parsed_slots;
  count = group;
  return {};
}

}  // namespace

GroupsParse parse_joint_groups(std::string_view text, JointGroups& groups) {
  JointGroups parsed;
  parsed.group_of_link.fill(kFixed);
  std::size_t first = 0;
  while (first < text.size() && is_blank(text[first])) ++first;
  std::size_t last = text.size();
  while (last > first && is_blank(text[last - 1])) --last;
  if (text.substr(first, last - first) == "none") {
    parsed.group_of_joint.fill(kFixed);
    parsed.group_count = 0;
    groups = parsed;
    return {};
  }
  const GroupsParse result =
      parse_groups(text, false, 0, parsed.group_of_joint, parsed.group_count);
  if (result.error == GroupsError::kNone) groups = parsed;
  return result;
}

GroupsParse parse_link_groups(std::string_view text, JointGroups& groups) {
  JointGroups parsed = groups;
  int count = 0;
  const GroupsParse result =
      parse_groups(text, true, groups.group_count, parsed.group_of_link, count);
  if (result.error != GroupsError::kNone) return result;
  parsed.group_count += count;
  groups = parsed;
  return result;
}

const char* to_string(GroupsError error) {
  switch (error) {
    case GroupsError::kNone:
      return "no error";
    case GroupsError::kEmpty:
      return "no joints given";
    case GroupsError::kBadJoint:
      return "expected a joint number 1..6";
    case GroupsError::kBadRange:
      return "range end below its start";
    case GroupsError::kJointRepeated:
      return "joint listed twice";
    case GroupsError::kJointMissing:
      return "joint in no group (every joint 1..6 must be listed)";
    case GroupsError::kEmptyGroup:
      return "empty group";
    case GroupsError::kTooManyGroups:
      return "more than 12 groups";
  }
  return "unknown error";
}

}  // namespace stiffis::calibration
