/* g3x.h -- the libg3x API on illum: a course's libg3x programs build and run unchanged,
   with a window or headless (G3X_SNAPSHOT=out.png G3X_FRAMES=N), and can switch to the
   course's own illumination model (G3X_MODEL=course, or the m key). docs/g3x.md. */
#ifndef G3X_H
#define G3X_H

/* As libg3x's headers: GNU extensions in C (M_PI, strdup, ...) when g3x.h comes first. */
#if !defined(__cplusplus) && !defined(_GNU_SOURCE)
#define _GNU_SOURCE
#endif

#include <GL/gl.h>
#include <GL/glu.h>
#include "g3x_glut.h"
/* The standard headers libg3x's g3x.h includes, which its programs rely on. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <sys/times.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "g3x_camlight.h"
#include "g3x_colors.h"
#include "g3x_control.h"
#include "g3x_draw.h"
#include "g3x_geom.h"
#include "g3x_material.h"
#include "g3x_pnm.h"
#include "g3x_quaternions.h"
#include "g3x_tools.h"
#include "g3x_transfo.h"
#include "g3x_types.h"
#include "g3x_window.h"

#ifdef __cplusplus
extern "C" {
#endif
/* glEnable/glDisable pass through these so that the course model (G3X_MODEL=course) knows
   when the program switches the light off to draw lines. */
void g3x_glEnable(GLenum cap);
void g3x_glDisable(GLenum cap);
#ifdef __cplusplus
}
#endif
#ifndef G3X_NO_GL_WRAPPERS
#define glEnable(cap) g3x_glEnable(cap)
#define glDisable(cap) g3x_glDisable(cap)
#endif

#endif
