# The node: what a controller on the bus does with its frames, portable (no OS calls, no heap,
# no exceptions): the sample assembler, the receive cycle, the supervision state machine, the
# mapping of a cycle::Result to protocol messages and the ADVICE posture hint (stiffis::planner's
# tool-axis search). The clock, the frame sink, the rule source and the log are interfaces the
# driver implements (firmware/ on Linux, a test with fakes).
stiffis_add_core_library(node
  src/sample_assembler.cpp
  src/answer.cpp
  src/advice.cpp
  src/receive_cycle.cpp
  src/supervisor.cpp
)
target_link_libraries(stiffis_node PUBLIC stiffis_cycle stiffis_canproto stiffis_kinematics
                      stiffis_planner)
