#pragma once
// The arithmetic type of the whole core: fuzzy, kinematics, stiffness, planner, canproto's
// physical fields, cycle and node all compute in stiffis::Scalar. double by default; float
// (CMake: -DSTIFFIS_SCALAR=float) for an FPU with single precision only, such as the
// Cortex-M4F's, where double would run in software 10-50x slower.
//
// The definition STIFFIS_SCALAR comes from the stiffis_scalar target, PUBLIC (also in the
// installed package), so a CMake consumer gets the archives' scalar. A translation unit compiled
// with another scalar anyway fails to link: each one references stiffis_scalar_is_<type>, which
// only the archive built for that type defines. A link with --gc-sections drops that reference
// with its unused section (GCC for arm-none-eabi ignores `retain`), so there the target's
// definition is the only guard.
//
// Cost: nothing at run time (one pointer per object file, removed by --gc-sections).

#include <type_traits>

#ifndef STIFFIS_SCALAR
#define STIFFIS_SCALAR double
#endif

namespace stiffis {

using Scalar = STIFFIS_SCALAR;  ///< the core's arithmetic type: double (default) or float
static_assert(std::is_same_v<Scalar, double> || std::is_same_v<Scalar, float>,
              "STIFFIS_SCALAR must be double or float");

/// True in the float build: code whose constants or algorithms differ by precision asks this.
inline constexpr bool kSinglePrecision = std::is_same_v<Scalar, float>;

/// A precision-dependent constant: `for_double` in the double build, exactly the value the double
/// code was tuned and tested with, `for_float` in the float build.
[[nodiscard]] constexpr Scalar by_precision(double for_double, float for_float) {
  // Both branches cast: clang checks the discarded one too (-Wdouble-promotion in the double
  // build, -Wimplicit-float-conversion in the float one); each cast is the identity where taken.
  if constexpr (kSinglePrecision) {
    return static_cast<Scalar>(for_float);
  } else {
    return static_cast<Scalar>(for_double);
  }
}

}  // namespace stiffis

#define STIFFIS_SCALAR_TAG_PASTE(type) stiffis_scalar_is_##type
#define STIFFIS_SCALAR_TAG(type) STIFFIS_SCALAR_TAG_PASTE(type)
/// Defined only by the stiffis_scalar archive of this scalar (lib/scalar/src/link_tag.cpp).
extern "C" const char STIFFIS_SCALAR_TAG(STIFFIS_SCALAR);

namespace stiffis::detail {
/// Kept by `used` in every object file that includes this header: its reference to the tag is
/// what makes a scalar mismatch a link error.
[[gnu::used]] static const char* const scalar_link_check = &STIFFIS_SCALAR_TAG(STIFFIS_SCALAR);
}  // namespace stiffis::detail
