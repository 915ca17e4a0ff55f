#include "observer.h"

namespace stiffis::mcu_test {

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::kExact:
      return "exact";
    case Kind::kStiffness:
      return "stiffness";
    case Kind::kDeformation:
      return "deformation";
    case Kind::kCondition:
      return "condition";
    case Kind::kStability:
      return "stability";
    case Kind::kDecoded:
      return "decoded";
    case Kind::kWireLsb:
      return "wire_lsb";
  }
  return "unknown";
}

}  // namespace stiffis::mcu_test
