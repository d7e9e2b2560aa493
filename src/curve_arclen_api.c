/* curve_arclen_api.c -- the arc-length entry points (tmk.h), on the tables curve_arclen.c builds. */
#include <stdint.h>
#include <stdlib.h>
#include "curve.h"

void tmk_curve_arclen_free(tmk_curve *curve)
{
    if (curve->arclen) {
        free(curve->arclen->rows32), free(curve->arclen->rows64);
        free(curve->arclen->grid32), free(curve->arclen->grid64);
        free(curve->arclen->ugrid);
    }
    free(curve->arclen);
    curve->arclen = NULL;
}

size_t tmk_curve_arclen_pieces(const tmk_curve *curve) { return curve && curve->arclen ? curve->arclen->t64.npieces : 0; }
size_t tmk_curve_arclen_bytes(const tmk_curve *curve) { return curve && curve->arclen ? curve->arclen->bytes : 0; }
const tmk_arclen_f32 *tmk_curve_arclen_f32(const tmk_curve *curve) { return curve->arclen ? &curve->arclen->t32 : NULL; }
const tmk_arclen_f64 *tmk_curve_arclen_f64(const tmk_curve *curve) { return curve->arclen ? &curve->arclen->t64 : NULL; }

/* ---- entry points ------------------------------------------------------------------------------ */

double tmk_curve_length(const tmk_curve *curve)
{
    return curve && curve->arclen ? curve->arclen->length : NAN;
}

/* The checks of the two array calls after n == 0 and the NULL checks: the flag, the size, and
 * in and out either the same array or apart. */
static tmk_status arclen_check(const tmk_curve *curve, const void *in, const void *out, size_t n, size_t esz)
{
    if (!curve->arclen) return TMK_ERR_INVALID;
    if (n > PTRDIFF_MAX / esz) return TMK_ERR_SIZE;
    const uintptr_t a = (uintptr_t)in, b = (uintptr_t)out;
    if (a != b && a < b + n * esz && b < a + n * esz) return TMK_ERR_OVERLAP;
    return TMK_OK;
}

#define ARCLEN_ARRAY(NAME, SFX, S, IN, OUT, KER, TAB)                                            \
    tmk_status NAME(const tmk_curve *curve, const S *IN, S *OUT, size_t n)                       \
    {                                                                                            \
        if (n == 0) return TMK_OK;                                                               \
        if (!curve || !IN || !OUT) return TMK_ERR_NULL;                                          \
        const tmk_status st = arclen_check(curve, IN, OUT, n, sizeof(S));                        \
        if (st != TMK_OK) return st;                                                             \
        const tmk_kernels *kt = tmk_active_kernels();                                            \
        if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;                                \
        kt->SFX->KER(&curve->arclen->TAB, IN, OUT, n);                                           \
        return TMK_OK;                                                                           \
    }
ARCLEN_ARRAY(tmk_curve_length_at_f32, f32, float, u, s, arclen_at, t32)
ARCLEN_ARRAY(tmk_curve_length_at_f64, f64, double, u, s, arclen_at, t64)
ARCLEN_ARRAY(tmk_curve_u_at_length_f32, f32, float, s, u, arclen_u, t32)
ARCLEN_ARRAY(tmk_curve_u_at_length_f64, f64, double, s, u, arclen_u, t64)

/* tmk_curve_eval's checks with nout for n; nout == 1 is TMK_ERR_SIZE at the size step. */
#define ARCLEN_SAMPLE(SFX, S, TAB)                                                               \
    tmk_status tmk_curve_sample_by_length_##SFX(const tmk_curve *curve, size_t nout, int nderiv, \
                                                S *const *out, size_t out_stride)                \
    {                                                                                            \
        if (nout == 0) return TMK_OK;                                                            \
        if (!curve || !out) return TMK_ERR_NULL;                                                 \
        if (!curve->arclen) return TMK_ERR_INVALID;                                              \
        const tmk_status st = tmk_curve_check_out(curve, NULL, sizeof(S), nout, nderiv,          \
                                                  (void *const *)out, out_stride);               \
        if (st == TMK_ERR_INVALID || st == TMK_ERR_NULL) return st;                              \
        if (nout == 1) return TMK_ERR_SIZE;                                                      \
        if (st != TMK_OK) return st;                                                             \
        const tmk_kernels *kt = tmk_active_kernels();                                            \
        if (kt->isa == TMK_ISA_COUNT) return TMK_ERR_UNSUPPORTED;                                \
        kt->SFX->arclen_sample(&curve->arclen->TAB, curve->coef_##SFX, curve->dim, nout, nderiv, \
                               out, out_stride);                                                 \
        return TMK_OK;                                                                           \
    }
ARCLEN_SAMPLE(f32, float, t32)
ARCLEN_SAMPLE(f64, double, t64)
