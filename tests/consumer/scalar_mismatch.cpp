// A consumer's translation unit: compiled with some STIFFIS_SCALAR and linked against a
// stiffis_scalar archive, it links only when the two agree (the tag of stiffis/scalar/scalar.h).
#include <stiffis/scalar/scalar.h>

int main() {
  return sizeof(stiffis::Scalar) == 0 ? 1 : 0;
}
