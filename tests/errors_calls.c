/* errors_calls.c -- errors' cases of the evaluation and spline calls: every argument error in tmk.h's order, overlaps of every shape, in place and adjacent arrays accepted. */
#include "errors.h"

const char *const status_names[8] = {"TMK_OK", "TMK_ERR_NULL", "TMK_ERR_SIZE", "TMK_ERR_OVERLAP",
                                     "TMK_ERR_UNSUPPORTED", "TMK_ERR_NOMEM", "TMK_ERR_DOMAIN", "TMK_ERR_INVALID"};
float arena[ARENA], snapshot[ARENA];
double arena64[ARENA], snapshot64[ARENA];
const tmk_basis *g_basis;
const tmk_lut *g_lut;
static const size_t BIG = PTRDIFF_MAX / sizeof(float) + 1; /* the first n whose bytes overflow */

void arm(void)
{
    for (int i = 0; i < ARENA; i++) arena[i] = th_from_bits(0x7f800001u + (uint32_t)i); /* NaN canaries */
    memcpy(snapshot, arena, sizeof arena);
    for (int i = 0; i < ARENA; i++) {
        const uint64_t b = 0x7ff0000000000001ull + (uint64_t)i;
        memcpy(&arena64[i], &b, sizeof b);
    }
    memcpy(snapshot64, arena64, sizeof arena64);
}
int untouched(void)
{
    return memcmp(snapshot, arena, sizeof arena) == 0 && memcmp(snapshot64, arena64, sizeof arena64) == 0;
}

/* Inputs that are finite (for the calls that must succeed) in their own regions of the arena. */
static float *T, *K[4], *O, *O2;
void layout(void)
{
    T = arena + 16;
    for (int j = 0; j < 4; j++) K[j] = arena + 64 + 48 * j;
    O = arena + 512;
    O2 = arena + 600;
}
static void fill_inputs(void)
{
    for (int i = 0; i < 40; i++) {
        T[i] = (float)(i % 9) / 8.0f;
        for (int j = 0; j < 4; j++) K[j][i] = (float)(i + 1) * 0.25f + (float)j;
    }
}
static tmk_knots_f32 knots(void)
{
    tmk_knots_f32 k = {{K[0], K[1], K[2], K[3]}};
    return k;
}

/* The three single-output entry points behind one signature: 0 reference, 1 direct, 2 table. */
static const char *const single_name[3] = {"tmk_eval_reference_f32", "tmk_eval_f32", "tmk_eval_lut_f32"};
static tmk_status single(int which, int null_head, const float *t, tmk_knots_f32 k, float *out, size_t n)
{
    switch (which) {
    case 0: return tmk_eval_reference_f32(null_head ? NULL : g_basis, t, k, out, n);
    case 1: return tmk_eval_f32(null_head ? NULL : g_basis, t, k, out, n);
    default: return tmk_eval_lut_f32(null_head ? NULL : g_lut, t, k, out, n);
    }
}

