#include <stiffis/kinematics/robot_file.h>

#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <version>

namespace stiffis::kinematics {
namespace {

// More tokens than any statement takes; extra ones are only counted, so a long line with many
// fields still gets a field-count error rather than a silent truncation.
constexpr std::size_t kMaxTokens = 12;

struct Tokens {
  std::array<std::string_view, kMaxTokens> items{};
  std::size_t count = 0;
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

Tokens tokenize(std::string_view line) {
  Tokens tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i]) && line[i] != '#') ++i;
    if (tokens.count < kMaxTokens)
      tokens.items[tokens.count] = std::string_view(line.data() + start, i - start);
    ++tokens.count;
  }
  return tokens;
}

bool parse_number(std::string_view token, Scalar& value) {
  const char* first = token.data();
  const char* last = first + token.size();
  if (first != last && *first == '+') ++first;  // from_chars does not accept a leading '+'
  Scalar parsed = 0;
#if defined(__cpp_lib_to_chars)
  const auto result = std::from_chars(first, last, parsed);
  if (result.ec != std::errc() || result.ptr != last || !std::isfinite(parsed)) return false;
#else
  // A C++ library without floating-point from_chars (emscripten's libc++ 14): strtod on a
  // NUL-terminated copy (a token is shorter than a line), without the hex form from_chars
  // refuses. Both round correctly, so the double is the same.
  char copy[kMaxRobotFileLineLength + 1];
  const auto length = static_cast<std::size_t>(last - first);
  if (length == 0 || length > kMaxRobotFileLineLength) return false;
  for (std::size_t i = 0; i < length; ++i) {
    if (first[i] == 'x' || first[i] == 'X') return false;
    copy[i] = first[i];
  }
  copy[length] = '\0';
  char* end = nullptr;
  parsed = std::strtod(copy, &end);
  if (end != copy + length || !std::isfinite(parsed)) return false;
#endif
  value = parsed;
  return true;
}

// A rigidity: a finite number or `rigid` (kInfinitelyRigid).
bool parse_rigidity(std::string_view token, Scalar& value) {
  if (token == "rigid") {
    value = kInfinitelyRigid;
    return true;
  }
  return parse_number(token, value);
}

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxRobotNameLength) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

