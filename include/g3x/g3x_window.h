/* g3x_window.h -- libg3x's window, main loop and callbacks, on illum (docs/g3x.md). */
#ifndef G3X_WINDOW_H
#define G3X_WINDOW_H

#include "g3x_colors.h"
#include "g3x_geom.h"
#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Names the window and sets its drawing area to w x h pixels; sets the camera and light defaults.
 */
void g3x_InitWindow(char* windname, int w, int h);
/* The callbacks: init (once, after the window exists), ctrl (once, after init), evts (6e: each
   frame before draw), draw (each frame), anim (the idle step, once SPACE starts it), exit (at
   quit). */
void g3x_SetInitFunction(void (*f)(void));
void g3x_SetCtrlFunction(void (*f)(void));
void g3x_SetEvtsFunction(void (*f)(void));
void g3x_SetDrawFunction(void (*f)(void));
void g3x_SetAnimFunction(void (*f)(void));
void g3x_SetExitFunction(void (*f)(void));
/* Runs the program: a window, or headless when G3X_SNAPSHOT=out.png is set: init, ctrl, then
   G3X_FRAMES=N times anim + draw (unset or 0: one draw without anim, the picture libg3x opens
   with, its animation starting paused), the drawing area saved, the program ended.
   Returns the exit code. */
int g3x_MainStart(void);
/* Calls the exit function and ends the program (exit code 0). In a window, and during the
   headless anim/draw steps, it returns and the program ends after the current step (headless:
   the last frame drawn is still saved); before them (in init or ctrl) it exits at once. */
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
/* The older form: msg at (x, y), 10 pixels, left aligned. */
void g3x_Write(const char* msg, int x, int y, G3Xcolor col);
/* Text, 6e: size 's', 'm', 'l', 'L' (10, 12, 18, 24 pixels), style 'n' or 'b' (bold), position
   'l', 'c', 'r' (left, centre, right of x); 0 keeps the current value. Default 'm', 'n', 'l'. */
void g3x_SetFontAttributes(char size, char style, char pos);
/* The printf-style text at window pixel (x, y) ((0,0) bottom left; the baseline a few pixels
   below y, as libg3x), with the font attributes, in colour col. */
void g3x_StaticPrint(int x, int y, G3Xcolor col, const char* format, ...);
/* The same in a box: `margin` pixels around the text, filled with bkgcol, a border of
   `borderw` pixels in txtcol. */
void g3x_StaticTextBox(int x, int y, int margin, G3Xcolor txtcol, G3Xcolor bkgcol, int borderw,
                       const char* format, ...);

/* The animation: g3x_Stop pauses it, g3x_Continue starts it (as SPACE), g3x_Running says
   whether it runs. g3x_Refresh / g3x_Show ask for a redraw (every frame is drawn anyway). */
void g3x_Stop(void);
void g3x_Continue(void);
bool g3x_Running(void);
void g3x_Refresh(void);
void g3x_Show(void);
/* Obsolete in libg3x; nothing to do here. */
void g3x_SetAutoDisplay(bool flag);
void g3x_ToggleAutoDisplay(void);
/* 6e: radians per pixel of a left drag (default 0.005). */
double g3x_GetMouseSpeed(void);
void g3x_SetMouseSpeed(double speed);

/* Snapshots of the drawing area named <name>-YYMMDD-HHMM.NN.<ext> (Ctrl+p / Ctrl+j). */
void g3x_AutoSnap_png(void);
void g3x_AutoSnap_jpg(void);
/* A snapshot of the bottom-left w x h pixels of the drawing area, named
   <basename>-YYMMDD-HHMM.NN.<format>; format "png" or "jpg" (libg3x's other formats give a
   message). Returns true once written. */
bool g3x_Snapshot(const char* format, const char* basename, int w, int h);
/* Video is not recorded here: a message, and the animation starts (as libg3x's does). */
void g3x_AutoStartVideo(void);

#ifdef __cplusplus
}
#endif
#endif
