# The stiffness-optimal posture planner: objectives, the in-loop tool-axis search and the path
# dynamic programme. No heap (the path planner works in caller-provided spans), no OS calls.
stiffis_add_core_library(planner
  src/objective.cpp
  src/rotated_candidate.cpp
  src/tool_axis_search.cpp
  src/path_plan.cpp
)
target_link_libraries(stiffis_planner PUBLIC stiffis_stiffness stiffis_kinematics)
