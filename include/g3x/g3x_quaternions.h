/* g3x_quaternions.h -- a module header of libg3x; what it declared (libg3x's quaternions module) is NOT
   covered by illum's layer (docs/g3x.md, "Not covered"). Included for programs that include it
   without using it; the rest of the API comes with g3x.h. */
#include "g3x.h"
