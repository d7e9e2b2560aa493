/* errors_tmpl.h -- errors' checks of the spline entry points (f32 and f64) and the f64 evaluation calls, written once over the element type (TH_F64 0 and 1). */
/* For double also the direct, batched, reference and table calls, which errors_calls.c's own
 * functions cover for float; and nseg * per_segment wrapping size_t below the limits, which only
 * double's larger per_segment limit reaches. */
#include "elem_tmpl.h"
#if TH_F64
#define EA arena64 /* the arena of R, re-armed by REFUSED */
#else
#define EA arena
#endif
#define SAMPLE_MAX ((size_t)1 << R_MANT) /* per_segment's limit: 2^24, 2^53 */
#define NAME(name) "tmk_" #name "_" R_STR

void F(test_splines)(void)
{
    const tmk_basis cr = tmk_basis_catmull_rom(), *m = &cr;
    R *P = EA + 16, *U = EA + 64, *O = EA + 128, *O2 = EA + 200;
    const size_t NP = 10; /* step 1: 7 segments; step 3: 3 */
    const size_t BIGN = PTRDIFF_MAX / sizeof(R) + 1, BIGP = (size_t)1 << 31;
    const char *f = NAME(spline_eval), *fb = NAME(spline_eval_batched), *fs = NAME(spline_sample);
    const R *pp[3] = {P, P + 12, P + 24};
    R *oo[3] = {O, O + 16, O + 32};
    /* n == 0 */
    EXPECT(API(spline_eval)(NULL, 0, NULL, 0, NULL, NULL, 0), TMK_OK, "%s n=0, everything NULL or 0", f);
    EXPECT(API(spline_eval_batched)(NULL, 0, NULL, 0, NULL, NULL, 3, 0), TMK_OK, "%s n=0, everything NULL or 0", fb);
    EXPECT(API(spline_eval_batched)(NULL, 0, NULL, 0, NULL, NULL, 0, N), TMK_OK, "%s nchannels=0, everything NULL", fb);
    EXPECT(API(spline_sample)(NULL, 0, NULL, 0, 0, NULL, 0), TMK_OK, "%s nout=0, everything NULL or 0", fs);
    /* NULL in each position */
    REFUSED(API(spline_eval)(NULL, 1, P, NP, U, O, N), TMK_ERR_NULL, "%s NULL basis", f);
    REFUSED(API(spline_eval)(m, 1, NULL, NP, U, O, N), TMK_ERR_NULL, "%s NULL points", f);
    REFUSED(API(spline_eval)(m, 1, P, NP, NULL, O, N), TMK_ERR_NULL, "%s NULL u", f);
    REFUSED(API(spline_eval)(m, 1, P, NP, U, NULL, N), TMK_ERR_NULL, "%s NULL out", f);
    REFUSED(API(spline_eval)(m, 1, P, 3, NULL, O, N), TMK_ERR_NULL, "%s NULL u and npoints 3 (NULL first)", f);
    REFUSED(API(spline_eval_batched)(NULL, 1, pp, NP, U, oo, 3, N), TMK_ERR_NULL, "%s NULL basis", fb);
    REFUSED(API(spline_eval_batched)(m, 1, NULL, NP, U, oo, 3, N), TMK_ERR_NULL, "%s NULL points array", fb);
    REFUSED(API(spline_eval_batched)(m, 1, pp, NP, NULL, oo, 3, N), TMK_ERR_NULL, "%s NULL u", fb);
    REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, NULL, 3, N), TMK_ERR_NULL, "%s NULL out array", fb);
    for (int c = 0; c < 3; c++) {
        const R *p2[3] = {pp[0], pp[1], pp[2]};
        R *o2[3] = {oo[0], oo[1], oo[2]};
        p2[c] = NULL;
        REFUSED(API(spline_eval_batched)(m, 1, p2, NP, U, oo, 3, N), TMK_ERR_NULL, "%s NULL points[%d]", fb, c);
        o2[c] = NULL;
        REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, o2, 3, N), TMK_ERR_NULL, "%s NULL out[%d]", fb, c);
    }
    REFUSED(API(spline_sample)(NULL, 1, P, NP, 2, O, 15), TMK_ERR_NULL, "%s NULL basis", fs);
    REFUSED(API(spline_sample)(m, 1, NULL, NP, 2, O, 15), TMK_ERR_NULL, "%s NULL points", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, NULL, 15), TMK_ERR_NULL, "%s NULL out", fs);
    /* spline shapes: npoints < 4, step 0, (npoints - 4) % step != 0, nseg >= 2^31 and points
     * bytes past PTRDIFF_MAX (with P standing in for a huge array: a refused call reads nothing) */
    struct { size_t step, np; const char *what; } shapes[] = {
        {1, 0, "npoints 0"}, {1, 1, "npoints 1"}, {1, 3, "npoints 3"}, {0, NP, "step 0"},
        {4, NP, "step 4, npoints 10 ((npoints-4) % step = 2)"}, {3, 8, "step 3, npoints 8"},
        {3, 3, "step 3, npoints 3"}, {1, 4 + BIGP - 1, "step 1, nseg = 2^31"},
        {3, 4 + 3 * (BIGP - 1), "step 3, nseg = 2^31"}, {1, 4 + 2 * BIGP, "step 1, nseg = 2^32 + 1"},
        {1, BIGN, "npoints = PTRDIFF_MAX/sizeof + 1"}, {1, SIZE_MAX, "npoints = SIZE_MAX"},
        {SIZE_MAX, NP, "step = SIZE_MAX"}, {SIZE_MAX - 3, SIZE_MAX, "npoints = SIZE_MAX, step = SIZE_MAX - 3"}};
    for (size_t q = 0; q < sizeof shapes / sizeof shapes[0]; q++) {
        const size_t st = shapes[q].step, np = shapes[q].np;
        REFUSED(API(spline_eval)(m, st, P, np, U, O, N), TMK_ERR_SIZE, "%s %s", f, shapes[q].what);
        REFUSED(API(spline_eval_batched)(m, st, pp, np, U, oo, 3, N), TMK_ERR_SIZE, "%s %s", fb, shapes[q].what);
        REFUSED(API(spline_sample)(m, st, P, np, 2, O, 15), TMK_ERR_SIZE, "%s %s", fs, shapes[q].what);
    }
    REFUSED(API(spline_eval)(m, 1, P, 3, U, P + 1, N), TMK_ERR_SIZE, "%s npoints 3 and out over points (SIZE first)", f);
    /* n and nchannels overflow */
    REFUSED(API(spline_eval)(m, 1, P, NP, U, O, BIGN), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/sizeof + 1", f);
    REFUSED(API(spline_eval)(m, 1, P, NP, U, O, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", f);
    REFUSED(API(spline_eval)(m, 1, P, NP, U, U + 1, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX and an overlap (SIZE first)", f);
    REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, oo, 3, BIGN), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/sizeof + 1", fb);
    REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, oo, PTRDIFF_MAX / sizeof(R *) + 1, N), TMK_ERR_SIZE,
            "%s nchannels = PTRDIFF_MAX/sizeof(pointer) + 1", fb);
    REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, oo, SIZE_MAX, N), TMK_ERR_SIZE, "%s nchannels = SIZE_MAX", fb);
    /* sampling sizes: nseg = 7 (step 1) */
    REFUSED(API(spline_sample)(m, 1, P, NP, 0, O, 1), TMK_ERR_SIZE, "%s per_segment 0", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, O, 14), TMK_ERR_SIZE, "%s nout = nseg*per_segment (one short)", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, O, 16), TMK_ERR_SIZE, "%s nout = nseg*per_segment + 2", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, O, SIZE_MAX), TMK_ERR_SIZE, "%s nout = SIZE_MAX", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, (size_t)SAMPLE_MAX + 1, O, 7 * ((size_t)SAMPLE_MAX + 1) + 1), TMK_ERR_SIZE,
            "%s per_segment = limit + 1, matching nout", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, SIZE_MAX, O, 1), TMK_ERR_SIZE, "%s per_segment = SIZE_MAX", fs);
