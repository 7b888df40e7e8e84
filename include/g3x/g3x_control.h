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

#ifdef __cplusplus
}
#endif
#endif
