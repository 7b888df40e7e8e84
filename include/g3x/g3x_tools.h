/* g3x_tools.h -- libg3x's clock, timers and random numbers (6d), on illum. */
#ifndef G3X_TOOLS_H
#define G3X_TOOLS_H

#include "g3x_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A time of day (g3x_GetTime) or a duration (the timers). */
typedef struct {
  uint hh; /* hours [0,23] */
  uint mm; /* minutes [0,59] */
  uint ss; /* seconds [0,59] */
  uint ds; /* tenths of a second */
  uint cs; /* hundredths of a second */
  uint ms; /* thousandths of a second */
} G3Xclock;

/* The processor time of the process since the first call (or the last reset), as the text
   "proc. : hh:mm:ss"; reset = true starts a new count at the next call. */
char* g3x_ProcTimer(bool reset);
/* The real time elapsed since the first call (or the last reset), as "real. : hh:mm:ss". */
char* g3x_Chrono(bool reset);
/* The current time of day, to the millisecond. */
void g3x_GetTime(G3Xclock* clock);
/* Waits `tempo` seconds (nanosleep, resumed after signals); returns 0, or -1 on error. */
int g3x_tempo(double tempo);

/* Random values from rand(): seed it with srand() for a different sequence (libg3x 6d's
   header: "the default seed; up to the user to call srand"). Each is one rand() call:
   root + delta (1 - 2 rand() / (RAND_MAX + 1)), in (root - delta, root + delta]. */
/* in [root (1 - percent), root (1 + percent)] */
double g3x_Rand_Percent(double root, double percent);
/* in [root - delta, root + delta] */
double g3x_Rand_Delta(double root, double delta);
/* in [min, max] */
double g3x_Rand_MinMax(double min, double max);

#ifdef __cplusplus
}
#endif
#endif
