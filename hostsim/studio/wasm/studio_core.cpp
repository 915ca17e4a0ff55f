// The C ABI of the studio's WebAssembly core (stiffis_core.wasm), wrapped for the page by
// studio_core.js. One session per module instance: the current System, loaded or edited, and the
// engine workspaces evaluating it. Text comes in through one static buffer (the CLI's rule-file
// limit), numbers through two static double buffers, and every call answers with JSON (numbers
// as %.17g: JSON.parse gives back the very double) in a string that stays valid until the next
// call. Single-threaded (the page's main thread); not re-entrant. Edits are validated by
// fuzzy::validate(), the check every loader ends with, and a refused edit changes nothing.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <stiffis/cycle/input_binding.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/stiffness/kernel.h>
#include <stiffis/text/diagnostic.h>
#include "aggregated_set.h"
#include "hostio/read_file.h"
#include "json_writer.h"
#include "lint/lint.h"
#include "lint/trend_spec.h"
#include "model_json.h"
#include "rule_writer.h"
#include "studio_defaults.h"

namespace stiffis::studio {
namespace {

constexpr std::size_t kTextCapacity = hostio::kRuleFileLimit.max_bytes;  ///< bytes of g_text
constexpr std::size_t kNumberCapacity = std::size_t{1} << 17;  ///< doubles per number buffer
/// The CLI's `--degrees` factor (hostsim/cli/robot_input.cpp): the same product, the same bits.
constexpr double kDegreesToRadians = std::numbers::pi / 180.0;

char g_text[kTextCapacity + 1];
double g_numbers_in[kNumberCapacity];
double g_numbers_out[kNumberCapacity];
std::string g_answer;

/// The current system and what evaluates it. The centroid twins answer the rule viewer's
/// "sampled and exact centroid" whatever the file's own method.
struct Session {
  bool loaded = false;        ///< a system was loaded: every call but load() needs one
  std::string source_text;    ///< the loaded text: write() keeps the units its comments state
  fuzzy::System system{};     ///< the current system, as loaded and edited
  fuzzy::Workspace engine{};  ///< evaluate(): one running workspace, as `stiffis eval --set`
  fuzzy::Workspace batch{};   ///< evaluateMany(), surface(), kernel(): reset per call
  fuzzy::System sampled{};    ///< `system` with its centroid outputs sampled
  fuzzy::System exact{};      ///< `system` with its centroid outputs exact
  fuzzy::Workspace sampled_engine{};                     ///< evaluates `sampled`
  fuzzy::Workspace exact_engine{};                       ///< evaluates `exact`
  std::array<bool, fuzzy::kMaxOutputs> has_centroids{};  ///< false: weighted average output
  bool centroids_valid = false;  ///< both twins validated (else no centroid lines)
};

Session g_session;
fuzzy::System g_candidate{};  // a load or an edit, adopted only when valid

const char* answer(const JsonWriter& json) {
  g_answer = json.text();
  return g_answer.c_str();
}

void write_diagnostic(JsonWriter& json, fuzzy::SourceLocation where, std::string_view severity,
                      std::string_view message) {
  json.begin_object();
  json.key("line").value(static_cast<long long>(where.line));
  json.key("column").value(static_cast<long long>(where.column));
  json.key("severity").value(severity);
  json.key("message").value(message);
  json.end_object();
}

/// {ok:false, diagnostics:[one error]}: the answer of every refused call.
const char* refuse(fuzzy::SourceLocation where, std::string_view message) {
  JsonWriter json;
  json.begin_object().key("ok").value(false).key("diagnostics").begin_array();
  write_diagnostic(json, where, "error", message);
  json.end_array().end_object();
  return answer(json);
}

const char* refuse(std::string_view message) {
  return refuse({}, message);
}

const char* accept() {
  JsonWriter json;
  json.begin_object().key("ok").value(true).key("diagnostics").begin_array().end_array();
  return answer(json.end_object());
}

/// The same System with every centroid-like output set to `method` (sampled or exact), for the
/// rule viewer's two centroid lines; false when that makes it invalid.
bool centroid_twin(const fuzzy::System& s, fuzzy::Defuzzifier method, fuzzy::System& twin,
                   fuzzy::Workspace& engine) {
  twin = s;
  for (std::size_t o = 0; o < twin.output_count; ++o) {
    if (twin.outputs[o].defuzzifier != fuzzy::Defuzzifier::kWeightedAverage) {
      twin.outputs[o].defuzzifier = method;
    }
  }
  fuzzy::Diagnostic ignored;
  if (!fuzzy::validate(twin, ignored)) return false;
  fuzzy::reset(twin, engine);
  return true;
}

void adopt(const fuzzy::System& s) {
  Session& g = g_session;
  g.system = s;
  fuzzy::reset(g.system, g.engine);
  g.centroids_valid =
      centroid_twin(g.system, fuzzy::Defuzzifier::kCentroid, g.sampled, g.sampled_engine) &&
      centroid_twin(g.system, fuzzy::Defuzzifier::kCentroidExact, g.exact, g.exact_engine);
  for (std::size_t o = 0; o < g.system.output_count; ++o) {
    g.has_centroids[o] = g.system.outputs[o].defuzzifier != fuzzy::Defuzzifier::kWeightedAverage;
  }
  g.loaded = true;
}

/// Validate g_candidate (the edited copy) and adopt it, or refuse with validate()'s message at
/// the construct it names.
const char* commit_candidate() {
  fuzzy::Diagnostic error;
  if (!fuzzy::validate(g_candidate, error)) {
    text::render_numbers(error);
    return refuse(error.where, error.message());
  }
  adopt(g_candidate);
  return accept();
}

/// .fis when the first line that is not blank or a `%`/`#` comment opens a `[Section]`, FCL
/// otherwise (a .fis file starts with [System]; FCL with comments or FUNCTION_BLOCK).
ruleformat::RuleFormat sniff_format(std::string_view text) {
  std::size_t at = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") at = 3;  // UTF-8 byte order mark
  while (at < text.size()) {
    const char c = text[at];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++at;
    } else if (c == '%' || c == '#') {
      const std::size_t end = text.find('\n', at);
      at = end == std::string_view::npos ? text.size() : end + 1;
    } else {
      return c == '[' ? ruleformat::RuleFormat::kFis : ruleformat::RuleFormat::kFcl;
    }
  }
  return ruleformat::RuleFormat::kFcl;
}

std::string_view lint_kind(std::string_view check) {
  if (check == "unused-term") return "unused";
  if (check == "coverage-hole") return "coverage";
  if (check == "missing-combination") return "missing";
  return check;  // contradiction, trend, and the others under their check's name
}

void write_findings(const std::vector<cli::Finding>& findings, JsonWriter& json) {
  json.begin_array();
  for (const cli::Finding& f : findings) {
    json.begin_object();
    json.key("kind").value(lint_kind(f.check));
    json.key("check").value(f.check);
    json.key("message").value(f.message);
    json.key("rules").begin_array();
    for (const std::size_t r : f.rules) json.value(static_cast<long long>(r));
    json.end_array();
    json.key("line").value(static_cast<long long>(f.where.line));
    json.key("column").value(static_cast<long long>(f.where.column));
    json.end_object();
  }
  json.end_array();
}

bool valid_variable(int kind, int variable) {
  const fuzzy::System& s = g_candidate;
  return variable >= 0 && (kind == 0 ? variable < s.input_count : variable < s.output_count);
}

std::vector<double> linspace(double lo, double hi, int n) {  // as `stiffis surface`'s grid
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    v[static_cast<std::size_t>(i)] = i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
  }
  return v;
}

