/* g3x_control.h -- libg3x's controls bound to the program's variables, and key actions. */
#ifndef G3X_CONTROL_H
#define G3X_CONTROL_H

#include "g3x_colors.h"
#include "g3x_geom.h"
#include "g3x_glut.h" /* GLUT_KEY_*: the special keys */
#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Scrollbars bound to a double or an int in [min, max] (horizontal: bottom strip; vertical:
   right strip); mf is libg3x's cursor exponent (value = min + cursor^mf·(max − min)). Return
   an id, or -1 on misuse (message on stderr). */
int g3x_CreateScrollh_d(const char* name, double* prm, double min, double max, double mf,
                        const char* info);
int g3x_CreateScrollh_i(const char* name, int* prm, int min, int max, double mf, const char* info);
int g3x_CreateScrollv_d(const char* name, double* prm, double min, double max, double mf,
                        const char* info);
int g3x_CreateScrollv_i(const char* name, int* prm, int min, int max, double mf, const char* info);
/* An anonymous scrollbar: a cursor in [0, 1] starting at `init`, read with
   g3x_GetScrollCursor (6d declares the vertical one only; both exist here). */
int g3x_CreateAnonymousScrollh(const char* name, double init, const char* info);
int g3x_CreateAnonymousScrollv(const char* name, double init, const char* info);
/* The cursor of scrollbar `id` in [0, 1] (value = min + cursor^mf (max - min)); 0 and a
   message for an unknown id. */
double g3x_GetScrollCursor(int id);
/* The colour of scrollbar `id`'s cursor. */
void g3x_SetScrollColor(int id, G3Xcolor col);
/* libg3x's scrollbar width in pixels, kept in [3, 12] (the widgets keep their own size). */
void g3x_SetScrollWidth(int width);
/* A switch toggling *flag. */
bool g3x_CreateSwitch(const char* txt, bool* flag, const char* info);
/* A button; g3x_GetButton() is the id of the button pressed since the last call, or -1. */
int g3x_CreateButton(const char* text, const char* info);
int g3x_GetButton(void);
/* A one-shot action run when its button is pressed. */
bool g3x_CreatePopUp(const char* name, void (*action)(void), const char* info);
/* The number of the switch / pop-up used since the last call (in creation order from 0), or -1. */
int g3x_GetSwitch(void);
int g3x_GetPopUp(void);
/* A key calling `action`, listed with `info` in the ? help; false for a key libg3x reserves
   (ESC, SPACE, TAB, ?, x/X, y/Y, z/Z) or one already taken. */
bool g3x_SetKeyAction(char key, void (*action)(void), const char* info);

/* libg3x's key codes (g3x_control.h, 6e) and its names of the special keys. */
#define KEY_ESCAPE 27 /* reserved: quit */
#define KEY_SPACE 32  /* reserved: animation */
#define KEY_ENTER 13
#define KEY_TAB 9
#define KEY_BACK 8
#define SKEY_LEFT GLUT_KEY_LEFT
#define SKEY_RIGHT GLUT_KEY_RIGHT
#define SKEY_UP GLUT_KEY_UP
#define SKEY_DOWN GLUT_KEY_DOWN
#define SKEY_PGUP GLUT_KEY_PAGE_UP
#define SKEY_PGDOWN GLUT_KEY_PAGE_DOWN
#define SKEY_F1 GLUT_KEY_F1
#define SKEY_F2 GLUT_KEY_F2
#define SKEY_F3 GLUT_KEY_F3
#define SKEY_F4 GLUT_KEY_F4
#define SKEY_F5 GLUT_KEY_F5
#define SKEY_F6 GLUT_KEY_F6
#define SKEY_F7 GLUT_KEY_F7
#define SKEY_F8 GLUT_KEY_F8
#define SKEY_F9 GLUT_KEY_F9
#define SKEY_F10 GLUT_KEY_F10
#define SKEY_F11 GLUT_KEY_F11 /* reserved: full screen */
#define SKEY_F12 GLUT_KEY_F12 /* reserved: help */

/* The mouse (6d/6e). Positions are in pixels of the drawing area, (0, 0) at its bottom-left
   corner, z = 0. */
/* `action` is called with the pointer's position each time it moves with no button pressed. */
void g3x_SetMouseMoveAction(void (*action)(G3Xpoint));
/* The pointer's last position in the drawing area. */
G3Xpoint g3x_GetMousePosition(void);
/* The position of the last left click in the drawing area, once: NULL when there was none
   since the last call. */
G3Xpoint* g3x_GetClic(void);

/* 6e: a special key (GLUT_KEY_*) calling `action`; false for F11/F12 (full screen, help),
   the arrows and page keys while control parameters exist, or a key already taken. */
bool g3x_SetSpecialKeyAction(int key, void (*action)(void), const char* info);
/* 6d: a parameter changed with the arrow keys: LEFT = min, RIGHT = max, UP/DOWN = ± step
   (mode '+') or × / ÷ step (mode '*'), kept in [min, max]; PAGE UP/DOWN select which. */
bool g3x_SetControlParameter_d(double* p, const char* name, double step, double min, double max,
                               char mode);
bool g3x_SetControlParameter_i(int* p, const char* name, int step, int min, int max, char mode);
/* Applies a special key to the selected control parameter (what the arrow keys do). */
void g3x_ChangeControlParameter(int key);

#ifdef __cplusplus
}
#endif
#endif
