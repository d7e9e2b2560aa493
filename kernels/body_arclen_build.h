/* body_arclen_build.h -- the arc-length builder's dense steps (kernel_abi.h's TMK_ARCLEN_STAGE_SIG) over the double ops; body.h includes it once. */
/* A vector holds one try a lane, every lane doing what src/curve_arclen.c's scalar code did before,
 * in its order; a piece's arrays come and go four elements a lane at a time (vd_fetch4, vd_put4).
 * A short last group repeats its last piece in the spare lanes, which store the same values again. */

#define B_CAT_(a, b) a##_##b
#define B_CAT(a, b) B_CAT_(a, b)
#define B_FN(name) B_CAT(tmk_arclen_##name, TMK_SUFFIX)
#define B_L VD_LANES
#define B_OFF(field) (offsetof(tmk_arclen_piece, field) / sizeof(double))

static inline void B_FN(get)(const double *b, const size_t *off, size_t field, vd *v, int k)
{
    for (int c = 0; c < k; c += 4) vd_fetch4(b + field + c, off, v + c);
}
static inline void B_FN(put)(double *b, const size_t *off, size_t field, const vd *v, int k)
{
    for (int c = 0; c < k; c += 4) vd_put4(b + field + c, off, v + c);
}

/* The speed at a + h t_j for the 12 nodes t: |C'| from the coefficients, coordinate by coordinate. */
static inline void B_FN(speeds)(const double *const *e, const vd *in, size_t dim, const double *nodes, vd *v)
{
    vd tt[12], q[12];
    for (int j = 0; j < 12; j++) tt[j] = vd_add(in[0], vd_mul(in[1], vd_set1(nodes[j]))), q[j] = vd_set1(0.0);
    for (size_t d = 0; d < dim; d++) {
        double t2[B_L], t1[B_L], t0[B_L];
        for (size_t l = 0; l < B_L; l++) t2[l] = e[l][d], t1[l] = e[l][dim + d], t0[l] = e[l][2 * dim + d];
        const vd e2 = vd_loadu(t2), e1 = vd_loadu(t1), e0 = vd_loadu(t0);
        for (int j = 0; j < 12; j++) {
            const vd g = vd_add(vd_mul(vd_add(vd_mul(e2, tt[j]), e1), tt[j]), e0);
            q[j] = vd_add(q[j], vd_mul(g, g));
        }
    }
    for (int j = 0; j < 12; j++) v[j] = vd_mul(vd_sqrt(q[j]), in[2]);
}

/* out[k] = sum over j of mt[j rows + k] in[j], j in order, from 0. */
static inline void B_FN(mv)(const double *mt, const vd *in, int ncol, int rows, vd *out)
{
    for (int k = 0; k < rows; k++) out[k] = vd_set1(0.0);
    for (int j = 0; j < ncol; j++)
        for (int k = 0; k < rows; k++) out[k] = vd_add(out[k], vd_mul(vd_set1(mt[j * rows + k]), in[j]));
}

