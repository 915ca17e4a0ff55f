#pragma once
// The `stiffis` command-line tool: one function per subcommand, each in its own file.
// Each returns the process exit code: 0 success, 1 errors in the input, 2 usage errors.

namespace stiffis::cli {

int run_check(int argc, char** argv);      ///< parse and lint a rule file (cmd_check.cpp)
int run_eval(int argc, char** argv);       ///< evaluate a rule file (cmd_eval.cpp)
int run_convert(int argc, char** argv);    ///< FCL <-> FIS (cmd_convert.cpp)
int run_surface(int argc, char** argv);    ///< control surface / MF plots (cmd_surface.cpp)
int run_kin(int argc, char** argv);        ///< forward kinematics + Jacobian (cmd_kin.cpp)
int run_stiffness(int argc, char** argv);  ///< stiffness kernel per posture (cmd_stiffness.cpp)
int run_calibrate(int argc, char** argv);  ///< joint stiffness identification (cmd_calibrate.cpp)
int run_studio(int argc, char** argv);     ///< serve the rule editor page (cmd_studio.cpp)

}  // namespace stiffis::cli
