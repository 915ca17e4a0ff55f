// --groups parsing: the accepted forms and every refusal, with the position it names.
#include <stiffis/calibration/joint_groups.h>

#include <gtest/gtest.h>

#include "allocation_counter.h"

namespace stiffis::calibration {
namespace {

TEST(JointGroups, UrTwoSizes) {
  JointGroups groups;
  stiffis::test::AllocationScope scope;
  const GroupsParse parse = parse_joint_groups("1-3,4-6", groups);
  EXPECT_EQ(scope.count(), 0u);
  ASSERT_EQ(parse.error, GroupsError::kNone);
  EXPECT_EQ(groups.group_count, 2);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(groups.group_of_joint[static_cast<std::size_t>(j)], 0);
  for (int j = 3; j < 6; ++j) EXPECT_EQ(groups.group_of_joint[static_cast<std::size_t>(j)], 1);
  EXPECT_EQ(groups.joint_mask(0), 0b000111);
  EXPECT_EQ(groups.joint_mask(1), 0b111000);
}

TEST(JointGroups, PlusJoinsNonContiguousJointsAndBlanksAreIgnored) {
  JointGroups groups;
  ASSERT_EQ(parse_joint_groups(" 1 + 3 , 2 ,4-6 ", groups).error, GroupsError::kNone);
  EXPECT_EQ(groups.group_count, 3);
  EXPECT_EQ(groups.joint_mask(0), 0b000101);
  EXPECT_EQ(groups.joint_mask(1), 0b000010);
  EXPECT_EQ(groups.joint_mask(2), 0b111000);
}

TEST(JointGroups, EachJointAloneIsTheDefault) {
  JointGroups parsed;
  ASSERT_EQ(parse_joint_groups("1,2,3,4,5,6", parsed).error, GroupsError::kNone);
  const JointGroups alone = JointGroups::each_joint_alone();
  EXPECT_EQ(parsed.group_count, 6);
  EXPECT_EQ(parsed.group_of_joint, alone.group_of_joint);
  JointGroups all;
  ASSERT_EQ(parse_joint_groups("1-6", all).error, GroupsError::kNone);
  EXPECT_EQ(all.group_count, 1);
}

struct GroupsRefusal {
  const char* text;
  GroupsError error;
  std::size_t position;
  int joint;
};

TEST(JointGroups, RefusalsNameWhatAndWhere) {
  const GroupsRefusal refusals[] = {
      {"", GroupsError::kEmpty, 0, 0},
      {"  ", GroupsError::kEmpty, 0, 0},
      {"1-3", GroupsError::kJointMissing, 3, 4},
      {"1-3,3-6", GroupsError::kJointRepeated, 4, 3},
      {"4-2,1,5,6", GroupsError::kBadRange, 0, 0},
      {"1-7", GroupsError::kBadJoint, 2, 0},
      {"0-6", GroupsError::kBadJoint, 0, 0},
      {"1-3,,4-6", GroupsError::kEmptyGroup, 4, 0},
      {"1-3,4-6,", GroupsError::kEmptyGroup, 8, 0},
      {"1-3+,4-6", GroupsError::kEmptyGroup, 4, 0},
      {"1-3;4-6", GroupsError::kBadJoint, 3, 0},
      {"a", GroupsError::kBadJoint, 0, 0},
      {"123", GroupsError::kBadJoint, 0, 0},
  };
  for (const GroupsRefusal& r : refusals) {
    JointGroups groups;
    groups.group_count = 42;  // must stay untouched on error
    const GroupsParse parse = parse_joint_groups(r.text, groups);
    EXPECT_EQ(parse.error, r.error) << "'" << r.text << "': " << to_string(parse.error);
    EXPECT_EQ(parse.position, r.position) << "'" << r.text << "'";
    EXPECT_EQ(parse.joint, r.joint) << "'" << r.text << "'";
    EXPECT_EQ(groups.group_count, 42) << "'" << r.text << "'";
    EXPECT_STRNE(to_string(parse.error), "unknown error");
  }
}

}  // namespace
}  // namespace stiffis::calibration
