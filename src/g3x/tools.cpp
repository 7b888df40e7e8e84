// libg3x's timers and random numbers (include/g3x/g3x_tools.h).
#include <sys/time.h>
#include <sys/times.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "g3x/g3x_tools.h"
#include "state.h"

namespace {

// The timer's "label hh:mm:ss" since its origin (taken now at its first call and at the first
// after a reset), in its buffer, which is returned as libg3x returns its static buffer.
char* elapsed(illum::g3x::Timer& t, const char* label, double now, bool reset) {
  if (t.start) t.origin = now, t.start = false;
  const long s = static_cast<long>(now - t.origin);
  std::snprintf(t.text, sizeof t.text, "%s : %02ld:%02ld:%02ld", label, s / 3600, (s / 60) % 60,
                s % 60);
  if (reset) t.start = true;
  return t.text;
}

double processorSeconds() {
  struct tms t;
  times(&t);
  return static_cast<double>(t.tms_utime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double realSeconds() {
  struct timeval t;
  gettimeofday(&t, nullptr);
  return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
}

// One rand() in (-1, 1]: 1 - 2 rand() / (RAND_MAX + 1), libg3x's formula.
double unitSigned() { return 1.0 - 2.0 * static_cast<double>(std::rand()) / (1.0 + RAND_MAX); }

}  // namespace

extern "C" {

char* g3x_ProcTimer(bool reset) {
  return elapsed(illum::g3x::state().timers.proc, "proc.", processorSeconds(), reset);
}

// At its first call libg3x returns NULL; "real. : 00:00:00" is safer to print.
char* g3x_Chrono(bool reset) {
  return elapsed(illum::g3x::state().timers.real, "real.", realSeconds(), reset);
}

void g3x_GetTime(G3Xclock* clock) {
  if (!clock) return;
  struct timeval t;
  gettimeofday(&t, nullptr);
  const time_t seconds = t.tv_sec;
  struct tm local;
  localtime_r(&seconds, &local);
  clock->hh = static_cast<uint>(local.tm_hour);
  clock->mm = static_cast<uint>(local.tm_min);
  clock->ss = static_cast<uint>(local.tm_sec);
  clock->ms = static_cast<uint>(t.tv_usec / 1000);
  clock->cs = clock->ms / 10;
  clock->ds = clock->cs / 10;
}

int g3x_tempo(double tempo) {
  if (!(tempo > 0.0)) return 0;
  struct timespec d;
  d.tv_sec = static_cast<time_t>(tempo);
  d.tv_nsec = static_cast<long>((tempo - std::floor(tempo)) * 1e9);
  while (nanosleep(&d, &d) != 0)
    if (errno != EINTR) return -1;
  return 0;
}

double g3x_Rand_Percent(double root, double percent) {
  return root * (1.0 + percent * unitSigned());
}

double g3x_Rand_Delta(double root, double delta) { return root + delta * unitSigned(); }

double g3x_Rand_MinMax(double min, double max) {
  return g3x_Rand_Delta(0.5 * (min + max), 0.5 * (max - min));
}

}  // extern "C"
