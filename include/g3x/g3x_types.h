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

/* pi/2, pi/4 and sqrt(2), as libg3x names them */
#ifndef PI_2
#define PI_2 1.5707963267948966
#endif
#ifndef PI_4
#define PI_4 0.7853981633974483
#endif
#ifndef Racin2
#define Racin2 1.414213562373095
#endif

/* degrees -> radians and back: constants to multiply by, as in every libg3x version
 * (angle * DegToRad), not function-like macros */
#ifndef DegToRad
#define DegToRad 0.0174532925199433
#endif
#ifndef RadToDeg
#define RadToDeg 57.29577951308232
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

/* libg3x's threshold for zero (6d: 1e-20) and its test |x| < ZERO */
#ifndef ZERO
#define ZERO 1.e-20
#endif
#ifndef G3Xiszero
#define G3Xiszero(x) (((x) < ZERO) && ((x) > -ZERO))
#endif

/* libg3x's short unsigned types (guarded as libg3x guards them; glibc's <sys/types.h> may
 * declare the same typedefs, which C11 and C++ accept twice) */
#ifndef _UCHAR_
#define _UCHAR_
typedef unsigned char uchar;
#endif
#ifndef _USHORT_
#define _USHORT_
typedef unsigned short ushort;
#endif
#ifndef _UINT_
#define _UINT_
typedef unsigned int uint;
#endif
#ifndef _ULINT_
#define _ULINT_
typedef unsigned long int ulint;
#endif

#endif /* ILLUM_G3X_TYPES_H */
