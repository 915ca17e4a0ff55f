#include "trend_spec.h"

namespace stiffis::cli {

bool parse_trends(std::string_view spec, const fuzzy::System& system, std::vector<Trend>& trends,
                  std::string& error) {
  const auto fail = [&](const std::string& what) {
    // Built in a local with append() only: GCC 12 reports a false -Wrestrict otherwise.
    std::string message("'");
    message.append(spec).append("': ").append(what);
    error = std::move(message);
    return false;
  };
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) return fail("expected OUTPUT:+INPUT,-INPUT,...");
  const std::string output_name(spec.substr(0, colon));
  const int output = system.find_output(output_name);
  if (output < 0) return fail("no output named '" + output_name + "'");
  std::vector<Trend> parsed;
  std::string_view rest = spec.substr(colon + 1);
  if (rest.empty()) return fail("no inputs after ':'");
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    if (item.size() < 2 || (item[0] != '+' && item[0] != '-')) {
      return fail("expected +INPUT or -INPUT, got '" + std::string(item) + "'");
    }
    const std::string input_name(item.substr(1));
    const int input = system.find_input(input_name);
    if (input < 0) return fail("no input named '" + input_name + "'");
    for (const Trend& t : parsed) {
      if (t.input == input) return fail("input '" + input_name + "' given twice");
    }
    parsed.push_back({output, input, item[0] == '+' ? +1 : -1});
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  trends.insert(trends.end(), parsed.begin(), parsed.end());
  return true;
}

}  // namespace stiffis::cli
