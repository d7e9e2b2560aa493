/* api.c -- the public evaluation entry points: check arguments once, then call the active kernel. */
#include <stdint.h>
#include "internal.h"

void tmk_reference_kernel(const float *TMK_RESTRICT mf, const float *t, const float *k0,
                          const float *k1, const float *k2, const float *k3, float *out, size_t n);

const char *tmk_version(void) { return "0.1.0"; }

const char *tmk_status_string(tmk_status status)
{
    switch (status) {
    case TMK_OK: return "ok";
    case TMK_ERR_NULL: return "a required pointer is NULL";
    case TMK_ERR_SIZE: return "a count or table size is out of range";
    case TMK_ERR_OVERLAP: return "an output overlaps an input or another output";
    case TMK_ERR_UNSUPPORTED: return "instruction set not built in, not supported here, or unknown";
    case TMK_ERR_NOMEM: return "out of memory";
    case TMK_ERR_DOMAIN: return "a basis entry is NaN or infinite";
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

/* out may be exactly in, or apart from it; anything in between is a partial overlap. */
static int bad_overlap(const void *out, const void *in, size_t len)
{
    return out != in && ranges_meet(out, in, len);
}

/* The checks every single-output call shares (steps 2-4 of tmk.h; the caller did step 1). */
static tmk_status check_single(const void *head, const float *t, tmk_knots_f32 k, const float *out,
                               size_t n)
{
    if (!head || !t || !out || !k.k[0] || !k.k[1] || !k.k[2] || !k.k[3]) return TMK_ERR_NULL;
    if (n > PTRDIFF_MAX / sizeof(float)) return TMK_ERR_SIZE;
    const size_t len = n * sizeof(float);
    if (bad_overlap(out, t, len)) return TMK_ERR_OVERLAP;
    for (int j = 0; j < 4; j++)
        if (bad_overlap(out, k.k[j], len)) return TMK_ERR_OVERLAP;
    return TMK_OK;
}

tmk_status tmk_eval_reference_f32(const tmk_basis *m, const float *t, tmk_knots_f32 knots,
                                  float *out, size_t n)
{
    if (n == 0) return TMK_OK;
    tmk_status s = check_single(m, t, knots, out, n);
    if (s != TMK_OK) return s;
    float mf[16];
    tmk_basis_to_float(m, mf);
    tmk_reference_kernel(mf, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n);
    return TMK_OK;
}

tmk_status tmk_eval_f32(const tmk_basis *m, const float *t, tmk_knots_f32 knots, float *out,
                        size_t n)
{
    if (n == 0) return TMK_OK;
    tmk_status s = check_single(m, t, knots, out, n);
    if (s != TMK_OK) return s;
    const tmk_kernels *kt = tmk_active_kernels();
    if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;
    float mf[16];
    tmk_basis_to_float(m, mf);
    kt->direct(mf, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n);
    return TMK_OK;
}

tmk_status tmk_eval_batched_f32(const tmk_basis *m, const float *t, const tmk_knots_f32 *channels,
                                float *const *out, size_t nchannels, size_t n)
{
    if (n == 0 || nchannels == 0) return TMK_OK;
    if (!m || !t || !channels || !out) return TMK_ERR_NULL;
    if (n > PTRDIFF_MAX / sizeof(float) || nchannels > PTRDIFF_MAX / sizeof(tmk_knots_f32))
        return TMK_ERR_SIZE;
    /* The checks cost as much as a few hundred samples if done pair by pair, so take the common
     * layouts fast: the span of all inputs (found while looking for NULLs) lets an output that lies
     * outside it pass in two compares, and outputs in increasing order are disjoint when each
     * starts past the end of the one before. Anything else gets the exact pairwise test. */
    uintptr_t lo = (uintptr_t)t, hi = (uintptr_t)t;
    for (size_t c = 0; c < nchannels; c++) {
        if (!out[c]) return TMK_ERR_NULL;
        for (int j = 0; j < 4; j++) {
            const uintptr_t k = (uintptr_t)channels[c].k[j];
            if (!k) return TMK_ERR_NULL;
            lo = k < lo ? k : lo;
            hi = k > hi ? k : hi;
        }
    }
    const size_t len = n * sizeof(float);
    int outs_sorted = 1;
    for (size_t c = 0; c < nchannels; c++) {
        const uintptr_t o = (uintptr_t)out[c];
        if (c > 0 && o < (uintptr_t)out[c - 1] + len) outs_sorted = 0;
        if (o + len <= lo || o >= hi + len) continue; /* apart from every input */
        if (ranges_meet(out[c], t, len)) return TMK_ERR_OVERLAP;
        for (size_t d = 0; d < nchannels; d++)
            for (int j = 0; j < 4; j++) {
                const float *k = channels[d].k[j];
                if (d == c ? bad_overlap(out[c], k, len) : ranges_meet(out[c], k, len))
                    return TMK_ERR_OVERLAP;
            }
    }
    if (!outs_sorted)
        for (size_t c = 0; c < nchannels; c++)
            for (size_t d = c + 1; d < nchannels; d++)
                if (ranges_meet(out[c], out[d], len)) return TMK_ERR_OVERLAP;
    const tmk_kernels *kt = tmk_active_kernels();
    if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;
    float mf[16];
    tmk_basis_to_float(m, mf);
    kt->batched(mf, t, channels, out, nchannels, n);
    return TMK_OK;
}

tmk_status tmk_eval_lut_f32(const tmk_lut *lut, const float *t, tmk_knots_f32 knots, float *out,
                            size_t n)
{
    if (n == 0) return TMK_OK;
    tmk_status s = check_single(lut, t, knots, out, n);
    if (s != TMK_OK) return s;
    const tmk_kernels *kt = tmk_active_kernels();
    if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;
    kt->lut(lut->rows, lut->entries, t, knots.k[0], knots.k[1], knots.k[2], knots.k[3], out, n);
    return TMK_OK;
}
