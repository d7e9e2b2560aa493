/* internal.h -- what src/ and kernels/ share: kernel signatures, the kernel table, the table layout. */
#ifndef TMK_INTERNAL_H
#define TMK_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#include "tmk.h"

#ifdef __cplusplus
#define TMK_RESTRICT __restrict
extern "C" {
#else
#define TMK_RESTRICT restrict
#endif

/* One signature macro per kernel kind keeps the typedefs, every per-ISA prototype and the table in
 * step; S is the element type (float or double), KNOTS its knots struct. mf is the basis rounded
 * to S, row-major (mf[4*r + j] multiplies t^(3-r) and knot j). Kernels never check arguments:
 * the entry points in src/api.c have done it. out may equal t or a knot array exactly (in place);
 * kernels read every input of a sample before writing its output. */
#define TMK_DIRECT_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, const S *t, const S *k0, const S *k1, const S *k2,     \
              const S *k3, S *out, size_t n)
#define TMK_BATCHED_SIG(name, S, KNOTS)                                                         \
    void name(const S *TMK_RESTRICT mf, const S *t, const KNOTS *channels, S *const *out,      \
              size_t nchannels, size_t n)
/* rows: TMK_LUT_ROW_WIDTH elements per entry (see below); 2 <= entries <= 2^20. */
#define TMK_LUT_SIG(name, S)                                                                    \
    void name(const S *TMK_RESTRICT rows, size_t entries, const S *t, const S *k0, const S *k1, \
              const S *k2, const S *k3, S *out, size_t n)

/* Splines: segment s uses points[s*step + j]; nseg_down and last_down are nseg and nseg - 1
 * rounded down to S, so that clamping u never rounds up past the last segment (nseg < 2^31). */
#define TMK_SPLINE_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *points, S nseg_down, S last_down, \
              const S *u, S *out, size_t n)
#define TMK_SPLINE_BATCHED_SIG(name, S)                                                         \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *const *points, S nseg_down,      \
              S last_down, const S *u, S *const *out, size_t nchannels, size_t n)
/* Uniform sampling: writes nseg * per_segment + 1 outputs. */
#define TMK_SAMPLE_SIG(name, S)                                                                 \
    void name(const S *TMK_RESTRICT mf, size_t step, const S *points, size_t nseg,             \
              size_t per_segment, S *out)

/* Kernel kinds: the general 4x4 product and the structures src/kind.c recognises. The order is
 * public (tmk_kind in tmk.h) and indexes the per-kind kernel arrays below. */
#define TMK_NKINDS ((int)TMK_KIND_COUNT)

/* One element type's kernels; per-kind arrays are indexed by tmk_kind. */
#define TMK_KERNEL_PART(S, KNOTS, name)                                                        \
    typedef struct name {                                                                      \
        TMK_DIRECT_SIG((*direct[TMK_NKINDS]), S);                                              \
        TMK_BATCHED_SIG((*batched[TMK_NKINDS]), S, KNOTS);                                     \
        TMK_LUT_SIG((*lut), S);                                                                \
        TMK_SPLINE_SIG((*spline[TMK_NKINDS]), S);                                              \
        TMK_SPLINE_BATCHED_SIG((*spline_batched[TMK_NKINDS]), S);                              \
        TMK_SAMPLE_SIG((*sample), S);                                                          \
    } name
TMK_KERNEL_PART(float, tmk_knots_f32, tmk_kernels_f32_part);
TMK_KERNEL_PART(double, tmk_knots_f64, tmk_kernels_f64_part);

typedef struct tmk_kernels {
    tmk_isa isa;
    const tmk_kernels_f32_part *f32;
    const tmk_kernels_f64_part *f64;
} tmk_kernels;

/* Table layout, shared by every ISA because a table outlives ISA selection: row i is
 * w_0(t_i) .. w_3(t_i) followed by d_j = w_j(t_{i+1}) - w_j(t_i), both rounded once from long
 * double, so one 32-byte (float) or 64-byte (double) load brings everything a sample needs and the
 * lerp is one FMA a weight. The last row has d = 0 and is never the base of an interpolation. */
#define TMK_LUT_ROW_WIDTH 8
#define TMK_LUT_ALIGN 64

struct tmk_lut {
    tmk_basis basis;
    size_t entries;
    double weight_error;
    float *rows;    /* entries * TMK_LUT_ROW_WIDTH floats, TMK_LUT_ALIGN-aligned */
    double *rows64; /* the same rows in double */
};

/* Direct calls whose output is at least this many samples stream it with non-temporal stores:
 * 24 bytes a sample, so 2^21 samples move 48 MiB, well past any last-level cache a core sees
 * (measured with bench/, see README). */
#ifndef TMK_STREAM_MIN_N /* overridable for measuring where it belongs */
#define TMK_STREAM_MIN_N ((size_t)1 << 21)
#endif

/* Kernel tables, NULL-free only for the ISAs compiled in (TMK_HAVE_<ISA>). */
extern const tmk_kernels tmk_kernels_scalar;
extern const tmk_kernels tmk_kernels_sse2;
extern const tmk_kernels tmk_kernels_avx2;
extern const tmk_kernels tmk_kernels_avx512;
extern const tmk_kernels tmk_kernels_neon;

/* cpu.c: 1 if this CPU and OS can run isa's kernels (whether compiled in or not). */
int tmk_cpu_supports(tmk_isa isa);

/* dispatch.c: the kernel table that dispatched calls use now, resolving it on first use; its isa
 * is TMK_ISA_COUNT when TMK_ISA named an ISA that cannot run here. Never NULL. */
const tmk_kernels *tmk_active_kernels(void);
/* The kernel table of isa, or NULL when it is not available. */
const tmk_kernels *tmk_kernels_for(tmk_isa isa);

/* kind.c: the kernel kind for a call of n samples (batched: channel-samples) over nchannels
 * channels on basis m: tmk_basis_kind(m) when specialisation is on and n is large enough to repay
 * recognising it (with several channels, the kind whose per-sample work they can share), else
 * TMK_KIND_GENERAL. */
tmk_kind tmk_call_kind(const tmk_basis *m, size_t n, size_t nchannels);

/* basis.c: the basis rounded to float, row-major. */
void tmk_basis_to_float(const tmk_basis *m, float mf[16]);
void tmk_basis_to_double(const tmk_basis *m, double md[16]);

#ifdef __cplusplus
}
#endif

#endif /* TMK_INTERNAL_H */