#if TH_F64
    /* nseg * per_segment overflows size_t (P stands in for 2^20 + 4 points; nothing is read) */
    REFUSED(API(spline_sample)(m, 1, P, ((size_t)1 << 20) + 4, (size_t)SAMPLE_MAX, O,
                               (((size_t)1 << 20) + 1) * (size_t)SAMPLE_MAX + 1), TMK_ERR_SIZE,
            "%s nseg*per_segment + 1 wraps (nout = its wrapped value)", fs);
#endif
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, P + 3, 15), TMK_ERR_OVERLAP, "%s out over points", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, P - 14, 15), TMK_ERR_OVERLAP, "%s out's last element on points[0]", fs);
    REFUSED(API(spline_sample)(m, 1, P, NP, 2, P + NP - 1, 15), TMK_ERR_OVERLAP, "%s out starts on the last point", fs);
    /* overlaps of the single-channel call: out partially over u, out over points in any way */
    const ptrdiff_t sh[] = {1, -1, N - 1, -(N - 1)};
    for (size_t q = 0; q < 4; q++)
        REFUSED(API(spline_eval)(m, 1, P, NP, U, U + sh[q], N), TMK_ERR_OVERLAP, "%s out = u %+td", f, sh[q]);
    const ptrdiff_t shp[] = {0, 1, 3, -(ptrdiff_t)N + 1, (ptrdiff_t)NP - 1, -2};
    for (size_t q = 0; q < sizeof shp / sizeof shp[0]; q++)
        REFUSED(API(spline_eval)(m, 1, P, NP, U, P + shp[q], N), TMK_ERR_OVERLAP, "%s out = points %+td", f, shp[q]);
    REFUSED(API(spline_eval)(m, 1, P + 1, NP - 6, U, P, N), TMK_ERR_OVERLAP, "%s out covers all of points", f);
    /* batched: out[c] over u (even exactly), over any channel's points, over another output */
    for (int c = 0; c < 3; c++) {
        const ptrdiff_t s2[] = {0, 1, -1};
        for (int q = 0; q < 3; q++) {
            R *o2[3] = {oo[0], oo[1], oo[2]};
            o2[c] = U + s2[q];
            REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, o2, 3, N), TMK_ERR_OVERLAP, "%s out[%d] = u %+td", fb, c, s2[q]);
            for (int d = 0; d < 3; d++) {
                memcpy(o2, oo, sizeof o2);
                o2[c] = (R *)pp[d] + s2[q];
                REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, o2, 3, N), TMK_ERR_OVERLAP,
                        "%s out[%d] = points[%d] %+td", fb, c, d, s2[q]);
                if (d == c) continue;
                memcpy(o2, oo, sizeof o2);
                o2[c] = oo[d] + s2[q];
                REFUSED(API(spline_eval_batched)(m, 1, pp, NP, U, o2, 3, N), TMK_ERR_OVERLAP,
                        "%s out[%d] = out[%d] %+td", fb, c, d, s2[q]);
            }
        }
    }
    /* accepted: in place, adjacent; results equal the plain call's */
    for (size_t i = 0; i < 40; i++) {
        P[i] = (R)((double)i * 0.25);
        U[i] = (R)((double)(i % 9) - 0.5);
    }
    R want[N];
    EXPECT(API(spline_eval)(m, 1, P, NP, U, O, N), TMK_OK, "%s", f);
    memcpy(want, O, sizeof want);
    memcpy(O2, U, sizeof want);
    EXPECT(API(spline_eval)(m, 1, P, NP, O2, O2, N), TMK_OK, "%s out == u (in place)", f);
    TH_CHECK(memcmp(O2, want, sizeof want) == 0, "%s in place result", f);
    EXPECT(API(spline_eval)(m, 1, P, NP, U, P + NP, N), TMK_OK, "%s out starts right after points", f);
    TH_CHECK(memcmp(P + NP, want, sizeof want) == 0, "%s adjacent result", f);
    memcpy(O2 + N, P, NP * sizeof(R));
    EXPECT(API(spline_eval)(m, 1, O2 + N, NP, U, O2, N), TMK_OK, "%s out ends right before points", f);
    TH_CHECK(memcmp(O2, want, sizeof want) == 0, "%s adjacent result", f);
    const R *same[3] = {P, P, P};
    EXPECT(API(spline_eval_batched)(m, 1, same, NP, U, oo, 3, N), TMK_OK, "%s channels sharing points", fb);
    for (int c = 0; c < 3; c++) TH_CHECK(memcmp(oo[c], want, sizeof want) == 0, "%s channel %d", fb, c);
    R *adj[3] = {O2, O2 + N, O2 + 2 * N};
    EXPECT(API(spline_eval_batched)(m, 1, same, NP, U, adj, 3, N), TMK_OK, "%s outputs back to back", fb);
    EXPECT(API(spline_sample)(m, 1, P, NP, 2, P + NP, 15), TMK_OK, "%s out right after points", fs);
}

