/* testing.h -- what tests, bench and fuzz may see beyond tmk.h: kernel tables, call kinds, basis rounding, table rows. */
/* White-box access for the programs that check and measure the library (they link the static
 * library, whose hidden symbols they can reach). Nothing here is public API or exported from the
 * shared library; src/ implements it, and src/internal.h adds what only src/ uses. */
#ifndef TMK_TESTING_H
#define TMK_TESTING_H

#include "kernel_abi.h"

#ifdef __cplusplus
extern "C" {
#endif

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

/* basis.c: the basis rounded to the element type, row-major, as the kernels take it. */
void tmk_basis_round_f32(const tmk_basis *m, float mf[16]);
void tmk_basis_round_f64(const tmk_basis *m, double md[16]);

/* lut.c: a table's rows in either element type (TMK_LUT_ROW_WIDTH elements an entry,
 * TMK_LUT_ALIGN-aligned), as the table kernels take them. */
const float *tmk_lut_rows_f32(const tmk_lut *lut);
const double *tmk_lut_rows_f64(const tmk_lut *lut);

/* curve.c: a curve's coefficients in either element type, in the layout of TMK_CURVE_SIG, with
 * the row length (TMK_CURVE_PAD of its dim); NULL for NULL. */
const float *tmk_curve_coefficients_f32(const tmk_curve *curve, size_t *pad);
const double *tmk_curve_coefficients_f64(const tmk_curve *curve, size_t *pad);
/* curve_arclen_api.c: the pieces of a curve's arc-length tables (the two have the same) and the bytes
 * they take, 0 for a curve without TMK_CURVE_ARC_LENGTH; the tables as the kernels take them
 * (NULL without the flag). */
size_t tmk_curve_arclen_pieces(const tmk_curve *curve);
size_t tmk_curve_arclen_bytes(const tmk_curve *curve);
const tmk_arclen_f32 *tmk_curve_arclen_f32(const tmk_curve *curve);
const tmk_arclen_f64 *tmk_curve_arclen_f64(const tmk_curve *curve);

#ifdef __cplusplus
}
#endif

#endif /* TMK_TESTING_H */
