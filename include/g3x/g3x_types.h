/* libg3x compatibility layer (illum): common types and macros of libg3x 6d/6e (g3x_types.h).
 * C99 header, usable from C and C++. Every macro is guarded, so a definition made before this
 * header (for example MIN/MAX from <sys/param.h>, with the same body) wins. */
#ifndef ILLUM_G3X_TYPES_H
#define ILLUM_G3X_TYPES_H

#ifndef __cplusplus
#include <stdbool.h> /* bool, true, false in C99/C11 (libg3x used its own enum); native in C++ */
#endif

/* pi, as a double constant */
#ifndef PI
#define PI 3.14159265358979323846264338327950288
#endif

/* degrees -> radians */
#ifndef DegToRad
#define DegToRad(a) ((a) * (PI / 180.))
#endif

/* radians -> degrees */
#ifndef RadToDeg
#define RadToDeg(a) ((a) * (180. / PI))
#endif

/* square of a (a is evaluated twice) */
#ifndef SQR
#define SQR(a) ((a) * (a))
#endif

/* MIN and MAX keep <sys/param.h>'s exact spelling, so that its definitions are benign
 * redefinitions (the spacing inside a macro body counts). */
/* clang-format off */
/* smaller of a and b (same body as <sys/param.h>, so both headers can be included) */
#ifndef MIN
#define MIN(a,b) (((a)<(b))?(a):(b))
#endif

/* larger of a and b (same body as <sys/param.h>) */
#ifndef MAX
#define MAX(a,b) (((a)>(b))?(a):(b))
#endif
/* clang-format on */

/* smallest of a, b, c */
#ifndef MIN3
#define MIN3(a, b, c) MIN(MIN((a), (b)), (c))
#endif

/* largest of a, b, c */
#ifndef MAX3
#define MAX3(a, b, c) MAX(MAX((a), (b)), (c))
#endif

/* x clamped to [min, max] (argument order as libg3x: min, value, max) */
#ifndef CLIP
#define CLIP(min, x, max) (((x) < (min)) ? (min) : (((x) > (max)) ? (max) : (x)))
#endif

/* true when |x| < 1e-20 (libg3x's test for zero) */
#ifndef G3Xiszero
#define G3Xiszero(x) (((x) < 1.e-20) && ((x) > -1.e-20))
#endif

#endif /* ILLUM_G3X_TYPES_H */
