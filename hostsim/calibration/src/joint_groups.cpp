#include <stiffis/calibration/joint_groups.h>

namespace stiffis::calibration {

namespace {
constexpr int kJoints = static_cast<int>(kinematics::kJointCount);
}  // namespace

std::uint8_t JointGroups::joint_mask(int group) const {
  unsigned mask = 0;
  for (int j = 0; j < kJoints; ++j) {
    if (group_of_joint[static_cast<std::size_t>(j)] == group) mask |= 1u << j;
  }
  return static_cast<std::uint8_t>(mask);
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

}  // namespace

GroupsParse parse_joint_groups(std::string_view text, JointGroups& groups) {
  constexpr std::uint8_t kUnassigned = 0xFF;
  JointGroups parsed;
  parsed.group_of_joint.fill(kUnassigned);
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
        auto& slot = parsed.group_of_joint[static_cast<std::size_t>(joint - 1)];
        if (slot != kUnassigned) return {GroupsError::kJointRepeated, first_pos, joint};
        slot = static_cast<std::uint8_t>(group);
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
  for (int j = 0; j < kJoints; ++j) {
    if (parsed.group_of_joint[static_cast<std::size_t>(j)] == kUnassigned) {
      return {GroupsError::kJointMissing, text.size(), j + 1};
    }
  }
  parsed.group_count = group;
  groups = parsed;
  return {};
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
  }
  return "unknown error";
}

}  // namespace stiffis::calibration
