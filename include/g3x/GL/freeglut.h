/* <GL/freeglut.h> for libg3x programs on illum: on g3x's include path (pkg-config --cflags g3x)
   this header stands for freeglut's, with the GLUT subset that libg3x.so implements. */
#include "../g3x_glut.h"
