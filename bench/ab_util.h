/* ab_util.h -- the clock and the sort order the two-build timing tools (ab_create.c, ab_sample.c) share. */
#ifndef TMK_AB_UTIL_H
#define TMK_AB_UTIL_H
#include <time.h>

/* Seconds on the monotonic clock (the includer defines _POSIX_C_SOURCE for clock_gettime). */
static inline double ab_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
/* qsort's order of doubles, ascending. */
static inline int ab_cmp(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}
#endif
