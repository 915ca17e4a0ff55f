#pragma once
// Plain-text robot file: any 6R arm in standard DH. Parsed from a caller-owned buffer, no heap,
// no file access (the caller reads the file). Format (one statement per line, '#' starts a
// comment, tokens separated by spaces/tabs, numbers in C locale, e.g. 0.1625, -2.5e-3):
//
//   stiffis-robot 1                 # required first statement: format name and version
//   name ur5e                       # required, [A-Za-z0-9_.-]{1,31}
//   length-unit m                   # required before joints/tool: m | mm
//   angle-unit deg                  # required before joints/tool: rad | deg
//   #     i  a        d       alpha  theta_offset  min   max   stiffness_nm_per_rad
//   joint 1  0        0.1625  90     0             -360  360   3.2e5
//   ...                             # joints 1..6, each exactly once, in order
//   tool  0 0 0.05  0 0 0           # optional: x y z (length unit) roll pitch yaw (angle unit)
//   link 2 beam 0.425 rigid 3.1e5 4.1e5 4.1e5   # optional link compliance, see below
//   end                             # required last statement
//
// Link compliance (optional, each link 1..6 at most once, after the units; a link not given is
// rigid, as in every file written before these keys existed):
//   link i beam L EA GJ EI1 EI2     # cantilever (kinematics::BeamSection): L in length-unit,
//                                   # EA in N, GJ/EI1/EI2 in N m^2, each a number or `rigid`
//   link i row r c_r1 .. c_r6       # explicit 6x6 at frame i's origin in frame i's axes, SI
//                                   # (m/N, m/(N m), rad/(N m)), rows r = 1..6 in order on
//                                   # consecutive statements; symmetric PSD (validated)
//
// The tool rotation is R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes X, then Y, then Z). Joint
// stiffness is always in Nm/rad, regardless of the units chosen. Limits are joint angles
// (what the kernel receives), before the theta offset is added.
// Degrees are converted as (deg / 180) * pi, so 90, 180 and 360 give exactly the doubles pi/2,
// pi and 2 pi of the presets. The parsed model is validated (validate_robot_model) before it is
// returned.
//
// The writer, which formats numbers, is in stiffis::text (stiffis/text/robot_file_writer.h).
// Cost: O(text length) to parse, O(1) to format an error. Memory: no heap, no file access;
// output buffers are caller-owned and never overrun (snprintf semantics). Re-entrant.
// Errors: the first problem, with its line and token (RobotFileError); nothing is thrown.

#include <stiffis/kinematics/robot_model.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace stiffis::kinematics {

/// Longest accepted line, characters (a clear error beyond it, never a truncation).
inline constexpr std::size_t kMaxRobotFileLineLength = 256;
/// Longest token copied into a RobotFileError for the message.
inline constexpr std::size_t kMaxErrorTokenLength = 39;

/// What is wrong with a robot file.
enum class RobotFileErrorCode : std::uint8_t {
  kNone,
  kMissingHeader,         ///< first statement is not `stiffis-robot 1`
  kUnsupportedVersion,    ///< `stiffis-robot N` with N != 1
  kUnknownKeyword,        ///< a statement that is none of the keywords
  kDuplicateStatement,    ///< name/units/tool/end given twice
  kBadName,               ///< empty, too long or with characters outside [A-Za-z0-9_.-]
  kBadUnit,               ///< unit is not m/mm or rad/deg
  kUnitsMissing,          ///< joint/tool before length-unit and angle-unit
  kBadNumber,             ///< a token that is not a finite number
  kWrongFieldCount,       ///< too few or too many fields in a statement
  kJointOutOfOrder,       ///< joint index not the next expected (1..6 in order)
  kMissingJoints,         ///< fewer than six joints before `end`
  kMissingName,           ///< no `name` before `end`
  kMissingEnd,            ///< the buffer ends before `end`
  kTextAfterEnd,          ///< a statement after `end`
  kLineTooLong,           ///< a line longer than kMaxRobotFileLineLength
  kInvalidModel,          ///< parsed, but validate_robot_model() failed (see model_error)
  kBadLinkIndex,          ///< `link` index not 1..6
  kBadLinkForm,           ///< `link i` followed by neither `beam` nor `row`
  kLinkRowOutOfOrder,     ///< a `row` number not the next expected (1..6, consecutive statements)
  kLinkMatrixIncomplete,  ///< a link's matrix has fewer than 6 rows
};

/// First error found: where and what.
struct RobotFileError {
  RobotFileErrorCode code = RobotFileErrorCode::kNone;  ///< kNone on success
  std::uint32_t line = 0;                               ///< 1-based line number, 0 if none
  std::array<char, kMaxErrorTokenLength + 1> token{};   ///< offending token (NUL-terminated)
  ModelCheck model_error{};                             ///< details when kInvalidModel
};

/// Parses `text` into `model`. On error returns false, fills `error` and leaves `model`
/// untouched. O(text length), no heap, re-entrant.
[[nodiscard]] bool parse_robot_file(std::string_view text, RobotModel& model,
                                    RobotFileError& error);

/// Writes "FILE:LINE: <message> '<token>'" into `buffer` (snprintf, always NUL-terminated).
/// Returns the number of characters that the full message needs (as snprintf).
int format_robot_file_error(const RobotFileError& error, std::string_view file_name, char* buffer,
                            std::size_t buffer_size);

}  // namespace stiffis::kinematics