Matrix3 rotation_from_rpy(Scalar roll, Scalar pitch, Scalar yaw) {
  const Scalar cr = std::cos(roll), sr = std::sin(roll);
  const Scalar cp = std::cos(pitch), sp = std::sin(pitch);
  const Scalar cy = std::cos(yaw), sy = std::sin(yaw);
  Matrix3 r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

class Parser {
 public:
  Parser(RobotModel& out, RobotFileError& error) : out_(out), error_(error) {}

  bool run(std::string_view text) {
    std::size_t position = 0;
    std::uint32_t line_number = 0;
    while (position < text.size()) {
      std::size_t end = text.find('\n', position);
      if (end == std::string_view::npos) end = text.size();
      // Views built directly: substr() would pull in its out_of_range path (no exceptions here).
      const std::string_view line(text.data() + position, end - position);
      position = end + 1;
      ++line_number;
      if (line.size() > kMaxRobotFileLineLength) {
        return fail(RobotFileErrorCode::kLineTooLong, line_number,
                    std::string_view(line.data(), 20));
      }
      const Tokens tokens = tokenize(line);
      if (tokens.count == 0) continue;
      if (!statement(tokens, line_number)) return false;
    }
    last_line_ = line_number == 0 ? 1 : line_number;
    if (!have_header_) return fail(RobotFileErrorCode::kMissingHeader, last_line_, {});
    if (matrix_link_ != 0) {
      return fail(RobotFileErrorCode::kLinkMatrixIncomplete, link_lines_[matrix_link_ - 1u], "row");
    }
    if (!have_end_) return fail(RobotFileErrorCode::kMissingEnd, last_line_, {});
    const ModelCheck check = validate_robot_model(model_);
    if (check.error != ModelError::kNone) {
      const bool link = is_link_error(check.error);
      const std::uint32_t line = check.joint >= 1
                                     ? (link ? link_lines_ : joint_lines_)[check.joint - 1u]
                                     : (tool_line_ ? tool_line_ : end_line_);
      fail(RobotFileErrorCode::kInvalidModel, line,
           check.joint >= 1 ? (link ? "link" : "joint") : "tool");
      error_.model_error = check;
      return false;
    }
    out_ = model_;
    return true;
  }

 private:
  bool fail(RobotFileErrorCode code, std::uint32_t line, std::string_view token) {
    error_ = RobotFileError{};
    error_.code = code;
    error_.line = line;
    const std::size_t n = token.size() < kMaxErrorTokenLength ? token.size() : kMaxErrorTokenLength;
    for (std::size_t i = 0; i < n; ++i) error_.token[i] = token[i];
    return false;
  }

  bool numbers(const Tokens& t, std::size_t first, std::size_t count, Scalar* values,
               std::uint32_t line) {
    for (std::size_t i = 0; i < count; ++i) {
      if (!parse_number(t.items[first + i], values[i])) {
        return fail(RobotFileErrorCode::kBadNumber, line, t.items[first + i]);
      }
    }
    return true;
  }

  Scalar angle(Scalar value) const {
    // (deg / 180) * pi keeps 90, 180, 360 exact multiples of the Scalar pi.
    return degrees_ ? (value / 180) * std::numbers::pi_v<Scalar> : value;
  }

  bool statement(const Tokens& t, std::uint32_t line) {
    const std::string_view keyword = t.items[0];
    if (have_end_) return fail(RobotFileErrorCode::kTextAfterEnd, line, keyword);
    if (!have_header_) {
      if (keyword != "stiffis-robot")
        return fail(RobotFileErrorCode::kMissingHeader, line, keyword);
      if (t.count != 2) return fail(RobotFileErrorCode::kWrongFieldCount, line, keyword);
      if (t.items[1] != "1") return fail(RobotFileErrorCode::kUnsupportedVersion, line, t.items[1]);
      have_header_ = true;
      return true;
    }
    // A matrix's six rows are consecutive: anything else before its sixth row is an error there.
    if (matrix_link_ != 0 && !(keyword == "link" && t.count >= 3 && t.items[2] == "row")) {
      return fail(RobotFileErrorCode::kLinkMatrixIncomplete, link_lines_[matrix_link_ - 1u], "row");
    }
    if (keyword == "name") {
      if (have_name_) return fail(RobotFileErrorCode::kDuplicateStatement, line, keyword);
      if (t.count != 2) return fail(RobotFileErrorCode::kWrongFieldCount, line, keyword);
      if (!valid_name(t.items[1])) return fail(RobotFileErrorCode::kBadName, line, t.items[1]);
      model_.set_name(t.items[1]);
      have_name_ = true;
      return true;
    }
    if (keyword == "length-unit" || keyword == "angle-unit") {
      const bool is_length = keyword == "length-unit";
      bool& have = is_length ? have_length_unit_ : have_angle_unit_;
      if (have) return fail(RobotFileErrorCode::kDuplicateStatement, line, keyword);
      if (t.count != 2) return fail(RobotFileErrorCode::kWrongFieldCount, line, keyword);
      const std::string_view unit = t.items[1];
      if (is_length && (unit == "m" || unit == "mm")) {
        length_scale_ = unit == "mm" ? Scalar(1e-3) : Scalar(1);
      } else if (!is_length && (unit == "rad" || unit == "deg")) {
        degrees_ = unit == "deg";
      } else {
        return fail(RobotFileErrorCode::kBadUnit, line, unit);
      }
      have = true;
      return true;
    }
    if (keyword == "joint") return joint(t, line);
    if (keyword == "tool") return tool(t, line);
    if (keyword == "link") return link(t, line);
    if (keyword == "end") {
      if (t.count != 1) return fail(RobotFileErrorCode::kWrongFieldCount, line, keyword);
      if (!have_name_) return fail(RobotFileErrorCode::kMissingName, line, keyword);
      if (joints_seen_ < kJointCount)
        return fail(RobotFileErrorCode::kMissingJoints, line, keyword);
      have_end_ = true;
      end_line_ = line;
      return true;
    }
    return fail(RobotFileErrorCode::kUnknownKeyword, line, keyword);
  }

  bool joint(const Tokens& t, std::uint32_t line) {
    if (!have_length_unit_ || !have_angle_unit_) {
      return fail(RobotFileErrorCode::kUnitsMissing, line, t.items[0]);
    }
    if (t.count != 9) return fail(RobotFileErrorCode::kWrongFieldCount, line, t.items[0]);
    const char expected = static_cast<char>('1' + joints_seen_);
    if (joints_seen_ >= kJointCount || t.items[1].size() != 1 || t.items[1][0] != expected) {
      return fail(RobotFileErrorCode::kJointOutOfOrder, line, t.items[1]);
    }
    Scalar v[7];
    if (!numbers(t, 2, 7, v, line)) return false;
    JointDh& j = model_.joints[joints_seen_];
    j.a_m = v[0] * length_scale_;
    j.d_m = v[1] * length_scale_;
    j.alpha_rad = angle(v[2]);
    j.theta_offset_rad = angle(v[3]);
    j.min_rad = angle(v[4]);
    j.max_rad = angle(v[5]);
    j.stiffness_nm_per_rad = v[6];
    joint_lines_[joints_seen_] = line;
    ++joints_seen_;
    return true;
  }

  bool tool(const Tokens& t, std::uint32_t line) {
    if (model_.has_tool) return fail(RobotFileErrorCode::kDuplicateStatement, line, t.items[0]);
    if (!have_length_unit_ || !have_angle_unit_) {
      return fail(RobotFileErrorCode::kUnitsMissing, line, t.items[0]);
    }
    if (t.count != 7) return fail(RobotFileErrorCode::kWrongFieldCount, line, t.items[0]);
    Scalar v[6];
    if (!numbers(t, 1, 6, v, line)) return false;
    model_.has_tool = true;
    model_.tool.translation_m = Vector3(v[0], v[1], v[2]) * length_scale_;
    model_.tool.rotation = rotation_from_rpy(angle(v[3]), angle(v[4]), angle(v[5]));
    tool_line_ = line;
    return true;
  }

  // `link i beam ...` or one `link i row r ...` of a matrix.
  bool link(const Tokens& t, std::uint32_t line) {
    if (!have_length_unit_ || !have_angle_unit_) {
      return fail(RobotFileErrorCode::kUnitsMissing, line, t.items[0]);
    }
    if (t.count < 3) return fail(RobotFileErrorCode::kWrongFieldCount, line, t.items[0]);
    const std::string_view index = t.items[1];
    if (index.size() != 1 || index[0] < '1' || index[0] > '6') {
      return fail(RobotFileErrorCode::kBadLinkIndex, line, index);
    }
    const auto i = static_cast<std::size_t>(index[0] - '1');
    LinkCompliance& out = model_.links[i];
    const std::string_view form = t.items[2];
    if (form == "beam") {
      if (link_lines_[i] != 0) return fail(RobotFileErrorCode::kDuplicateStatement, line, "link");
      if (t.count != 8) return fail(RobotFileErrorCode::kWrongFieldCount, line, t.items[0]);
      Scalar length = 0;
      if (!numbers(t, 3, 1, &length, line)) return false;
      Scalar rigidity[4];
      for (std::size_t k = 0; k < 4; ++k) {
        if (!parse_rigidity(t.items[4 + k], rigidity[k])) {
          return fail(RobotFileErrorCode::kBadNumber, line, t.items[4 + k]);
        }
      }
      out.kind = LinkComplianceKind::kBeam;
      out.beam =
          BeamSection{length * length_scale_, rigidity[0], rigidity[1], rigidity[2], rigidity[3]};
      link_lines_[i] = line;
      return true;
    }
    if (form != "row") return fail(RobotFileErrorCode::kBadLinkForm, line, form);
    const bool continuing = matrix_link_ == i + 1;
    if (!continuing && link_lines_[i] != 0) {
      return fail(RobotFileErrorCode::kDuplicateStatement, line, "link");
    }
    if (matrix_link_ != 0 && !continuing) {
      return fail(RobotFileErrorCode::kLinkMatrixIncomplete, link_lines_[matrix_link_ - 1u], "row");
    }
    if (t.count != 10) return fail(RobotFileErrorCode::kWrongFieldCount, line, t.items[0]);
    const char expected = static_cast<char>('1' + (continuing ? matrix_rows_ : 0));
    if (t.items[3].size() != 1 || t.items[3][0] != expected) {
      return fail(RobotFileErrorCode::kLinkRowOutOfOrder, line, t.items[3]);
    }
    Scalar row[6];
    if (!numbers(t, 4, 6, row, line)) return false;
    if (!continuing) {
      out.kind = LinkComplianceKind::kMatrix;
      out.matrix.setZero();
      matrix_link_ = i + 1;
      matrix_rows_ = 0;
    }
    for (Eigen::Index c = 0; c < 6; ++c) out.matrix(Eigen::Index(matrix_rows_), c) = row[c];
    link_lines_[i] = line;  // the last row's line: where an invalid matrix is reported
    if (++matrix_rows_ == 6) matrix_link_ = 0;
    return true;
  }

  RobotModel& out_;
  RobotFileError& error_;
  RobotModel model_{};
  bool have_header_ = false;
  bool have_name_ = false;
  bool have_length_unit_ = false;
  bool have_angle_unit_ = false;
  bool have_end_ = false;
  bool degrees_ = false;
  Scalar length_scale_ = 1;
  std::size_t joints_seen_ = 0;
  std::array<std::uint32_t, kJointCount> joint_lines_{};
  std::array<std::uint32_t, kJointCount> link_lines_{};
  std::size_t matrix_link_ = 0;  // 1..6 while that link's matrix rows are being read, else 0
  std::size_t matrix_rows_ = 0;  // rows of matrix_link_ read so far
  std::uint32_t tool_line_ = 0;
  std::uint32_t end_line_ = 0;
  std::uint32_t last_line_ = 0;
};

const char* message(RobotFileErrorCode code) {
  switch (code) {
    case RobotFileErrorCode::kNone:
      return "no error";
    case RobotFileErrorCode::kMissingHeader:
      return "the first statement must be 'stiffis-robot 1'";
    case RobotFileErrorCode::kUnsupportedVersion:
      return "unsupported robot file version";
    case RobotFileErrorCode::kUnknownKeyword:
      return "unknown keyword (stiffis-robot, name, length-unit, angle-unit, joint, tool, link, "
             "end)";
    case RobotFileErrorCode::kDuplicateStatement:
      return "statement given twice";
    case RobotFileErrorCode::kBadName:
      return "robot name must be 1-31 characters from [A-Za-z0-9_.-]";
    case RobotFileErrorCode::kBadUnit:
      return "unknown unit (length-unit m|mm, angle-unit rad|deg)";
    case RobotFileErrorCode::kUnitsMissing:
      return "length-unit and angle-unit must come before";
    case RobotFileErrorCode::kBadNumber:
      return "not a finite number";
    case RobotFileErrorCode::kWrongFieldCount:
      return "wrong number of fields (joint i a d alpha theta_offset min max stiffness_nm_per_rad;"
             " tool x y z roll pitch yaw; link i beam L EA GJ EI1 EI2; link i row r c1..c6;"
             " name/length-unit/angle-unit one value; end none)";
    case RobotFileErrorCode::kJointOutOfOrder:
      return "joint index out of order (joints 1 to 6, each once, in order)";
    case RobotFileErrorCode::kMissingJoints:
      return "fewer than 6 joints before";
    case RobotFileErrorCode::kMissingName:
      return "no 'name' statement before";
    case RobotFileErrorCode::kMissingEnd:
      return "the file ends without an 'end' statement";
    case RobotFileErrorCode::kTextAfterEnd:
      return "statement after 'end'";
    case RobotFileErrorCode::kLineTooLong:
      return "line longer than 256 characters, starting";
    case RobotFileErrorCode::kInvalidModel:
      return "invalid robot model";
    case RobotFileErrorCode::kBadLinkIndex:
      return "link index must be 1..6";
    case RobotFileErrorCode::kBadLinkForm:
      return "expected 'beam' or 'row' after 'link i'";
    case RobotFileErrorCode::kLinkRowOutOfOrder:
      return "link matrix row out of order (rows 1 to 6, in order)";
    case RobotFileErrorCode::kLinkMatrixIncomplete:
      return "link matrix has fewer than 6 rows; its last";
  }
  return "unknown error";
}

}  // namespace