bool keeps_last(const fuzzy::System& s) {
  for (std::size_t o = 0; o < s.output_count; ++o) {
    if (s.outputs[o].default_policy == fuzzy::DefaultPolicy::kKeepLast) return true;
  }
  return false;
}

}  // namespace
}  // namespace stiffis::studio

using namespace stiffis;
using namespace stiffis::studio;

extern "C" {

/// Where the caller writes text (UTF-8) before load() / lint() / kernel(); stiffis_text_capacity()
/// bytes.
EMSCRIPTEN_KEEPALIVE char* stiffis_text_buffer() {
  return g_text;
}
/// Bytes the text buffer takes (4 MiB, the CLI's rule-file limit).
EMSCRIPTEN_KEEPALIVE std::size_t stiffis_text_capacity() {
  return kTextCapacity;
}
/// Where the caller writes numbers (evaluate, surface, params, kernel).
EMSCRIPTEN_KEEPALIVE double* stiffis_numbers_in() {
  return g_numbers_in;
}
/// Where evaluate_many() and surface() write their numbers.
EMSCRIPTEN_KEEPALIVE double* stiffis_numbers_out() {
  return g_numbers_out;
}
/// Doubles each number buffer takes.
EMSCRIPTEN_KEEPALIVE std::size_t stiffis_number_capacity() {
  return kNumberCapacity;
}

/// Load the `length` bytes of the text buffer as FCL (format 1), .fis (2) or by its content (0).
/// {ok, diagnostics, model}: on success the lint's warnings (no trends) as diagnostics, and the
/// system becomes the current one; on failure the loader's error at its line and column.
EMSCRIPTEN_KEEPALIVE const char* stiffis_load(std::size_t length, int format) {
  if (length > kTextCapacity) return refuse("the text is larger than the 4 MiB rule-file limit");
  const std::string_view text(g_text, length);
  const ruleformat::RuleFormat chosen = format == 1   ? ruleformat::RuleFormat::kFcl
                                        : format == 2 ? ruleformat::RuleFormat::kFis
                                                      : sniff_format(text);
  fuzzy::Diagnostic error;
  if (!ruleformat::load(chosen, text, g_candidate, error)) {
    text::render_numbers(error);
    return refuse(error.where, error.message());
  }
  adopt(g_candidate);
  g_session.source_text.assign(text);
  JsonWriter json;
  json.begin_object().key("ok").value(true);
  json.key("format").value(chosen == ruleformat::RuleFormat::kFis ? "fis" : "fcl");
  json.key("diagnostics").begin_array();
  for (const cli::Finding& f : cli::lint(g_session.system, {})) {
    write_diagnostic(json, f.where, "warning", f.message + " [" + f.check + "]");
  }
  json.end_array();
  json.key("model");
  write_model(g_session.system, json);
  return answer(json.end_object());
}

/// The current model (see model_json.h), or {ok:false} before any load.
EMSCRIPTEN_KEEPALIVE const char* stiffis_model() {
  if (!g_session.loaded) return refuse("no system loaded");
  JsonWriter json;
  write_model(g_session.system, json);
  return answer(json);
}

/// Rule `rule` concludes term `term` on output `output` (replacing its conclusion there).
EMSCRIPTEN_KEEPALIVE const char* stiffis_set_rule_output(int rule, int term, int output) {
  if (!g_session.loaded) return refuse("no system loaded");
  g_candidate = g_session.system;
  if (rule < 0 || rule >= g_candidate.rule_count) return refuse("no rule with that index");
  if (!valid_variable(1, output)) return refuse("no output with that index");
  fuzzy::Rule& r = g_candidate.rules[static_cast<std::size_t>(rule)];
  const auto& out = g_candidate.outputs[static_cast<std::size_t>(output)];
  if (term < 0 || term >= out.term_count) {
    return refuse(r.where, "output '" + std::string(out.name.view()) + "' has no term " +
                               std::to_string(term));
  }
  for (std::size_t k = 0; k < r.consequent_count; ++k) {
    fuzzy::Consequent& c = r.consequents[k];
    if (c.variable != output) continue;
    c.term = static_cast<std::uint8_t>(term);
    c.negated = false;
    c.hedge = fuzzy::Hedge::kNone;
    return commit_candidate();
  }
  return refuse(r.where,
                "the rule concludes nothing on output '" + std::string(out.name.view()) + "'");
}

/// Term `term` of input (kind 0) or output (kind 1) `variable` takes the `count` parameters in
/// the number buffer (a point list: x0, y0, x1, y1 ..., as many vertices as it has).
EMSCRIPTEN_KEEPALIVE const char* stiffis_set_term_params(int kind, int variable, int term,
                                                         std::size_t count) {
  if (!g_session.loaded) return refuse("no system loaded");
  g_candidate = g_session.system;
  if (!valid_variable(kind, variable)) return refuse("no variable with that index");
  const auto v = static_cast<std::size_t>(variable);
  const std::uint8_t term_count =
      kind == 0 ? g_candidate.inputs[v].term_count : g_candidate.outputs[v].term_count;
  if (term < 0 || term >= term_count) return refuse("no term with that index");
  fuzzy::Term& t = kind == 0 ? g_candidate.inputs[v].terms[static_cast<std::size_t>(term)]
                             : g_candidate.outputs[v].terms[static_cast<std::size_t>(term)];
  const std::size_t wanted = parameter_count(t.mf);
  if (count != wanted) {
    return refuse(t.where, "term '" + std::string(t.name.view()) + "' (" +
                               std::string(shape_name(t.mf.kind)) + ") takes " +
                               std::to_string(wanted) + " parameters, got " +
                               std::to_string(count));
  }
  if (t.mf.kind == fuzzy::MembershipKind::kPointList) {
    for (std::size_t p = 0; p < t.mf.point_count; ++p) {
      g_candidate.points[t.mf.first_point + p] = {g_numbers_in[2 * p], g_numbers_in[2 * p + 1]};
    }
  } else {
    for (std::size_t k = 0; k < count; ++k) t.mf.params[k] = g_numbers_in[k];
  }
  return commit_candidate();
}

/// The range of input (kind 0) or output (kind 1) `variable`.
EMSCRIPTEN_KEEPALIVE const char* stiffis_set_range(int kind, int variable, double min, double max) {
  if (!g_session.loaded) return refuse("no system loaded");
  g_candidate = g_session.system;
  if (!valid_variable(kind, variable)) return refuse("no variable with that index");
  const auto v = static_cast<std::size_t>(variable);
  fuzzy::Range& range = kind == 0 ? g_candidate.inputs[v].range : g_candidate.outputs[v].range;
  range = {min, max};
  return commit_candidate();
}

/// The sample count of output `output`'s sampled defuzzifier.
EMSCRIPTEN_KEEPALIVE const char* stiffis_set_samples(int output, double samples) {
  if (!g_session.loaded) return refuse("no system loaded");
  g_candidate = g_session.system;
  if (!valid_variable(1, output)) return refuse("no output with that index");
  auto& out = g_candidate.outputs[static_cast<std::size_t>(output)];
  if (!(samples >= 2 && samples <= static_cast<double>(fuzzy::kMaxOutputSamples)) ||
      samples != static_cast<double>(static_cast<std::uint32_t>(samples))) {
    return refuse(out.where, "the sample count must be a whole number from 2 to " +
                                 std::to_string(fuzzy::kMaxOutputSamples));
  }
  out.sample_count = static_cast<std::uint32_t>(samples);
  return commit_candidate();
}

/// {ok, text} of the current system as FCL (format 1) or .fis (2), by `stiffis convert`'s
/// writer; {ok:false, diagnostics} when the format cannot express it.
EMSCRIPTEN_KEEPALIVE const char* stiffis_write(int format) {
  if (!g_session.loaded) return refuse("no system loaded");
  const ruleformat::RuleFormat f =
      format == 2 ? ruleformat::RuleFormat::kFis : ruleformat::RuleFormat::kFcl;
  std::string text;
  fuzzy::Diagnostic error;
  if (!cli::write_rule_text(g_session.source_text, g_session.system, f, text, error)) {
    text::render_numbers(error);
    return refuse(error.where, error.message());
  }
  JsonWriter json;
  json.begin_object().key("ok").value(true).key("text").value(text);
  return answer(json.end_object());
}

/// Evaluate the inputs in the number buffer (one per input) with the running workspace, with
/// the rule viewer's explanation (see studio_core.js).
EMSCRIPTEN_KEEPALIVE const char* stiffis_evaluate(std::size_t count) {
  Session& g = g_session;
  if (!g.loaded) return refuse("no system loaded");
  const fuzzy::System& s = g.system;
  if (count != s.input_count) {
    return refuse("evaluate needs " + std::to_string(s.input_count) + " inputs, got " +
                  std::to_string(count));
  }
  const std::span<const fuzzy::Scalar> in(g_numbers_in, count);
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> out{};
  const std::span<fuzzy::Scalar> outputs(out.data(), s.output_count);
  if (fuzzy::evaluate(s, g.engine, in, outputs) != fuzzy::EvalStatus::kOk) {
    return refuse("an input is not a finite number");
  }
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> sampled{};
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> exact{};
  const bool centroids =
      g.centroids_valid &&
      fuzzy::evaluate(g.sampled, g.sampled_engine, in,
                      std::span<fuzzy::Scalar>(sampled.data(), s.output_count)) ==
          fuzzy::EvalStatus::kOk &&
      fuzzy::evaluate(g.exact, g.exact_engine, in,
                      std::span<fuzzy::Scalar>(exact.data(), s.output_count)) ==
          fuzzy::EvalStatus::kOk;
  const fuzzy::EvalReport& report = g.engine.report();
  JsonWriter json;
  json.begin_object().key("ok").value(true);
  json.key("outputs").numbers(std::span<const double>(out.data(), s.output_count));
  json.key("explain").begin_object();
  json.key("memberships").begin_array();
  for (std::size_t i = 0; i < s.input_count; ++i) {
    json.numbers(
        std::span<const double>(report.input_membership[i].data(), s.inputs[i].term_count));
  }
  json.end_array();
  json.key("clamped").begin_array();
  for (std::size_t i = 0; i < s.input_count; ++i) {
    json.value((report.input_flags[i] & fuzzy::kInputClamped) != 0);
  }
  json.end_array();
  json.key("rules").begin_array();
  for (std::size_t r = 0; r < s.rule_count; ++r) {
    json.begin_object().key("index").value(static_cast<long long>(r));
    json.key("strength").value(static_cast<double>(report.rule_strength[r])).end_object();
  }
  json.end_array();
  json.key("activations").begin_array();
  for (std::size_t o = 0; o < s.output_count; ++o) {
    json.numbers(
        std::span<const double>(report.term_activation[o].data(), s.outputs[o].term_count));
  }
  json.end_array();
  json.key("aggregated").begin_array();
  for (std::size_t o = 0; o < s.output_count; ++o) {
    const std::vector<double> xs = output_samples(s.outputs[o]);
    json.begin_object().key("x").numbers(xs);
    json.key("y").numbers(aggregated_set(s, report, o, xs)).end_object();
  }
  json.end_array();
  const auto write_centroids = [&](std::string_view name, const auto& values) {
    json.key(name).begin_array();
    for (std::size_t o = 0; o < s.output_count; ++o) {
      if (centroids && g.has_centroids[o]) {
        json.value(static_cast<double>(values[o]));
      } else {
        json.null();  // a weighted-average output has no centroid
      }
    }
    json.end_array();
  };
  write_centroids("sampledCentroid", sampled);
  write_centroids("exactCentroid", exact);
  json.key("noRuleFired").begin_array();
  for (std::size_t o = 0; o < s.output_count; ++o) {
    json.value((report.output_flags[o] & (fuzzy::kOutputNoRuleFired | fuzzy::kOutputZeroArea)) !=
               0);
  }
  json.end_array();
  json.end_object();
  return answer(json.end_object());
}

/// Evaluate `count` input rows from the number buffer (row-major, one value per input) into
/// the output buffer (row-major, one value per output) with a workspace reset first, as one
/// `stiffis eval` run over CSV rows; a refused row (not finite) gives NaN outputs.
EMSCRIPTEN_KEEPALIVE const char* stiffis_evaluate_many(std::size_t count) {
  Session& g = g_session;
  if (!g.loaded) return refuse("no system loaded");
  const fuzzy::System& s = g.system;
  const std::size_t n_in = s.input_count;
  const std::size_t n_out = s.output_count;
  if (count * n_in > kNumberCapacity || count * n_out > kNumberCapacity) {
    return refuse("more rows than the number buffers take in one call");
  }
  fuzzy::reset(s, g.batch);
  for (std::size_t row = 0; row < count; ++row) {
    const std::span<const fuzzy::Scalar> in(g_numbers_in + row * n_in, n_in);
    const std::span<fuzzy::Scalar> out(g_numbers_out + row * n_out, n_out);
    if (fuzzy::evaluate(s, g.batch, in, out) != fuzzy::EvalStatus::kOk) {
      std::fill(out.begin(), out.end(), std::numeric_limits<double>::quiet_NaN());
    }
  }
  return accept();
}

/// Output `output` over inputs `x_input` (nx points across its range) and `y_input` (ny), the
/// other inputs at the values in the number buffer (one per input); z row-major into the output
/// buffer, z[j * nx + i] at (x[i], y[j]). The grid and every point's value are `stiffis
/// surface`'s (a reset per point only when an output keeps its last value: otherwise a reset
/// changes nothing). {ok, x, y}.
EMSCRIPTEN_KEEPALIVE const char* stiffis_surface(int output, int x_input, int y_input, int nx,
                                                 int ny) {
  Session& g = g_session;
  if (!g.loaded) return refuse("no system loaded");
  const fuzzy::System& s = g.system;
  if (output < 0 || output >= s.output_count) return refuse("no output with that index");
  if (x_input < 0 || x_input >= s.input_count || y_input < 0 || y_input >= s.input_count ||
      x_input == y_input) {
    return refuse("x and y must be two different inputs");
  }
  if (nx < 2 || ny < 2 ||
      static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) > kNumberCapacity) {
    return refuse("the grid needs 2 or more points per axis and at most 131072 in all");
  }
  const auto& xin = s.inputs[static_cast<std::size_t>(x_input)];
  const auto& yin = s.inputs[static_cast<std::size_t>(y_input)];
  const std::vector<double> xs =
      linspace(static_cast<double>(xin.range.min), static_cast<double>(xin.range.max), nx);
  const std::vector<double> ys =
      linspace(static_cast<double>(yin.range.min), static_cast<double>(yin.range.max), ny);
  std::array<fuzzy::Scalar, fuzzy::kMaxInputs> in{};
  std::copy(g_numbers_in, g_numbers_in + s.input_count, in.begin());
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> out{};
  const bool reset_each = keeps_last(s);
  fuzzy::reset(s, g.batch);
  std::size_t k = 0;
  for (const double y : ys) {
    for (const double x : xs) {
      in[static_cast<std::size_t>(x_input)] = x;
      in[static_cast<std::size_t>(y_input)] = y;
      if (reset_each) fuzzy::reset(s, g.batch);
      const bool ok =
          fuzzy::evaluate(s, g.batch, std::span(in.data(), s.input_count),
                          std::span(out.data(), s.output_count)) == fuzzy::EvalStatus::kOk;
      g_numbers_out[k++] =
          ok ? out[static_cast<std::size_t>(output)] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  JsonWriter json;
  json.begin_object().key("ok").value(true).key("x").numbers(xs).key("y").numbers(ys);
  return answer(json.end_object());
}

/// The lint of `stiffis check` on the current system, with the trends of the `length` bytes of
/// the text buffer (specs as --trends takes them, separated by blanks or ';'; empty: none).
EMSCRIPTEN_KEEPALIVE const char* stiffis_lint(std::size_t length) {
  if (!g_session.loaded) return refuse("no system loaded");
  if (length > kTextCapacity) return refuse("the trends text is too long");
  cli::LintOptions options;
  std::string_view rest(g_text, length);
  while (!rest.empty()) {
    const std::size_t start = rest.find_first_not_of(" \t\r\n;");
    if (start == std::string_view::npos) break;
    rest.remove_prefix(start);
    const std::size_t end = std::min(rest.find_first_of(" \t\r\n;"), rest.size());
    std::string error;
    if (!cli::parse_trends(rest.substr(0, end), g_session.system, options.trends, error)) {
      return refuse("trends " + error);
    }
    rest.remove_prefix(end);
  }
  JsonWriter json;
  json.begin_object().key("ok").value(true).key("findings");
  write_findings(cli::lint(g_session.system, options), json);
  return answer(json.end_object());
}

/// The kernel for one posture: the robot is the `length` bytes of the text buffer, a UR preset
/// name or a robot file's text; the number buffer holds q1..q6 (deg), then, when `has_force`,
/// the force (N, base frame), then, when `has_damping`, the damping ratio (the shipped config's
/// load and damping otherwise). The FIS inputs are bound as the shipped config binds them
/// (cycle::quantity_value, as the firmware), and evaluated on the current system when all are.
EMSCRIPTEN_KEEPALIVE const char* stiffis_kernel(std::size_t length, int has_force,
                                                int has_damping) {
  if (length > kTextCapacity) return refuse("the robot text is too long");
  const std::string_view robot_text(g_text, length);
  kinematics::RobotModel robot{};
  if (const kinematics::RobotModel* preset = kinematics::find_ur_preset(robot_text)) {
    robot = *preset;
  } else {
    kinematics::RobotFileError error{};
    if (!kinematics::parse_robot_file(robot_text, robot, error)) {
      char message[256];
      (void)kinematics::format_robot_file_error(error, "robot", message, sizeof message);
      return refuse(std::string(message) + " (or a preset: " + kinematics::ur_preset_names() + ")");
    }
  }
  const double* force = has_force ? g_numbers_in + 6 : kDefaultLoadN.data();
  const double damping = has_damping ? g_numbers_in[has_force ? 9 : 6] : kDefaultDampingRatio;
  stiffness::Settings settings;
  settings.working_wrench << force[0], force[1], force[2], 0, 0, 0;
  settings.surface_normal = stiffness::Vector3(kDefaultSurfaceNormal[0], kDefaultSurfaceNormal[1],
                                               kDefaultSurfaceNormal[2]);
  static stiffness::Model model;  // static: large, and the module is single-threaded
  const stiffness::ModelStatus status = stiffness::prepare_model(robot, settings, model);
  if (status.robot.error != kinematics::ModelError::kNone) {
    return refuse(std::string("robot: ") + kinematics::to_string(status.robot.error));
  }
  if (!status.settings_valid) {
    return refuse(std::string("load: ") + stiffness::to_string(status.settings_error));
  }
  kinematics::JointVector q_rad;
  for (std::size_t j = 0; j < kinematics::kJointCount; ++j) {
    q_rad[static_cast<Eigen::Index>(j)] = g_numbers_in[j] * kDegreesToRadians;
  }
  stiffness::Workspace ws;
  static stiffness::Output k;
  const stiffness::Status computed = stiffness::compute(model, ws, q_rad, k);
  if (computed == stiffness::Status::kRejectedNotFinite ||
      computed == stiffness::Status::kRejectedOutOfLimits) {
    return refuse(std::string(stiffness::to_string(computed)) + " (joint " +
                  std::to_string(ws.last_rejected_joint) + ")");
  }
  JsonWriter json;
  json.begin_object().key("ok").value(true);
  json.key("status").value(stiffness::to_string(computed));
  json.key("deflectionMm").value(static_cast<double>(k.deflection_mm));
  json.key("workingStiffnessNPerMm").value(static_cast<double>(k.working_stiffness_n_per_mm));
  json.key("normalStiffnessNPerMm").value(static_cast<double>(k.normal_stiffness_n_per_mm));
  json.key("minStiffnessNPerMm").value(static_cast<double>(k.min_stiffness_n_per_mm));
  json.key("maxStiffnessNPerMm").value(static_cast<double>(k.max_stiffness_n_per_mm));
  json.key("conditionNumber").value(static_cast<double>(k.condition_number));
  json.key("manipulability").value(static_cast<double>(k.manipulability));
  json.key("flags").value(static_cast<long long>(k.flags));
  json.key("nearSingular").value((k.flags & stiffness::kFlagNearSingular) != 0);
  // Each input of the current system gets the quantity the shipped config binds it to.
  const Session& g = g_session;
  std::array<fuzzy::Scalar, fuzzy::kMaxInputs> inputs{};
  bool all_bound = g.loaded;
  json.key("fisInputs").begin_array();
  for (std::size_t i = 0; g.loaded && i < g.system.input_count; ++i) {
    const DefaultBinding* found = nullptr;
    for (const DefaultBinding& b : kDefaultBindings) {
      if (g.system.inputs[i].name.equals(b.input)) found = &b;
    }
    const auto quantity = found ? cycle::parse_quantity(found->quantity) : std::nullopt;
    if (!quantity) {
      all_bound = false;
      json.null();
      continue;
    }
    inputs[i] = static_cast<fuzzy::Scalar>(cycle::quantity_value(*quantity, k, damping));
    json.value(static_cast<double>(inputs[i]));
  }
  json.end_array();
  json.key("fisOutputs").begin_array();
  if (all_bound) {
    fuzzy::Workspace& engine = g_session.batch;
    fuzzy::reset(g.system, engine);
    std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> out{};
    if (fuzzy::evaluate(g.system, engine, std::span(inputs.data(), g.system.input_count),
                        std::span(out.data(), g.system.output_count)) == fuzzy::EvalStatus::kOk) {
      for (std::size_t o = 0; o < g.system.output_count; ++o) {
        json.value(static_cast<double>(out[o]));
      }
    }
  }
  json.end_array();
  return answer(json.end_object());
}

/// [{name, qDeg}] of the study's five postures (hostsim/trajectories/study_postures.csv).
EMSCRIPTEN_KEEPALIVE const char* stiffis_study_postures() {
  JsonWriter json;
  json.begin_array();
  for (const StudyPosture& p : kStudyPostures) {
    json.begin_object().key("name").value(p.name).key("qDeg").numbers(p.q_deg).end_object();
  }
  return answer(json.end_array());
}

}  // extern "C"
