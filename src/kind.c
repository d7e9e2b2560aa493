/* kind.c -- recognises the structure of a basis, once per call, so that a cheaper kernel can serve it. */
#include <math.h>
#include <stdatomic.h>
#include "internal.h"

static atomic_int specialize = 1;

int tmk_specialize(int enable)
{
    if (enable == 0 || enable == 1) return atomic_exchange_explicit(&specialize, enable, memory_order_relaxed);
    return atomic_load_explicit(&specialize, memory_order_relaxed);
}

/* The constant bases, as tmk_basis_bezier/hermite/bspline build them (basis.c): compared by value,
 * so -0 and +0 match and NaN never does. */
static const double bezier[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
static const double hermite[4][4] = {{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}};
static const double bspline[4][4] = {{-1 / 6.0, 3 / 6.0, -3 / 6.0, 1 / 6.0},
                                     {3 / 6.0, -6 / 6.0, 3 / 6.0, 0},
                                     {-3 / 6.0, 0, 3 / 6.0, 0},
                                     {1 / 6.0, 4 / 6.0, 1 / 6.0, 0}};

static int same(const double (*a)[4], const double (*b)[4])
{
    for (int r = 0; r < 4; r++)
        for (int j = 0; j < 4; j++)
            if (a[r][j] != b[r][j]) return 0;
    return 1;
}

static int row_is(const double *row, double a, double b, double c, double d)
{
    return row[0] == a && row[1] == b && row[2] == c && row[3] == d;
}

/* Exactly cardinal(c) as basis.c builds it: [[-c,2-c,c-2,c],[2c,c-3,3-2c,-c],[-c,0,c,0],[0,1,0,0]]. */
static int is_cardinal(const double (*a)[4], double c)
{
    return row_is(a[0], -c, 2 - c, c - 2, c) && row_is(a[1], 2 * c, c - 3, 3 - 2 * c, -c) &&
           row_is(a[2], -c, 0, c, 0) && row_is(a[3], 0, 1, 0, 0);
}

/* Exactly tmk_basis_derivative(cardinal(c)): rows 3*row0, 2*row1, row2 of cardinal(c) below a zero row. */
static int is_cardinal_derivative(const double (*a)[4], double c)
{
    return row_is(a[1], 3.0 * -c, 3.0 * (2 - c), 3.0 * (c - 2), 3.0 * c) &&
           row_is(a[2], 2.0 * (2 * c), 2.0 * (c - 3), 2.0 * (3 - 2 * c), 2.0 * -c) &&
           row_is(a[3], -c, 0, c, 0);
}

tmk_kind tmk_basis_kind(const tmk_basis *m)
{
    if (!m) return TMK_KIND_GENERAL;
    const double(*a)[4] = m->m;
    /* The cheap discriminators first: which rows are zero, and what the last row picks. |c| <= 1
     * keeps every entry the cardinal formulas imply within one rounding of the given one. */
    if (row_is(a[0], 0, 0, 0, 0)) {
        const double c = a[3][2];
        if (fabs(c) <= 1.0 && is_cardinal_derivative(a, c)) return TMK_KIND_CARDINAL_DERIVATIVE;
        return row_is(a[1], 0, 0, 0, 0) ? TMK_KIND_LINEAR : TMK_KIND_QUADRATIC;
    }
    if (row_is(a[3], 0, 1, 0, 0)) {
        const double c = a[2][2];
        return fabs(c) <= 1.0 && is_cardinal(a, c) ? TMK_KIND_CARDINAL : TMK_KIND_GENERAL;
    }
    if (row_is(a[3], 1, 0, 0, 0)) {
        if (same(a, bezier)) return TMK_KIND_BEZIER;
        if (same(a, hermite)) return TMK_KIND_HERMITE;
        return TMK_KIND_GENERAL;
    }
    return same(a, bspline) ? TMK_KIND_BSPLINE : TMK_KIND_GENERAL;
}

/* Batched calls share the per-sample work among channels. The coefficient-form kinds share only t,
 * so with several channels the weights (12 multiply-adds a sample, then 4 a channel-sample) are
 * cheaper: those calls take the general kernel, or the quadratic one for a derivative. */
static tmk_kind shared_kind(tmk_kind k, size_t nchannels)
{
    if (nchannels <= 1) return k;
    if (k == TMK_KIND_CARDINAL_DERIVATIVE) return TMK_KIND_QUADRATIC;
    if (k == TMK_KIND_QUADRATIC || k == TMK_KIND_LINEAR) return k;
    return TMK_KIND_GENERAL;
}

tmk_kind tmk_call_kind(const tmk_basis *m, size_t n, size_t nchannels)
{
    if (n < TMK_SPECIALIZE_MIN_N || !atomic_load_explicit(&specialize, memory_order_relaxed))
        return TMK_KIND_GENERAL;
    return shared_kind(tmk_basis_kind(m), nchannels);
}

const char *tmk_kind_name(tmk_kind kind)
{
#define TMK_KIND_NAME_(E, k, s) s,
    static const char *const names[TMK_KIND_COUNT] = {TMK_KIND_LIST(TMK_KIND_NAME_)};
#undef TMK_KIND_NAME_
    return (unsigned)kind < TMK_KIND_COUNT ? names[kind] : "unknown";
}
