# The planner: the path DP against brute force (hand-made candidate tables), the objectives, the
# tool-axis search and the path points on real IK and kernel calls, zero heap.
stiffis_add_test(planner_test path_plan_dp_test.cpp tool_axis_search_test.cpp objective_test.cpp
                 path_point_test.cpp LIBS stiffis_planner)
