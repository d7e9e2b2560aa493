/* fused_model.c -- every fused ISA (avx2, avx512, neon) against the body's operation order run on C's fmaf/fma, bit for bit. */
/* The kernels promise one operation order for every ISA of a fusedness group; on a machine with a
 * single fused ISA (AArch64: neon) no other ISA can witness that, so this program builds the
 * same body over vec_model.h -- one lane, every multiply-add through libm's correctly rounded
 * fmaf/fma -- and requires identical bits for every strategy, kind and element type. */
#include "testutil.h"
#include "testing.h"
#include "vec_model.h"
#define TMK_SUFFIX model
#define TMK_BODY_NO_TABLE
#include "body.h"

enum { N = 1000, NP = 259 }; /* N >= TMK_SPECIALIZE_MIN_N: the kinds' kernels serve the calls */

static int failures;
/* The ISA under test claims to fuse (its kernel table's flag): then every result must equal the
 * model's; an unfused ISA must differ from it somewhere (differences counted), or the model
 * could not tell the two apart. */
static int expect_same;
static long differences;

#define SAME_BITS(S, what, a, b, n)                                                            \
    do {                                                                                       \
        for (size_t i_ = 0; i_ < (n); i_++) {                                                  \
            const S x_ = (a)[i_], y_ = (b)[i_];                                                \
            if (!(memcmp(&x_, &y_, sizeof x_) == 0 || (x_ != x_ && y_ != y_))) {               \
                differences++;                                                                 \
                if (!expect_same) continue;                                                    \
                printf("FAIL %s: %s sample %zu: isa %a model %a\n", isa_name, what, i_,        \
                       (double)x_, (double)y_);                                                \
                failures++;                                                                    \
                break;                                                                         \
            }                                                                                  \
        }                                                                                      \
    } while (0)

static const char *isa_name;

