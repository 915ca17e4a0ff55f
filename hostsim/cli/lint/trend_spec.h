#pragma once
// The `--trends` declaration of `stiffis check`: which way each output should move as an input
// rises, e.g. "stability:+stiffness,-deformation,-damping" (stability rises with stiffness and
// falls as deformation and damping rise). Inputs not named have no declared trend.

#include <string>
#include <string_view>
#include <vector>

#include <stiffis/fuzzy/system.h>

namespace stiffis::cli {

/// One declared monotonic trend.
struct Trend {
  int output = 0;  ///< output index in the System
  int input = 0;   ///< input index in the System
  int sign = +1;   ///< +1: output rises with the input; -1: output falls as the input rises
};

/// Parse "OUTPUT:+IN,-IN,..." against `system` (names case-insensitive) and append its trends
/// to `trends`. False, `trends` unchanged and `error` naming the spec and the bad part (unknown
/// output/input, missing sign, empty list, input declared twice), e.g. "'x:+y': no output named
/// 'x'". No exceptions: the studio's WebAssembly core is built without them.
[[nodiscard]] bool parse_trends(std::string_view spec, const fuzzy::System& system,
                                std::vector<Trend>& trends, std::string& error);

}  // namespace stiffis::cli
