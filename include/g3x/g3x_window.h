/* g3x_window.h -- libg3x's window, main loop and callbacks, on illum (docs/g3x.md). */
#ifndef G3X_WINDOW_H
#define G3X_WINDOW_H

#include "g3x_colors.h"
#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Names the window and sets its drawing area to w x h pixels; sets the camera and light defaults. */
void g3x_InitWindow(char* windname, int w, int h);
/* The callbacks: init (once, after the window exists), ctrl (once, after init), evts (6e: each
   frame before draw), draw (each frame), anim (the idle step, once SPACE starts it), exit (at quit). */
void g3x_SetInitFunction(void (*f)(void));
void g3x_SetCtrlFunction(void (*f)(void));
void g3x_SetEvtsFunction(void (*f)(void));
void g3x_SetDrawFunction(void (*f)(void));
void g3x_SetAnimFunction(void (*f)(void));
void g3x_SetExitFunction(void (*f)(void));
/* Runs the program: a window, or headless when G3X_SNAPSHOT=out.png is set (G3X_FRAMES=N frames,
   default 1, then the drawing area is saved and the program ends). Returns the exit code. */
int g3x_MainStart(void);
/* Calls the exit function and ends the program (exit code 0). */
void g3x_Quit(void);
/* One redraw every F animation steps (default 1); also starts the animation, as in libg3x. */
void g3x_SetRefreshFreq(int F);
/* Background grey level in [0,1] (default 0, black); 6e names g3x_SetBkGdCol/g3x_GetBkGdCol. */
void g3x_SetBkgCol(double bkg);
double g3x_GetBkgCol(void);
void g3x_SetBkGdCol(double bkg);
double g3x_GetBkGdCol(void);
/* The drawing area's size in pixels. */
int g3x_GetPixWidth(void);
int g3x_GetPixHeight(void);
/* Text in the drawing area (6d): the printf-style text with its baseline at window pixel
   (x, y), (0,0) the bottom-left corner, aligned by pos 'l', 'c' or 'r', in colour col; drawn
   unlit over the picture. g3x_SelectFont picks the size in pixels (default 12). */
void g3x_Print(int x, int y, G3Xcolor col, char pos, const char* format, ...);
void g3x_SelectFont(int size);

/* Snapshots of the drawing area named <name>-YYMMDD-HHMM.NN.<ext> (Ctrl+p / Ctrl+j). */
void g3x_AutoSnap_png(void);
void g3x_AutoSnap_jpg(void);

#ifdef __cplusplus
}
#endif
#endif
