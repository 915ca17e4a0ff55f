#include "tolerances.h"

#include <cmath>

namespace stiffis::mcu_test {

double error_of(Kind kind, double got, double want) {
  const double difference = std::fabs(got - want);
  switch (kind) {
    case Kind::kStiffness:
    case Kind::kDeformation:
    case Kind::kDecoded:
      return std::fabs(want) > 1e-30 ? difference / std::fabs(want) : difference;
    case Kind::kCondition:  // kappa >= 1 by its definition: no division by zero
      return difference / (want * want);
    case Kind::kStability:
      return difference / kStabilityRange;
    case Kind::kExact:
    case Kind::kWireLsb:
      return difference;
  }
  return difference;
}

}  // namespace stiffis::mcu_test