/* One element type: T_S, its suffix, its knots type and basis rounding, included twice. */
#define FM_BODY(S, SFX, KNOTS, TO_S)                                                                 \
    static void run_##SFX(const tmk_basis *m, const char *bname, tt_rng *r)                    \
    {                                                                                          \
        static S t[N], k[2][4][N], out[2][N], ref[2][N], u[N], pts[2][NP], so[4 * 64 + 1];     \
        for (size_t i = 0; i < N; i++) {                                                       \
            t[i] = (S)(tt_unit(r) * 3.0f - 1.0f);                                              \
            u[i] = (S)(tt_unit(r) * 90.0f - 2.0f);                                             \
            for (int c = 0; c < 2; c++)                                                        \
                for (int j = 0; j < 4; j++) k[c][j][i] = (S)tt_mag(r, -6, 6);                  \
        }                                                                                      \
        for (int c = 0; c < 2; c++)                                                            \
            for (size_t i = 0; i < NP; i++) pts[c][i] = (S)tt_mag(r, -3, 3);                   \
        S mf[16];                                                                              \
        TO_S(m, mf);                                                                           \
        const tmk_kind kind = tmk_call_kind(m, N, 1), bkind = tmk_call_kind(m, 2 * N, 2);      \
        const tmk_kernels_##SFX##_part *md = &tmk_part_##SFX##_model;                          \
        char what[96];                                                                         \
        KNOTS kn[2];                                                                           \
        for (int c = 0; c < 2; c++)                                                            \
            for (int j = 0; j < 4; j++) kn[c].k[j] = k[c][j];                                  \
        S *outs[2] = {out[0], out[1]};                                                         \
        snprintf(what, sizeof what, #SFX " direct %s (%s)", bname, tmk_kind_name(kind));       \
        if (tmk_eval_##SFX(m, t, kn[0], out[0], N) != TMK_OK) failures++;                      \
        md->direct[kind](mf, t, k[0][0], k[0][1], k[0][2], k[0][3], ref[0], N);                \
        SAME_BITS(S, what, out[0], ref[0], N);                                                 \
        snprintf(what, sizeof what, #SFX " batched %s", bname);                                \
        if (tmk_eval_batched_##SFX(m, t, kn, outs, 2, N) != TMK_OK) failures++;                \
        md->batched[bkind](mf, t, kn, (S *const *)(S *[2]){ref[0], ref[1]}, 2, N);              \
        SAME_BITS(S, what, out[1], ref[1], N);                                                 \
        tmk_lut *lut = NULL;                                                                   \
        if (tmk_lut_create(m, 1000, &lut) == TMK_OK) {                                         \
            snprintf(what, sizeof what, #SFX " table %s", bname);                              \
            tmk_eval_lut_##SFX(lut, t, kn[0], out[0], N);                                      \
            md->lut(tmk_lut_rows_##SFX(lut), tmk_lut_entries(lut), t, k[0][0], k[0][1], k[0][2], k[0][3], ref[0], N);           \
            SAME_BITS(S, what, out[0], ref[0], N);                                             \
            tmk_lut_destroy(lut);                                                              \
        }                                                                                      \
        const size_t nseg = NP - 3, P = 64, nseg3 = 4;                                         \
        const S nd = (S)nseg, ld = (S)(nseg - 1);                                              \
        snprintf(what, sizeof what, #SFX " spline %s", bname);                                 \
        tmk_spline_eval_##SFX(m, 1, pts[0], NP, u, out[0], N);                                 \
        md->spline[kind](mf, 1, pts[0], nd, ld, u, ref[0], N);                                 \
        SAME_BITS(S, what, out[0], ref[0], N);                                                 \
        const S *pp[2] = {pts[0], pts[1]};                                                     \
        snprintf(what, sizeof what, #SFX " spline batched %s", bname);                         \
        tmk_spline_eval_batched_##SFX(m, 1, pp, NP, u, outs, 2, N);                            \
        md->spline_batched[bkind](mf, 1, pp, nd, ld, u, (S *const *)(S *[2]){ref[0], ref[1]}, 2, N); \
        SAME_BITS(S, what, out[1], ref[1], N);                                                 \
        snprintf(what, sizeof what, #SFX " sample %s", bname);                                 \
        tmk_spline_sample_##SFX(m, 3, pts[0], 3 * nseg3 + 1, P, so, nseg3 * P + 1);            \
        md->sample(mf, 3, pts[0], nseg3, P, ref[0]);                                           \
        SAME_BITS(S, what, so, ref[0], nseg3 *P + 1);                                          \
    }

FM_BODY(float, f32, tmk_knots_f32, tmk_basis_round_f32)
FM_BODY(double, f64, tmk_knots_f64, tmk_basis_round_f64)


/* The arc-length kernels on one curve, against the model's, every call bit for bit. */
#define FM_ARCLEN(S, SFX)                                                                       \
    static void arclen_##SFX(tt_rng *r)                                                        \
    {                                                                                          \
        enum { NA = 300, NPT = 60 };                                                           \
        static S pts[3 * NPT], u[NA], s[NA], out[NA], ref[NA], smp[3][3 * NA], msmp[3][3 * NA]; \
        for (int i = 0; i < 3 * NPT; i++) pts[i] = (S)(i >= 3 ? pts[i - 3] : 0) + (S)tt_mag(r, -2, 0); \
        const tmk_curve_spec sp = {TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, NULL, 1, 3, TMK_CURVE_ARC_LENGTH}; \
        tmk_curve *c = NULL;                                                                   \
        if (tmk_curve_create_##SFX(&sp, pts, NPT, 3, &c) != TMK_OK) { failures++; return; }    \
        const tmk_arclen_##SFX *tab = tmk_curve_arclen_##SFX(c);                               \
        const tmk_kernels_##SFX##_part *md = &tmk_part_##SFX##_model;                          \
        for (int i = 0; i < NA; i++) {                                                         \
            u[i] = (S)(tt_unit(r) * (NPT - 2) - 0.5);                                          \
            s[i] = (S)(tt_unit(r) * 1.1 * (double)tab->length - 0.05);                         \
        }                                                                                      \
        tmk_curve_length_at_##SFX(c, u, out, NA);                                              \
        md->arclen_at(tab, u, ref, NA);                                                        \
        SAME_BITS(S, #SFX " length_at", out, ref, NA);                                         \
        tmk_curve_u_at_length_##SFX(c, s, out, NA);                                            \
        md->arclen_u(tab, s, ref, NA);                                                         \
        SAME_BITS(S, #SFX " u_at_length", out, ref, NA);                                       \
        S *o[3] = {smp[0], smp[1], smp[2]}, *mo[3] = {msmp[0], msmp[1], msmp[2]};              \
        tmk_curve_sample_by_length_##SFX(c, NA, 2, o, 3);                                      \
        md->arclen_sample(tab, tmk_curve_coefficients_##SFX(c, NULL), 3, NA, 2, mo, 3);                      \
        for (int k = 0; k < 3; k++) SAME_BITS(S, #SFX " sample_by_length", smp[k], msmp[k], 3 * NA); \
        tmk_curve_destroy(c);                                                                  \
    }
FM_ARCLEN(float, f32)
FM_ARCLEN(double, f64)

int main(int argc, char **argv)
{
    const uint64_t seed = tt_seed(argc, argv);
    printf("fused_model: seed %llu\n", (unsigned long long)seed);
    tmk_basis b[9];
    const char *names[9] = {"random", "catmull_rom", "cardinal(-0.7)", "bezier", "bspline",
                            "hermite", "d/dt catmull_rom", "d/dt bezier", "d2/dt2 bezier"};
    tt_rng r;
    tt_rng_seed(&r, seed);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) b[0].m[i][j] = tt_mag(&r, -3, 3);
    b[1] = tmk_basis_catmull_rom();
    b[2] = tmk_basis_cardinal(-0.7);
    b[3] = tmk_basis_bezier();
    b[4] = tmk_basis_bspline();
    b[5] = tmk_basis_hermite();
    b[6] = tmk_basis_derivative(&b[1]);
    b[7] = tmk_basis_derivative(&b[3]);
    b[8] = tmk_basis_derivative(&b[7]);
    int ran = 0;
    for (int q = 0; q < TMK_ISA_COUNT; q++) {
        const tmk_isa isa = (tmk_isa)q;
        if (!tmk_isa_available(isa)) continue;
        isa_name = tmk_isa_name(isa);
        /* tmk.h's fusedness groups: avx2, avx512 and neon fuse, scalar and sse2 do not. */
        const int documented = isa == TMK_ISA_AVX2 || isa == TMK_ISA_AVX512 || isa == TMK_ISA_NEON;
        const tmk_kernels *kt = tmk_kernels_for(isa);
        if (!kt || kt->fused != documented) {
            printf("FAIL %s: kernel table says fused = %d, tmk.h says %d\n", isa_name, kt ? kt->fused : -1,
                   documented);
            failures++;
            continue;
        }
        expect_same = kt->fused;
        differences = 0;
        if (tmk_isa_select(isa) != TMK_OK) failures++;
        for (int i = 0; i < 9; i++) {
            run_f32(&b[i], names[i], &r);
            run_f64(&b[i], names[i], &r);
        }
        arclen_f32(&r);
        arclen_f64(&r);
        if (expect_same) {
            printf("  %s (fused): every strategy, kind and type (and arc length) equals the fmaf/fma model\n", isa_name);
            ran++;
        } else if (differences == 0) {
            printf("FAIL %s (not fused): every result equals the fused model\n", isa_name);
            failures++;
        } else {
            printf("  %s (not fused): %ld results differ from the fused model\n", isa_name, differences);
        }
    }
    printf("%s\n", failures ? "FAILED" : "ok");
    return failures ? 1 : 0;
}
