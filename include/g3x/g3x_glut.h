/* g3x_glut.h -- the part of GLUT that course programs call, as libg3x.so implements it:
   freeglut 3.4's shapes (the same vertices, normals and triangles), its bitmap fonts (drawn
   with glBitmap at the raster position; glyphs of DejaVu Sans at the fonts' pixel sizes),
   glutGet and a few no-ops (libg3x's loop redraws by itself). The signatures, constants and
   font symbols are freeglut's (freeglut_std.h, freeglut_ext.h), so a program compiled against
   the real <GL/glut.h> links with libg3x.so too. <GL/glut.h> and <GL/freeglut.h> on g3x's
   include path are this header. */
#ifndef G3X_GLUT_H
#define G3X_GLUT_H

#include <GL/gl.h>
#include <GL/glu.h>
#include <stdlib.h> /* as freeglut_std.h (for exit) */

#ifdef __cplusplus
extern "C" {
#endif

/* Included after freeglut's own headers, this one adds nothing (they declare the same); before
   them, it stands for them. */
#ifndef __FREEGLUT_STD_H__
#define __FREEGLUT_STD_H__

/* The special keys (glutSpecialFunc, g3x_SetSpecialKeyAction). */
#define GLUT_KEY_F1 0x0001
#define GLUT_KEY_F2 0x0002
#define GLUT_KEY_F3 0x0003
#define GLUT_KEY_F4 0x0004
#define GLUT_KEY_F5 0x0005
#define GLUT_KEY_F6 0x0006
#define GLUT_KEY_F7 0x0007
#define GLUT_KEY_F8 0x0008
#define GLUT_KEY_F9 0x0009
#define GLUT_KEY_F10 0x000A
#define GLUT_KEY_F11 0x000B
#define GLUT_KEY_F12 0x000C
#define GLUT_KEY_LEFT 0x0064
#define GLUT_KEY_UP 0x0065
#define GLUT_KEY_RIGHT 0x0066
#define GLUT_KEY_DOWN 0x0067
#define GLUT_KEY_PAGE_UP 0x0068
#define GLUT_KEY_PAGE_DOWN 0x0069
#define GLUT_KEY_HOME 0x006A
#define GLUT_KEY_END 0x006B
#define GLUT_KEY_INSERT 0x006C

/* glutGetModifiers' bits. */
#define GLUT_ACTIVE_SHIFT 0x0001
#define GLUT_ACTIVE_CTRL 0x0002
#define GLUT_ACTIVE_ALT 0x0004

/* glutGet's queries that libg3x answers. */
#define GLUT_WINDOW_WIDTH 0x0066
#define GLUT_WINDOW_HEIGHT 0x0067
#define GLUT_SCREEN_WIDTH 0x00C8
#define GLUT_SCREEN_HEIGHT 0x00C9
#define GLUT_ELAPSED_TIME 0x02BC

/* The bitmap fonts, as freeglut defines them on Linux: the addresses of these symbols. */
extern void* glutBitmap9By15;
extern void* glutBitmap8By13;
extern void* glutBitmapTimesRoman10;
extern void* glutBitmapTimesRoman24;
extern void* glutBitmapHelvetica10;
extern void* glutBitmapHelvetica12;
extern void* glutBitmapHelvetica18;
#define GLUT_BITMAP_9_BY_15 ((void*)&glutBitmap9By15)
#define GLUT_BITMAP_8_BY_13 ((void*)&glutBitmap8By13)
#define GLUT_BITMAP_TIMES_ROMAN_10 ((void*)&glutBitmapTimesRoman10)
#define GLUT_BITMAP_TIMES_ROMAN_24 ((void*)&glutBitmapTimesRoman24)
#define GLUT_BITMAP_HELVETICA_10 ((void*)&glutBitmapHelvetica10)
#define GLUT_BITMAP_HELVETICA_12 ((void*)&glutBitmapHelvetica12)
#define GLUT_BITMAP_HELVETICA_18 ((void*)&glutBitmapHelvetica18)

/* No-ops: libg3x's window exists from g3x_MainStart and is redrawn every frame. */
void glutInit(int* pargc, char** argv);
void glutPostRedisplay(void);
void glutPostWindowRedisplay(int window);
void glutSwapBuffers(void);
/* 1, the drawing window; glutSetWindow does nothing. */
int glutGetWindow(void);
void glutSetWindow(int window);
/* GLUT_ELAPSED_TIME: milliseconds since glutInit or the first such query; GLUT_WINDOW_WIDTH/
   HEIGHT and GLUT_SCREEN_WIDTH/HEIGHT: the drawing area's size (g3x_GetPixWidth/Height);
   0 for the other queries. */
int glutGet(GLenum query);
/* 0 (no modifier known). */
int glutGetModifiers(void);

/* One character (1..255, ISO 8859-1) of a bitmap font at the current raster position, in the
   current raster colour; the raster position moves right by its width. */
void glutBitmapCharacter(void* font, int character);
/* A character's advance in pixels (0 outside 1..255 or for an unknown font). */
int glutBitmapWidth(void* font, int character);
/* The widest line of the string ('\n' separates lines), in pixels. */
int glutBitmapLength(void* font, const unsigned char* string);

/* freeglut's shapes, centred on the current origin (cone and cylinder: from z = 0 up to
   `height`), with its vertices, normals, triangle strips and winding. */
void glutWireCube(double size);
void glutSolidCube(double size);
void glutWireSphere(double radius, GLint slices, GLint stacks);
void glutSolidSphere(double radius, GLint slices, GLint stacks);
void glutWireCone(double base, double height, GLint slices, GLint stacks);
void glutSolidCone(double base, double height, GLint slices, GLint stacks);
void glutWireTorus(double innerRadius, double outerRadius, GLint sides, GLint rings);
void glutSolidTorus(double innerRadius, double outerRadius, GLint sides, GLint rings);
void glutWireDodecahedron(void);
void glutSolidDodecahedron(void);
void glutWireOctahedron(void);
void glutSolidOctahedron(void);
void glutWireTetrahedron(void);
void glutSolidTetrahedron(void);
void glutWireIcosahedron(void);
void glutSolidIcosahedron(void);
/* Newell's teapot as freeglut draws it: its Bezier patches evaluated as freeglut does (8 x 8
   points a patch, 10 x 10 for the wire one), Y up, the spout towards +x, y from -0.7875 size
   to 0.7875 size. As freeglut's, its triangles turn clockwise seen from outside. */
void glutWireTeapot(double size);
void glutSolidTeapot(double size);

#endif /* __FREEGLUT_STD_H__ */

#ifndef __FREEGLUT_EXT_H__
#define __FREEGLUT_EXT_H__

/* The string at the current raster position; '\n' goes back to the line's start, one font
   height down. */
void glutBitmapString(void* font, const unsigned char* string);
/* The font's line height in pixels (freeglut's: 14, 16, 14, 29, 14, 16, 23 for 8x13, 9x15,
   Times 10/24, Helvetica 10/12/18). */
int glutBitmapHeight(void* font);

void glutWireRhombicDodecahedron(void);
void glutSolidRhombicDodecahedron(void);
void glutWireSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutSolidSierpinskiSponge(int num_levels, double offset[3], double scale);
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks);
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks);
/* The rest of Newell's teaset, freeglut's: the teacup on its saucer and the teaspoon, at the
   scale of a teapot of the same size. */
void glutWireTeacup(double size);
void glutSolidTeacup(double size);
void glutWireTeaspoon(double size);
void glutSolidTeaspoon(double size);

#endif /* __FREEGLUT_EXT_H__ */

#ifdef __cplusplus
}
#endif

#endif /* G3X_GLUT_H */
