/* speed_kinks.h -- where a segment's speed |C'| may kink: the roots in (0, 1) of one coordinate's derivative, for the long double arc-length references (tests/arclen_ref.h, fuzz/arclen_model.c). */
#ifndef TMK_TESTS_SPEED_KINKS_H
#define TMK_TESTS_SPEED_KINKS_H

/* The real roots in (0, 1) of C'_d(t) = A t^2 + B t + C (A = 3 a_3, B = 2 a_2, C = a_1), by the
 * quadratic formula without its cancellation; appends them to r, returns how many (0 to 2). The
 * speed is smooth except where every coordinate's derivative vanishes at once, so its kinks are
 * among any one coordinate's roots: a quadrature split at all of them never spans one. */
static inline int tk_roots01(long double A, long double B, long double C, long double *r)
{
    long double x[2];
    int k = 0, n = 0;
    if (A == 0) {
        if (B != 0) x[k++] = -C / B;
    } else {
        const long double disc = B * B - 4 * A * C;
        if (disc >= 0) {
            const long double q = -0.5L * (B + (B < 0 ? -sqrtl(disc) : sqrtl(disc)));
            x[k++] = q / A;
            if (q != 0) x[k++] = C / q;
        }
    }
    for (int i = 0; i < k; i++)
        if (x[i] > 0 && x[i] < 1) r[n++] = x[i];
    return n;
}

/* Sorts b[0 .. n) ascending (insertion: a handful of entries). */
static inline void tk_sort(long double *b, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && b[j - 1] > b[j]; j--) {
            const long double t = b[j];
            b[j] = b[j - 1], b[j - 1] = t;
        }
}

#endif
