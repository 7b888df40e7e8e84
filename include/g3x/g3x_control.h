/* g3x_control.h -- libg3x's controls bound to the program's variables, and key actions. */
#ifndef G3X_CONTROL_H
#define G3X_CONTROL_H

#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Scrollbars bound to a double or an int in [min, max] (horizontal: bottom strip; vertical:
   right strip); mf is libg3x's cursor exponent (value = min + cursor^mf·(max − min)). Return
   an id, or -1 on misuse (message on stderr). */
int g3x_CreateScrollh_d(const char* name, double* prm, double min, double max, double mf, const char* info);
int g3x_CreateScrollh_i(const char* name, int* prm, int min, int max, double mf, const char* info);
int g3x_CreateScrollv_d(const char* name, double* prm, double min, double max, double mf, const char* info);
int g3x_CreateScrollv_i(const char* name, int* prm, int min, int max, double mf, const char* info);
/* A switch toggling *flag. */
bool g3x_CreateSwitch(const char* txt, bool* flag, const char* info);
/* A button; g3x_GetButton() is the id of the button pressed since the last call, or -1. */
int g3x_CreateButton(const char* text, const char* info);
int g3x_GetButton(void);
/* A one-shot action run when its button is pressed. */
bool g3x_CreatePopUp(const char* name, void (*action)(void), const char* info);
/* A key calling `action`, listed with `info` in the ? help; false for a key libg3x reserves
   (ESC, SPACE, TAB, ?, x/X, y/Y, z/Z) or one already taken. */
bool g3x_SetKeyAction(char key, void (*action)(void), const char* info);

/* GLUT's codes of the special keys, for g3x_SetSpecialKeyAction. */
#ifndef GLUT_KEY_F1
#define GLUT_KEY_F1 1
#define GLUT_KEY_F2 2
#define GLUT_KEY_F3 3
#define GLUT_KEY_F4 4
#define GLUT_KEY_F5 5
#define GLUT_KEY_F6 6
#define GLUT_KEY_F7 7
#define GLUT_KEY_F8 8
#define GLUT_KEY_F9 9
#define GLUT_KEY_F10 10
#define GLUT_KEY_F11 11
#define GLUT_KEY_F12 12
#define GLUT_KEY_LEFT 100
#define GLUT_KEY_UP 101
#define GLUT_KEY_RIGHT 102
#define GLUT_KEY_DOWN 103
#define GLUT_KEY_PAGE_UP 104
#define GLUT_KEY_PAGE_DOWN 105
#define GLUT_KEY_HOME 106
#define GLUT_KEY_END 107
#define GLUT_KEY_INSERT 108
#endif
/* 6e: a special key (GLUT_KEY_*) calling `action`; false for F11/F12 (full screen, help),
   the arrows and page keys while control parameters exist, or a key already taken. */
bool g3x_SetSpecialKeyAction(int key, void (*action)(void), const char* info);
/* 6d: a parameter changed with the arrow keys: LEFT = min, RIGHT = max, UP/DOWN = ± step
   (mode '+') or × / ÷ step (mode '*'), kept in [min, max]; PAGE UP/DOWN select which. */
bool g3x_SetControlParameter_d(double* p, const char* name, double step, double min, double max, char mode);
bool g3x_SetControlParameter_i(int* p, const char* name, int step, int min, int max, char mode);
/* Applies a special key to the selected control parameter (what the arrow keys do). */
void g3x_ChangeControlParameter(int key);

#ifdef __cplusplus
}
#endif
#endif