static TMK_ARCLEN_STAGE_SIG(B_FN(stage))
{
    double *b = (double *)pieces;
    const size_t w = sizeof(tmk_arclen_piece) / sizeof(double);
    for (size_t i = 0; i < n; i += B_L) {
        const size_t r = n - i < B_L ? n - i : B_L;
        size_t off[B_L];
        const double *e[B_L];
        for (size_t l = 0; l < B_L; l++) {
            const size_t p = idx[i + (l < r ? l : r - 1)];
            off[l] = p * w, e[l] = pieces[p].e;
        }
        vd in[4];
        B_FN(get)(b, off, B_OFF(in), in, 4);
        if (stage == 0) {
            vd ve[12], cc[12];
            B_FN(speeds)(e, in, dim, m->tev, ve);
            B_FN(mv)(&m->dct_c[0][0], ve, 11, 12, cc);
            B_FN(put)(b, off, B_OFF(ve), ve, 12);
            B_FN(put)(b, off, B_OFF(cc), cc, 12);
        } else if (stage == 1) {
            vd ve[12], vo[12], v[24], vs[11], va[10], ce[12], co[12], len[4];
            B_FN(get)(b, off, B_OFF(ve), ve, 12);
            B_FN(speeds)(e, in, dim, m->tod, vo);
            for (int j = 0; j < 10; j++) v[2 * j] = ve[j], v[2 * j + 1] = vo[j];
            v[20] = ve[10], v[21] = v[22] = v[23] = vd_set1(0.0);
            for (int j = 0; j < 10; j++) vs[j] = vd_add(v[j], v[20 - j]), va[j] = vd_sub(v[j], v[20 - j]);
            vs[10] = v[10];
            B_FN(mv)(&m->dct_e[0][0], vs, 11, 12, ce);
            B_FN(mv)(&m->dct_o[0][0], va, 10, 10, co);
            co[10] = co[11] = vd_set1(0.0);
            /* the length: h times half the integral, from 0 in k order */
            vd s = vd_set1(0.0);
            for (int k = 0; k < 21; k++) s = vd_add(s, vd_mul((k & 1) ? co[k / 2] : ce[k / 2], vd_set1(m->wint[k])));
            len[0] = vd_mul(in[1], s), len[1] = len[2] = len[3] = vd_set1(0.0);
            B_FN(put)(b, off, B_OFF(v), v, 24);
            B_FN(put)(b, off, B_OFF(ce), ce, 12);
            B_FN(put)(b, off, B_OFF(co), co, 12);
            B_FN(put)(b, off, B_OFF(len), len, 4);
        } else {
            vd cc[12], ce[12], co[12], len[4], ie[12], io[12], oe[12], oo[10], y[24], p64[24], p32[8];
            B_FN(get)(b, off, B_OFF(cc), cc, 12);
            B_FN(get)(b, off, B_OFF(ce), ce, 12);
            B_FN(get)(b, off, B_OFF(co), co, 12);
            B_FN(get)(b, off, B_OFF(len), len, 4);
            /* y: the integral to x_{20-j} is the whole less the integral to x_j of the reflected
             * speed (the odd part negated) */
            B_FN(mv)(&m->int_e[0][0], ce, 11, 12, ie);
            B_FN(mv)(&m->int_o[0][0], co, 10, 12, io);
            const vd sc = vd_div(in[1], len[0]), one = vd_set1(1.0);
            for (int j = 0; j <= 10; j++) {
                y[j] = vd_sub(vd_mul(vd_add(ie[j], io[j]), sc), one);
                y[20 - j] = vd_sub(one, vd_mul(vd_sub(ie[j], io[j]), sc));
            }
            y[21] = y[22] = y[23] = vd_set1(0.0);
            B_FN(mv)(&m->conv_e[0][0], ce, 11, 12, oe);
            B_FN(mv)(&m->conv_o[0][0], co, 10, 10, oo);
            vd c0 = vd_set1(0.0);
            for (int k = 0; k < 21; k++) c0 = vd_add(c0, vd_mul(vd_set1(m->conv0[k]), (k & 1) ? co[k / 2] : ce[k / 2]));
            p64[0] = c0;
            for (int j = 0; j < 11; j++) p64[2 * j + 1] = oe[j];
            for (int j = 0; j < 10; j++) p64[2 * j + 2] = oo[j];
            p64[22] = p64[23] = vd_set1(0.0);
            B_FN(mv)(&m->conv32[0][0], cc, 7, 8, p32);
            B_FN(put)(b, off, B_OFF(y), y, 24);
            B_FN(put)(b, off, B_OFF(p64), p64, 24);
            B_FN(put)(b, off, B_OFF(p32), p32, 8);
        }
    }
}

#undef B_OFF
#undef B_L
#undef B_FN
#undef B_CAT
#undef B_CAT_
