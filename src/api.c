/* api.c -- the public evaluation entry points: check arguments once, then call the active kernel. */
#include <math.h>
#include <stdint.h>
#include "internal.h"

TMK_DIRECT_SIG(tmk_reference_kernel_f32, float);
TMK_DIRECT_SIG(tmk_reference_kernel_f64, double);

const char *tmk_version(void) { return "0.2.0"; }

const char *tmk_status_string(tmk_status status)
{
    switch (status) {
    case TMK_OK: return "ok";
    case TMK_ERR_NULL: return "a required pointer is NULL";
    case TMK_ERR_SIZE: return "a count or table size is out of range";
    case TMK_ERR_OVERLAP: return "an output overlaps an input or another output";
    case TMK_ERR_UNSUPPORTED: return "instruction set not built in, not supported here, or unknown";
    case TMK_ERR_NOMEM: return "out of memory";
    case TMK_ERR_DOMAIN: return "a basis entry or point coordinate is NaN or infinite";
    case TMK_ERR_INVALID: return "an argument is outside its documented set of values";
    }
    return "unknown tmk_status";
}

/* Byte ranges [a, a+len) and [b, b+len) share a byte. Compared as integers: the arrays are
 * distinct objects, and ordering pointers into distinct objects is undefined in C. */
static int ranges_meet(const void *a, const void *b, size_t len)
{
    const uintptr_t x = (uintptr_t)a, y = (uintptr_t)b;
    return x < y + len && y < x + len;
}

/* Byte ranges [a, a+alen) and [b, b+blen) share a byte. */
static int spans_meet(const void *a, size_t alen, const void *b, size_t blen)
{
    const uintptr_t x = (uintptr_t)a, y = (uintptr_t)b;
    return x < y + blen && y < x + alen;
}

/* Channel-samples of a batched call, saturating: what recognising the basis is weighed against. */
static size_t work(size_t n, size_t nchannels)
{
    return n > SIZE_MAX / nchannels ? SIZE_MAX : n * nchannels;
}

/* The spline shape rules: npoints >= 4, step >= 1, (npoints - 4) a multiple of step, the points'
 * bytes addressable, and fewer than 2^31 segments (the kernels index segments in 32 bits). */
static tmk_status spline_shape(size_t npoints, size_t step, size_t elsize, size_t *nseg)
{
    if (npoints < 4 || step == 0 || (npoints - 4) % step != 0 || npoints > PTRDIFF_MAX / elsize)
        return TMK_ERR_SIZE;
    *nseg = (npoints - 4) / step + 1;
    return *nseg <= INT32_MAX ? TMK_OK : TMK_ERR_SIZE;
}

/* out may be exactly in, or apart from it; anything in between is a partial overlap. */
static int bad_overlap(const void *out, const void *in, size_t len)
{
    return out != in && ranges_meet(out, in, len);
}

/* The checks every single-output call shares (steps 2-4 of tmk.h; the caller did step 1). */
static tmk_status check_single(const void *head, const void *t, const void *k0, const void *k1,
                               const void *k2, const void *k3, const void *out, size_t n,
                               size_t elsize)
{
    const void *const k[4] = {k0, k1, k2, k3};
    if (!head || !t || !out || !k0 || !k1 || !k2 || !k3) return TMK_ERR_NULL;
    if (n > PTRDIFF_MAX / elsize) return TMK_ERR_SIZE;
    const size_t len = n * elsize;
    if (bad_overlap(out, t, len)) return TMK_ERR_OVERLAP;
    for (int j = 0; j < 4; j++)
        if (bad_overlap(out, k[j], len)) return TMK_ERR_OVERLAP;
    return TMK_OK;
}

#define T_SFX f32
#include "api_tmpl.h"
#undef T_SFX

#define T_SFX f64
#include "api_tmpl.h"
#undef T_SFX