/* A refused call must return want and leave the whole arena as it was. */
void test_single(int w)
{
    const char *name = single_name[w];
    tmk_knots_f32 k = knots(), nk = {{NULL, NULL, NULL, NULL}};
    /* 1. n == 0: OK whatever the pointers. */
    EXPECT(single(w, 1, NULL, nk, NULL, 0), TMK_OK, "%s n=0, all NULL", name);
    EXPECT(single(w, 0, T, k, O, 0), TMK_OK, "%s n=0", name);
    EXPECT(single(w, 0, T, k, T + 1, 0), TMK_OK, "%s n=0 with an overlap", name);
    /* 2. NULL in each position. */
    REFUSED(single(w, 1, T, k, O, N), TMK_ERR_NULL, "%s NULL basis/table", name);
    REFUSED(single(w, 0, NULL, k, O, N), TMK_ERR_NULL, "%s NULL t", name);
    REFUSED(single(w, 0, T, k, NULL, N), TMK_ERR_NULL, "%s NULL out", name);
    for (int j = 0; j < 4; j++) {
        tmk_knots_f32 kj = k;
        kj.k[j] = NULL;
        REFUSED(single(w, 0, T, kj, O, N), TMK_ERR_NULL, "%s NULL knot %d", name, j);
    }
    /* NULL comes before SIZE, SIZE before overlap. */
    REFUSED(single(w, 0, NULL, k, O, BIG), TMK_ERR_NULL, "%s NULL t and huge n", name);
    REFUSED(single(w, 0, T, k, T + 1, BIG), TMK_ERR_SIZE, "%s huge n and an overlap", name);
    REFUSED(single(w, 1, T, k, T + 1, N), TMK_ERR_NULL, "%s NULL basis and an overlap", name);
    /* 3. Sizes whose bytes overflow. */
    REFUSED(single(w, 0, T, k, O, BIG), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/4 + 1", name);
    REFUSED(single(w, 0, T, k, O, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", name);
    /* 4. Overlaps: out partially over t or a knot (by one float either way, at either end). */
    const ptrdiff_t shifts[] = {1, -1, N - 1, -(N - 1), 3};
    for (size_t q = 0; q < sizeof shifts / sizeof shifts[0]; q++) {
        const ptrdiff_t s = shifts[q];
        REFUSED(single(w, 0, T, k, T + s, N), TMK_ERR_OVERLAP, "%s out = t %+td", name, s);
        for (int j = 0; j < 4; j++)
            REFUSED(single(w, 0, T, k, K[j] + s, N), TMK_ERR_OVERLAP, "%s out = k%d %+td", name, j, s);
    }
    /* Adjacent is not an overlap; exactly in place is allowed; inputs may alias each other. */
    fill_inputs();
    float want[N];
    EXPECT(single(w, 0, T, k, O, N), TMK_OK, "%s", name);
    memcpy(want, O, sizeof want);
    memcpy(O2, T, N * sizeof(float));
    memcpy(O2 + N, T, N * sizeof(float));
    EXPECT(single(w, 0, O2 + N, k, O2, N), TMK_OK, "%s out ends where t starts", name);
    TH_CHECK(memcmp(O2, want, sizeof want) == 0, "%s adjacent result", name);
    memcpy(O2, T, N * sizeof(float));
    EXPECT(single(w, 0, O2, k, O2 + N, N), TMK_OK, "%s out starts where t ends", name);
    TH_CHECK(memcmp(O2 + N, want, sizeof want) == 0, "%s adjacent result", name);
    memcpy(O2, T, N * sizeof(float));
    EXPECT(single(w, 0, O2, k, O2, N), TMK_OK, "%s out == t", name);
    TH_CHECK(memcmp(O2, want, sizeof want) == 0, "%s in place over t", name);
    for (int j = 0; j < 4; j++) {
        tmk_knots_f32 kj = k;
        memcpy(O2, K[j], N * sizeof(float));
        kj.k[j] = O2;
        EXPECT(single(w, 0, T, kj, O2, N), TMK_OK, "%s out == k%d", name, j);
        TH_CHECK(memcmp(O2, want, sizeof want) == 0, "%s in place over k%d", name, j);
    }
    tmk_knots_f32 alias = {{T, T, K[2], T}};
    EXPECT(single(w, 0, T, alias, O, N), TMK_OK, "%s inputs aliasing each other", name);
}

void test_batched(void)
{
    const tmk_basis *m = g_basis;
    tmk_knots_f32 ch[3], nch[3] = {{{NULL}}};
    /* Channel c's knots at K[j] + 8c (K arrays hold 48 floats, so the three channels are apart). */
    for (int c = 0; c < 3; c++)
        for (int j = 0; j < 4; j++) ch[c].k[j] = K[j] + 16 * c;
    float *out[3] = {O, O + 16, O + 32}, *nout[3] = {NULL, NULL, NULL};
    const char *f = "tmk_eval_batched_f32";

    EXPECT(tmk_eval_batched_f32(NULL, NULL, NULL, NULL, 3, 0), TMK_OK, "%s n=0, all NULL", f);
    EXPECT(tmk_eval_batched_f32(NULL, NULL, NULL, NULL, 0, N), TMK_OK, "%s nchannels=0, all NULL", f);
    EXPECT(tmk_eval_batched_f32(m, T, nch, nout, 3, 0), TMK_OK, "%s n=0, NULL channel arrays", f);
    REFUSED(tmk_eval_batched_f32(NULL, T, ch, out, 3, N), TMK_ERR_NULL, "%s NULL basis", f);
    REFUSED(tmk_eval_batched_f32(m, NULL, ch, out, 3, N), TMK_ERR_NULL, "%s NULL t", f);
    REFUSED(tmk_eval_batched_f32(m, T, NULL, out, 3, N), TMK_ERR_NULL, "%s NULL channels", f);
    REFUSED(tmk_eval_batched_f32(m, T, ch, NULL, 3, N), TMK_ERR_NULL, "%s NULL out", f);
    for (int c = 0; c < 3; c++) {
        float *o2[3] = {out[0], out[1], out[2]};
        o2[c] = NULL;
        REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_NULL, "%s NULL out[%d]", f, c);
        for (int j = 0; j < 4; j++) {
            tmk_knots_f32 c2[3] = {ch[0], ch[1], ch[2]};
            c2[c].k[j] = NULL;
            REFUSED(tmk_eval_batched_f32(m, T, c2, out, 3, N), TMK_ERR_NULL, "%s NULL channel %d knot %d", f, c, j);
        }
    }
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, 3, BIG), TMK_ERR_SIZE, "%s n = PTRDIFF_MAX/4 + 1", f);
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, 3, SIZE_MAX), TMK_ERR_SIZE, "%s n = SIZE_MAX", f);
    /* nchannels too large: refused before any channel entry is read (these arrays have 3). */
    const size_t bigc = PTRDIFF_MAX / sizeof(tmk_knots_f32) + 1;
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, bigc, N), TMK_ERR_SIZE, "%s nchannels = PTRDIFF_MAX/32 + 1", f);
    REFUSED(tmk_eval_batched_f32(m, T, ch, out, SIZE_MAX, N), TMK_ERR_SIZE, "%s nchannels = SIZE_MAX", f);
    /* The order: the four array pointers before sizes, per-channel pointers after them. */
    REFUSED(tmk_eval_batched_f32(m, NULL, ch, out, bigc, N), TMK_ERR_NULL, "%s NULL t, huge nchannels", f);
    REFUSED(tmk_eval_batched_f32(NULL, T, ch, out, 3, BIG), TMK_ERR_NULL, "%s NULL basis, huge n", f);
    {
        float *o2[3] = {NULL, out[1], out[2]};
        REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, BIG), TMK_ERR_SIZE, "%s NULL out[0], huge n", f);
        REFUSED(tmk_eval_batched_f32(m, T, nch, nout, bigc, N), TMK_ERR_SIZE, "%s NULL channel entries, huge nchannels", f);
        float *o3[3] = {T, out[1], NULL};
        REFUSED(tmk_eval_batched_f32(m, T, ch, o3, 3, N), TMK_ERR_NULL, "%s an overlap and a NULL out[2]", f);
    }
    /* Overlaps. */
    for (int c = 0; c < 3; c++) {
        float *o2[3];
        const ptrdiff_t shifts[] = {0, 1, -1, N - 1, -(N - 1)};
        for (size_t q = 0; q < sizeof shifts / sizeof shifts[0]; q++) {
            const ptrdiff_t s = shifts[q];
            memcpy(o2, out, sizeof o2);
            o2[c] = T + s;
            REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_OVERLAP, "%s out[%d] = t %+td", f, c, s);
            for (int d = 0; d < 3; d++)
                for (int j = 0; j < 4; j++) {
                    if (d == c && s == 0) continue; /* in place: allowed, tested below */
                    memcpy(o2, out, sizeof o2);
                    o2[c] = (float *)ch[d].k[j] + s;
                    REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_OVERLAP,
                            "%s out[%d] = channel %d knot %d %+td", f, c, d, j, s);
                }
            for (int d = 0; d < 3; d++) {
                if (d == c) continue;
                memcpy(o2, out, sizeof o2);
                o2[c] = o2[d] + s;
                REFUSED(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_ERR_OVERLAP,
                        "%s out[%d] = out[%d] %+td", f, c, d, s);
            }
        }
    }
    /* Shared input arrays: out[0] exactly its own knot, but channel 1 reads the same array. */
    {
        tmk_knots_f32 c2[3] = {ch[0], ch[1], ch[2]};
        c2[1].k[2] = c2[0].k[1];
        float *o2[3] = {(float *)c2[0].k[1], out[1], out[2]};
        REFUSED(tmk_eval_batched_f32(m, T, c2, o2, 3, N), TMK_ERR_OVERLAP,
                "%s out[0] = its own knot that channel 1 also reads", f);
    }
    /* In place and adjacent: accepted, results equal to the plain call's. */
    fill_inputs();
    float want[3][N];
    EXPECT(tmk_eval_batched_f32(m, T, ch, out, 3, N), TMK_OK, "%s", f);
    for (int c = 0; c < 3; c++) memcpy(want[c], out[c], sizeof want[c]);
    for (int j = 0; j < 4; j++) {
        tmk_knots_f32 c2[3];
        float *o2[3], copy[3][N];
        for (int c = 0; c < 3; c++) {
            c2[c] = ch[c];
            const int jj = (j + c) % 4;
            memcpy(copy[c], ch[c].k[jj], sizeof copy[c]);
            c2[c].k[jj] = copy[c];
            o2[c] = copy[c];
        }
        EXPECT(tmk_eval_batched_f32(m, T, c2, o2, 3, N), TMK_OK, "%s out[c] == own knot", f);
        for (int c = 0; c < 3; c++) TH_CHECK(memcmp(copy[c], want[c], sizeof want[c]) == 0, "%s in place channel %d", f, c);
    }
    {
        float *o2[3] = {O2, O2 + N, O2 + 2 * N}; /* back to back, no overlap */
        EXPECT(tmk_eval_batched_f32(m, T, ch, o2, 3, N), TMK_OK, "%s adjacent outputs", f);
        for (int c = 0; c < 3; c++) TH_CHECK(memcmp(o2[c], want[c], sizeof want[c]) == 0, "%s adjacent channel %d", f, c);
        tmk_knots_f32 same[3] = {ch[0], ch[0], ch[0]}; /* channels sharing inputs, distinct outputs */
        EXPECT(tmk_eval_batched_f32(m, T, same, o2, 3, N), TMK_OK, "%s channels sharing knots", f);
        for (int c = 0; c < 3; c++) TH_CHECK(memcmp(o2[c], want[0], sizeof want[0]) == 0, "%s shared knots %d", f, c);
    }
}

#define TH_F64 0
#include "errors_tmpl.h"
#undef TH_F64
#define TH_F64 1
#include "errors_tmpl.h"
#undef TH_F64
