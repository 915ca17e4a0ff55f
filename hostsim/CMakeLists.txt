# Host-side programs: the `stiffis` CLI for people who edit rule files, the robot simulator
# (`stiffis-hostsim`) and the vcan sandbox. Built only with STIFFIS_PROGRAMS (top-level CMakeLists).
stiffis_find_eigen()  # stiffis_hostsim_core (sim/) uses Eigen directly
add_subdirectory(calibration)  # the host-only joint-stiffness fit, stiffis_calibration
# The figures' one SVG writer (Canvas over SVG text), shared by `stiffis plot`/`surface` and
# `stiffis-hostsim --plot`.
add_library(stiffis_svg_canvas STATIC cli/plot/svg_canvas.cpp cli/plot/colormap.cpp)
target_include_directories(stiffis_svg_canvas PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stiffis_svg_canvas PRIVATE stiffis_warnings)

add_executable(stiffis
  cli/main.cpp cli/cmd_check.cpp cli/cmd_eval.cpp cli/cmd_convert.cpp cli/cmd_surface.cpp
  cli/cmd_kin.cpp cli/cmd_stiffness.cpp cli/cmd_calibrate.cpp cli/cmd_plan.cpp cli/robot_input.cpp
  cli/tool_path.cpp cli/rule_stability.cpp cli/plot/plan_plot.cpp
  cli/args.cpp cli/csv.cpp cli/rule_file.cpp cli/rule_writer.cpp cli/source_excerpt.cpp
  cli/lint/lint.cpp cli/lint/rule_view.cpp cli/lint/term_shape.cpp cli/lint/trend_spec.cpp
  cli/plot/axis_ticks.cpp cli/plot/figure_frame.cpp cli/plot/mf_plot.cpp
  cli/plot/raster_canvas.cpp cli/plot/raster_font.cpp cli/plot/surface_plot.cpp
  cli/plot/units.cpp
  cli/cmd_studio.cpp studio/server/http_message.cpp studio/server/page_files.cpp
  studio/wasm/json_writer.cpp)
target_link_libraries(stiffis PRIVATE stiffis_warnings)
# `stiffis studio`: the page the wasm preset builds and the shipped rules, when the program is
# run from this tree (an installed one looks beside itself first).
set(STIFFIS_STUDIO_DIR ${PROJECT_SOURCE_DIR}/build-wasm/studio CACHE PATH
    "The studio page folder the wasm preset writes (stiffis studio's default --web-root)")
target_include_directories(stiffis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(stiffis PRIVATE
  STIFFIS_STUDIO_WEB_ROOT="${STIFFIS_STUDIO_DIR}"
  STIFFIS_SHIPPED_RULES="${PROJECT_SOURCE_DIR}/rules/ur5e_stability.fcl")
# PNG figures of `stiffis surface`: libpng is the reference PNG codec (Debian libpng-dev, in
# .ci/deps already), small, and keeps zlib/CRC details out of this project.
find_package(PNG REQUIRED)
target_link_libraries(stiffis PRIVATE PNG::PNG)
target_link_libraries(stiffis PRIVATE stiffis_fuzzy stiffis_ruleformat stiffis_text stiffis_kinematics
                      stiffis_stiffness stiffis_calibration stiffis_hostio stiffis_svg_canvas
                      stiffis_loop_base)  # loop_base: the signalfd of `studio`
# `stiffis plan`: the planner, the rule file's stability through the cycle's bindings, hostsim's
# polishing raster and study postures (sim/trajectory.h), and a worker thread per core.
find_package(Threads REQUIRED)
target_link_libraries(stiffis PRIVATE stiffis_planner stiffis_cycle stiffis_hostsim_core
                      Threads::Threads)
add_subdirectory(sim)