bool parse_robot_file(std::string_view text, RobotModel& model, RobotFileError& error) {
  error = RobotFileError{};
  Parser parser(model, error);
  return parser.run(text);
}

int format_robot_file_error(const RobotFileError& error, std::string_view file_name, char* buffer,
                            std::size_t buffer_size) {
  const int name_length = static_cast<int>(file_name.size());
  const char* token = error.token.data();
  if (error.code == RobotFileErrorCode::kInvalidModel) {
    if (error.model_error.joint >= 1) {
      return std::snprintf(buffer, buffer_size, "%.*s:%" PRIu32 ": %s: %s %u: %s", name_length,
                           file_name.data(), error.line, message(error.code),
                           is_link_error(error.model_error.error) ? "link" : "joint",
                           static_cast<unsigned>(error.model_error.joint),
                           to_string(error.model_error.error));
    }
    return std::snprintf(buffer, buffer_size, "%.*s:%" PRIu32 ": %s: %s", name_length,
                         file_name.data(), error.line, message(error.code),
                         to_string(error.model_error.error));
  }
  if (token[0] == '\0') {
    return std::snprintf(buffer, buffer_size, "%.*s:%" PRIu32 ": %s", name_length, file_name.data(),
                         error.line, message(error.code));
  }
  return std::snprintf(buffer, buffer_size, "%.*s:%" PRIu32 ": %s '%s'", name_length,
                       file_name.data(), error.line, message(error.code), token);
}

}  // namespace stiffis::kinematics
