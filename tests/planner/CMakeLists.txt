# The planner: the path DP against brute force (hand-made candidate tables), the objectives, the
# tool-axis search and the path points on real IK and kernel calls, zero heap.
stiffis_add_test(planner_path_plan_dp_test path_plan_dp_test.cpp LIBS stiffis_planner)
stiffis_add_test(planner_tool_axis_search_test tool_axis_search_test.cpp LIBS stiffis_planner)
stiffis_add_test(planner_objective_test objective_test.cpp LIBS stiffis_planner)
stiffis_add_test(planner_path_point_test path_point_test.cpp LIBS stiffis_planner)
