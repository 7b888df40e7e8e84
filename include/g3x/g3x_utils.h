/* g3x_utils.h -- a module header of libg3x that course programs include; here everything it
   declared is in g3x.h (see docs/g3x.md for what is covered). */
#include "g3x.h"
