/* The monotonic clock of the solver's time limits (solver.timeLimit). */
#ifndef RISER_CLOCK_H
#define RISER_CLOCK_H

#include <time.h>

/* seconds since an arbitrary origin (CLOCK_MONOTONIC) */
static inline double rs_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