#if TH_F64
static tmk_status F(single)(int which, int null_head, const R *t, RK k, R *out, size_t n)
{
    switch (which) {
    case 0: return API(eval_reference)(null_head ? NULL : g_basis, t, k, out, n);
    case 1: return API(eval)(null_head ? NULL : g_basis, t, k, out, n);
    default: return API(eval_lut)(null_head ? NULL : g_lut, t, k, out, n);
    }
}

/* The f64 evaluation calls: the same rules as errors.c's float checks, with double sizes. */
void F(test_direct)(void)
{
    static const char *const names[3] = {NAME(eval_reference), NAME(eval), NAME(eval_lut)};
    R *T = EA + 16, *K[4], *O = EA + 512;
    for (int j = 0; j < 4; j++) K[j] = EA + 64 + 48 * j;
    const size_t BIGN = PTRDIFF_MAX / sizeof(R) + 1;
    RK k = {{K[0], K[1], K[2], K[3]}}, nk = {{NULL, NULL, NULL, NULL}};
    for (int w = 0; w < 3; w++) {
        const char *name = names[w];
        EXPECT(F(single)(w, 1, NULL, nk, NULL, 0), TMK_OK, "%s n=0, all NULL", name);
        REFUSED(F(single)(w, 1, T, k, O, N), TMK_ERR_NULL, "%s NULL basis/table", name);
        REFUSED(F(single)(w, 0, NULL, k, O, N), TMK_ERR_NULL, "%s NULL t", name);
        REFUSED(F(single)(w, 0, T, k, NULL, N), TMK_ERR_NULL, "%s NULL out", name);
        for (int j = 0; j < 4; j++) {
            RK kj = k;
            kj.k[j] = NULL;
            REFUSED(F(single)(w, 0, T, kj, O, N), TMK_ERR_NULL, "%s NULL knot %d", name, j);
        }
        REFUSED(F(single)(w, 0, NULL, k, O, BIGN), TMK_ERR_NULL, "%s NULL t and huge n", name);
        REFUSED(F(single)(w, 0, T, k, O, BIGN), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/8 + 1", name);
        REFUSED(F(single)(w, 0, T, k, O, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", name);
        REFUSED(F(single)(w, 0, T, k, T + 1, BIGN), TMK_ERR_SIZE, "%s huge n and an overlap", name);
        const ptrdiff_t shifts[] = {1, -1, N - 1, -(N - 1), 3};
        for (size_t q = 0; q < 5; q++) {
            REFUSED(F(single)(w, 0, T, k, T + shifts[q], N), TMK_ERR_OVERLAP, "%s out = t %+td", name, shifts[q]);
            for (int j = 0; j < 4; j++)
                REFUSED(F(single)(w, 0, T, k, K[j] + shifts[q], N), TMK_ERR_OVERLAP, "%s out = k%d %+td", name, j, shifts[q]);
        }
        for (int i = 0; i < 40; i++) {
            T[i] = (R)(i % 9) / 8;
            for (int j = 0; j < 4; j++) K[j][i] = (R)(i + 1) * (R)0.25 + (R)j;
        }
        R want[N], buf[N];
        EXPECT(F(single)(w, 0, T, k, O, N), TMK_OK, "%s", name);
        memcpy(want, O, sizeof want);
        memcpy(buf, T, sizeof buf);
        EXPECT(F(single)(w, 0, buf, k, buf, N), TMK_OK, "%s out == t", name);
        TH_CHECK(memcmp(buf, want, sizeof want) == 0, "%s in place over t", name);
        for (int j = 0; j < 4; j++) {
            RK kj = k;
            memcpy(buf, K[j], sizeof buf);
            kj.k[j] = buf;
            EXPECT(F(single)(w, 0, T, kj, buf, N), TMK_OK, "%s out == k%d", name, j);
            TH_CHECK(memcmp(buf, want, sizeof want) == 0, "%s in place over k%d", name, j);
        }
    }
    /* batched */
    const char *fb = NAME(eval_batched);
    RK ch[3], nch[3] = {{{NULL}}};
    for (int c = 0; c < 3; c++)
        for (int j = 0; j < 4; j++) ch[c].k[j] = K[j] + 16 * c;
    R *out[3] = {O, O + 16, O + 32}, *nout[3] = {NULL, NULL, NULL};
    EXPECT(API(eval_batched)(NULL, NULL, NULL, NULL, 3, 0), TMK_OK, "%s n=0, all NULL", fb);
    EXPECT(API(eval_batched)(NULL, NULL, NULL, NULL, 0, N), TMK_OK, "%s nchannels=0, all NULL", fb);
    EXPECT(API(eval_batched)(g_basis, T, nch, nout, 3, 0), TMK_OK, "%s n=0, NULL channel arrays", fb);
    REFUSED(API(eval_batched)(NULL, T, ch, out, 3, N), TMK_ERR_NULL, "%s NULL basis", fb);
    REFUSED(API(eval_batched)(g_basis, NULL, ch, out, 3, N), TMK_ERR_NULL, "%s NULL t", fb);
    REFUSED(API(eval_batched)(g_basis, T, NULL, out, 3, N), TMK_ERR_NULL, "%s NULL channels", fb);
    REFUSED(API(eval_batched)(g_basis, T, ch, NULL, 3, N), TMK_ERR_NULL, "%s NULL out", fb);
    for (int c = 0; c < 3; c++) {
        R *o2[3] = {out[0], out[1], out[2]};
        o2[c] = NULL;
        REFUSED(API(eval_batched)(g_basis, T, ch, o2, 3, N), TMK_ERR_NULL, "%s NULL out[%d]", fb, c);
        for (int j = 0; j < 4; j++) {
            RK c2[3] = {ch[0], ch[1], ch[2]};
            c2[c].k[j] = NULL;
            REFUSED(API(eval_batched)(g_basis, T, c2, out, 3, N), TMK_ERR_NULL, "%s NULL channel %d knot %d", fb, c, j);
        }
    }
    REFUSED(API(eval_batched)(g_basis, T, ch, out, 3, BIGN), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/8 + 1", fb);
    REFUSED(API(eval_batched)(g_basis, T, ch, out, 3, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", fb);
    REFUSED(API(eval_batched)(g_basis, T, ch, out, PTRDIFF_MAX / sizeof(RK) + 1, N), TMK_ERR_SIZE,
            "%s nchannels = PTRDIFF_MAX/sizeof(knots) + 1", fb);
    REFUSED(API(eval_batched)(g_basis, T, ch, out, SIZE_MAX, N), TMK_ERR_SIZE, "%s nchannels = SIZE_MAX", fb);
    for (int c = 0; c < 3; c++) {
        const ptrdiff_t sh[] = {0, 1, -1, N - 1};
        for (int q = 0; q < 4; q++) {
            R *o2[3];
            memcpy(o2, out, sizeof o2);
            o2[c] = T + sh[q];
            REFUSED(API(eval_batched)(g_basis, T, ch, o2, 3, N), TMK_ERR_OVERLAP, "%s out[%d] = t %+td", fb, c, sh[q]);
            for (int d = 0; d < 3; d++) {
                for (int j = 0; j < 4; j++) {
                    if (d == c && sh[q] == 0) continue;
                    memcpy(o2, out, sizeof o2);
                    o2[c] = (R *)ch[d].k[j] + sh[q];
                    REFUSED(API(eval_batched)(g_basis, T, ch, o2, 3, N), TMK_ERR_OVERLAP,
                            "%s out[%d] = channel %d knot %d %+td", fb, c, d, j, sh[q]);
                }
                if (d == c) continue;
                memcpy(o2, out, sizeof o2);
                o2[c] = out[d] + sh[q];
                REFUSED(API(eval_batched)(g_basis, T, ch, o2, 3, N), TMK_ERR_OVERLAP, "%s out[%d] = out[%d] %+td", fb, c, d, sh[q]);
            }
        }
    }
}
#endif

#undef EA
#undef SAMPLE_MAX
#undef NAME
#include "elem_end.h"
