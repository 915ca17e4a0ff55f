#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {

int System::find_input(std::string_view n) const {
  for (std::size_t i = 0; i < input_count && i < kMaxInputs; ++i) {
    if (inputs[i].name.equals(n)) return static_cast<int>(i);
  }
  return -1;
}

int System::find_output(std::string_view n) const {
  for (std::size_t i = 0; i < output_count && i < kMaxOutputs; ++i) {
    if (outputs[i].name.equals(n)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace stiffis::fuzzy
