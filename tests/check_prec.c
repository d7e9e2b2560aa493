/* check_prec.c -- check's part for one element type, built twice (TH_F64=0: float, 1: double): every check of one basis on every ISA of the plan. */
#define _POSIX_C_SOURCE 200809L /* posix_memalign */
#include "check.h"
#include "testing.h" /* TMK_STREAM_MIN_N */

#include "check_values_tmpl.h"
#include "check_memory_tmpl.h"
#include "elem_tmpl.h"

/* Everything with the general kernels, then with the basis's own kind (every call here is past
 * TMK_SPECIALIZE_MIN_N), on each ISA of the plan; ISAs of the same fusedness must give the same
 * bits; the lengths and large-n tests for a few bases. */
void F(check_isas)(F(case) *cs, const basis_case *bc, int b, int nbases, tmk_lut *const luts[NENT],
                   const th_isas *plan, th_rng *r)
{
    F(case_tables)(cs, &bc->b, luts);
    F(outs) o[2], other;
    F(outs_alloc)(&o[0], cs->n);
    F(outs_alloc)(&o[1], cs->n);
    F(outs_alloc)(&other, cs->n);
    const tmk_kind kind = tmk_basis_kind(&bc->b);
    for (int q = 0; q < plan->n; q++) {
        const tmk_isa isa = plan->isa[q];
        th_select(isa);
        for (int spec = 0; spec < 2; spec++) {
            tmk_specialize(spec);
            th_set_case(R_STR " %s, the accuracy cases, specialize %d", bc->name, spec);
            F(eval_all)(&bc->b, cs, luts, &o[spec]);
            F(check_outputs)(isa, spec, cs, luts, &o[spec], &o[0]);
            for (int y = 0; y < TMK_ISA_COUNT; y++) {
                if (y == (int)isa || !tmk_isa_available((tmk_isa)y) || th_isa_fused((tmk_isa)y) != th_isa_fused(isa))
                    continue;
                TH_OK(tmk_isa_select((tmk_isa)y));
                F(eval_all)(&bc->b, cs, luts, &other);
                TH_OK(tmk_isa_select(isa));
                F(compare_outs)(isa, (tmk_isa)y, cs, &o[spec], &other, luts);
            }
            F(test_nonfinite)(bc, r, spec);
            if (b == 1) F(test_large)(isa, bc, r, spec);
        }
        th_set_case(R_STR " %s, kinds against the general kernel", bc->name);
        /* tmk.h: the quadratic and linear kinds equal the general kernel bit for bit (finite
         * t); the table has no kinds. */
        if (kind == TMK_KIND_QUADRATIC || kind == TMK_KIND_LINEAR) {
            for (int c = 0; c < MAXCH; c++)
                F(same_bits)("quadratic/linear kind vs general, direct", cs, c, o[1].dir[c], o[0].dir[c], cs->n,
                             TMK_ISA_COUNT);
            for (int s2 = 0; s2 < NCHSETS; s2++)
                for (size_t c = 0; c < chsets[s2]; c++)
                    F(same_bits)("quadratic/linear kind vs general, batched", cs, (int)c, o[1].bat[s2][c],
                                 o[0].bat[s2][c], cs->n, TMK_ISA_COUNT);
        }
        for (int e = 0; e < NENT; e++)
            if (luts[e])
                F(same_bits)("table with specialisation on vs off", cs, 0, o[1].lut[e], o[0].lut[e], cs->n,
                             TMK_ISA_COUNT);
        if (b == 1 || b == nbases - 6) F(test_lengths)(isa, bc, r);
        tmk_specialize(1);
    }
    F(outs_free)(&o[0]);
    F(outs_free)(&o[1]);
    F(outs_free)(&other);
}

#include "elem_end.h"
