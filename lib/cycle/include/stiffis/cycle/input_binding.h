#pragma once
// Which kernel quantity feeds which fuzzy input. The rule file names its inputs freely; the
// firmware config binds each of them to one of these quantities (the shipped rules: stiffness =
// working stiffness, deformation = |dp|, damping = the latched PROCESS value).
//
// Cost: O(kQuantityCount) per parse, O(1) otherwise. Memory: static strings, no heap. Errors:
// parse_quantity() returns nullopt for an unknown spelling. Re-entrant.

#include <cstdint>
#include <optional>
#include <string_view>

namespace stiffis::cycle {

/// A per-sample number the cycle can hand to the fuzzy engine. Units are fixed per quantity.
enum class Quantity : std::uint8_t {
  kWorkingStiffness,      ///< |F| / |dp| for the working load, N/mm (the study's k)
  kDeformation,           ///< |dp|, translational deflection under the working load, mm
  kDamping,               ///< latched damping ratio (PROCESS frame or config default), 1
  kDirectionalStiffness,  ///< 1 / (u^T C_t u), u = F / |F|, N/mm
  kNormalStiffness,       ///< 1 / (n^T C_t n) along the configured surface normal, N/mm
  kMinStiffness,          ///< smallest translational stiffness (eigenvalue of K_t), N/mm
  kMaxStiffness,          ///< largest translational stiffness, N/mm
  kConditionNumber,       ///< Frobenius condition number of C_t, 1
  kManipulability,        ///< Yoshikawa manipulability of the translational Jacobian, m^3
};

inline constexpr std::uint8_t kQuantityCount = 9;  ///< number of Quantity values

/// The config-file spelling of `q`, e.g. "working_stiffness".
[[nodiscard]] std::string_view quantity_name(Quantity q);

/// Parse a config-file spelling (exact, lower case); nullopt when unknown.
[[nodiscard]] std::optional<Quantity> parse_quantity(std::string_view name);

/// All spellings separated by ", " (for error messages and --help).
[[nodiscard]] std::string_view quantity_list();

}  // namespace stiffis::cycle
