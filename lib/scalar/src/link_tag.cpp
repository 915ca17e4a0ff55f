#include <stiffis/scalar/scalar.h>

// The one definition of this build's tag: an object file compiled for the other scalar
// references the other name, which no archive of this build defines.
extern "C" const char STIFFIS_SCALAR_TAG(STIFFIS_SCALAR) = 0;
