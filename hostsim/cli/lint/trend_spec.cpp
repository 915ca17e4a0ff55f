#include "trend_spec.h"

#include <string>

#include "../args.h"

namespace stiffis::cli {

std::vector<Trend> parse_trends(std::string_view spec, const fuzzy::System& system) {
  const std::string where = "--trends '" + std::string(spec) + "'";
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) {
    throw UsageError(where + ": expected OUTPUT:+INPUT,-INPUT,...");
  }
  const std::string output_name(spec.substr(0, colon));
  const int output = system.find_output(output_name);
  if (output < 0) throw UsageError(where + ": no output named '" + output_name + "'");
  std::vector<Trend> trends;
  std::string_view rest = spec.substr(colon + 1);
  if (rest.empty()) throw UsageError(where + ": no inputs after ':'");
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    if (item.size() < 2 || (item[0] != '+' && item[0] != '-')) {
      throw UsageError(where + ": expected +INPUT or -INPUT, got '" + std::string(item) + "'");
    }
    const std::string input_name(item.substr(1));
    const int input = system.find_input(input_name);
    if (input < 0) throw UsageError(where + ": no input named '" + input_name + "'");
    for (const Trend& t : trends) {
      if (t.input == input) throw UsageError(where + ": input '" + input_name + "' given twice");
    }
    trends.push_back({output, input, item[0] == '+' ? +1 : -1});
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return trends;
}

}  // namespace stiffis::cli
