#include <stiffis/cycle/input_binding.h>

#include <array>

namespace stiffis::cycle {
namespace {

constexpr std::array<std::string_view, kQuantityCount> kNames = {
    "working_stiffness",     "deformation",      "damping",
    "directional_stiffness", "normal_stiffness", "min_stiffness",
    "max_stiffness",         "condition_number", "manipulability",
};

}  // namespace

std::string_view quantity_name(Quantity q) {
  const auto index = static_cast<std::size_t>(q);
  return index < kNames.size() ? kNames[index] : std::string_view{"?"};
}

std::optional<Quantity> parse_quantity(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Quantity>(i);
  }
  return std::nullopt;
}

std::string_view quantity_list() {
  return "working_stiffness, deformation, damping, directional_stiffness, normal_stiffness, "
         "min_stiffness, max_stiffness, condition_number, manipulability";
}

}  // namespace stiffis::cycle
