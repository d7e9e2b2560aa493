/* body_arclen_build.h -- the arc-length builder's dense steps (kernel_abi.h's TMK_ARCLEN_STAGE_SIG) over the double ops; body.h includes it once. */
/* A vector holds one try a lane, and every lane does that try's operations in one fixed order,
 * each product and sum rounded on its own (no vd_fma), so that the tables are the same bits on
 * every ISA, the scalar one included. A piece's arrays come and go four elements a lane at a time
 * (vd_fetch4, vd_put4); a short last group repeats its last piece in the spare lanes, which store
 * the same values again. */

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

/* |x| as a comparison's operand (the sign of a zero may differ from fabs's, NaN stays NaN). */
static inline vd B_FN(abs)(vd x) { return vd_max_sel(x, vd_sub(vd_set1(0.0), x)); }
/* x clamped to [-1, 1] as x < -1 ? -1 : x > 1 ? 1 : x (NaN stays NaN). */
static inline vd B_FN(clamp1)(vd x) { return vd_min_sel(vd_set1(1.0), vd_max_sel(vd_set1(-1.0), x)); }
/* ((((q5 x + q4) x + q3) x + q2) x + q1) x + q0 */
static inline vd B_FN(horner5)(const vd *q, vd x)
{
    vd p = q[5];
    for (int i = 4; i >= 0; i--) p = vd_add(vd_mul(p, x), q[i]);
    return p;
}

/* Newton's divided differences through (e_m, x_m), m <= 5, then the monomial coefficients q. */
static inline void B_FN(interp5)(const vd *e, const double *x, vd *q)
{
    vd d[6], r[6][6];
    for (int l = 1; l <= 5; l++)
        for (int m = l; m <= 5; m++) r[l][m] = vd_div(vd_set1(1.0), vd_sub(e[m], e[m - l]));
    for (int m = 0; m <= 5; m++) d[m] = vd_set1(x[m]), q[m] = vd_set1(0.0);
    for (int l = 1; l <= 5; l++)
        for (int m = 5; m >= l; m--) d[m] = vd_mul(vd_sub(d[m], d[m - 1]), r[l][m]);
    q[0] = d[5];
    for (int m = 4; m >= 0; m--) {
        for (int i = 5 - m; i >= 1; i--) q[i] = vd_sub(q[i - 1], vd_mul(e[m], q[i]));
        q[0] = vd_sub(d[m], vd_mul(e[m], q[0]));
    }
}

/* kernel_abi.h's tail numbers of c_0 .. c_M into o[0 .. 4], in tail_error's order (h: the piece's). */
static inline void B_FN(tail)(const vd *c, int M, vd h, vd *o)
{
    const vd E = vd_max_sel(B_FN(abs)(c[M - 1]), B_FN(abs)(c[M])), E2 = vd_max_sel(B_FN(abs)(c[M - 5]), B_FN(abs)(c[M - 4]));
    const vd r = vd_sqrt(vd_sqrt(vd_div(E, E2)));
    o[TMK_ARCLEN_TAIL_E] = E, o[TMK_ARCLEN_TAIL_E2] = E2;
    o[TMK_ARCLEN_TAIL_FLOOR] = vd_mul(vd_set1(0x1p-46), vd_add(B_FN(abs)(c[0]), B_FN(abs)(c[1])));
    o[TMK_ARCLEN_TAIL_R] = r;
    o[TMK_ARCLEN_TAIL_ERR] = vd_mul(vd_mul(vd_mul(vd_set1(0.5), h), E), vd_add(vd_div(r, vd_sub(vd_set1(1.0), r)), vd_set1(0.05)));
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
            vd t0[8], s = vd_set1(0.0);
            B_FN(mv)(&m->dct_c[0][0], ve, 11, 12, cc);
            B_FN(tail)(cc, 10, in[1], t0);
            for (int k = 0; k <= 10; k++) s = vd_add(s, vd_mul(cc[k], vd_set1(m->wint[k])));
            t0[TMK_ARCLEN_TAIL_MORE] = vd_mul(in[1], s), t0[6] = t0[7] = vd_set1(0.0);
            B_FN(put)(b, off, B_OFF(ve), ve, 12);
            B_FN(put)(b, off, B_OFF(cc), cc, 12);
            B_FN(put)(b, off, B_OFF(t0), t0, 8);
        } else if (stage == 1) {
            vd ve[12], vo[12], v[24], vs[11], va[10], ce[12], co[12], len[4], cc[12], cf[23], t1[8];
            B_FN(get)(b, off, B_OFF(ve), ve, 12);
            B_FN(get)(b, off, B_OFF(cc), cc, 12);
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
            for (int k = 0; k < 20; k += 2) { /* (k in order, even and odd, each from its own array) */
                s = vd_add(s, vd_mul(ce[k / 2], vd_set1(m->wint[k])));
                s = vd_add(s, vd_mul(co[k / 2], vd_set1(m->wint[k + 1])));
            }
            s = vd_add(s, vd_mul(ce[10], vd_set1(m->wint[20])));
            len[0] = vd_mul(in[1], s), len[1] = len[2] = len[3] = vd_set1(0.0);
            /* the fine tail, then float's: the integral of (the fine less the coarse truncated)
             * bounded by its antiderivative's Chebyshev coefficients, A_1 = d_0 - d_2 / 2, A_k =
             * (d_{k-1} - d_{k+1}) / (2k), each term moving by at most 2 |A_k| */
            for (int k = 0; k < 11; k++) cf[2 * k] = ce[k];
            for (int k = 0; k < 10; k++) cf[2 * k + 1] = co[k];
            cf[21] = cf[22] = vd_set1(0.0);
            B_FN(tail)(cf, 20, in[1], t1);
            for (int k = 0; k < TMK_ARCLEN_DP_f32; k++) cf[k] = vd_sub(cf[k], cc[k]);
            vd bd = vd_mul(B_FN(abs)(vd_sub(vd_mul(vd_set1(2.0), cf[0]), cf[2])), vd_set1(0.5));
            for (int k = 2; k <= 21; k++)
                bd = vd_add(bd, vd_mul(vd_mul(B_FN(abs)(vd_sub(cf[k - 1], cf[k + 1])), vd_set1(0.5)), vd_set1(1.0 / k)));
            t1[TMK_ARCLEN_TAIL_MORE] = bd, t1[6] = t1[7] = vd_set1(0.0);
            B_FN(put)(b, off, B_OFF(v), v, 24);
            B_FN(put)(b, off, B_OFF(ce), ce, 12);
            B_FN(put)(b, off, B_OFF(co), co, 12);
            B_FN(put)(b, off, B_OFF(len), len, 4);
            B_FN(put)(b, off, B_OFF(t1), t1, 8);
        } else {
            vd cc[12], ce[12], co[12], len[4], v[24], ie[12], io[12], oe[12], oo[10], y[24], p64[22], p32[8];
            B_FN(get)(b, off, B_OFF(cc), cc, 12);
            B_FN(get)(b, off, B_OFF(ce), ce, 12);
            B_FN(get)(b, off, B_OFF(co), co, 12);
            B_FN(get)(b, off, B_OFF(len), len, 4);
            B_FN(get)(b, off, B_OFF(v), v, 24);
            /* y: the integral to x_{20-j} is the whole less the integral to x_j of the reflected
             * speed (the odd part negated) */
            B_FN(mv)(&m->int_e[0][0], ce, 11, 12, ie);
            B_FN(mv)(&m->int_o[0][0], co, 10, 12, io);
            const vd sc = vd_div(in[1], len[0]), one = vd_set1(1.0), zero = vd_set1(0.0);
            for (int j = 0; j <= 10; j++) {
                y[j] = vd_sub(vd_mul(vd_add(ie[j], io[j]), sc), one);
                y[20 - j] = vd_sub(one, vd_mul(vd_sub(ie[j], io[j]), sc));
            }
            y[21] = y[22] = y[23] = zero;
            /* the polynomials: h/2 times the antiderivative, in the table's unit, and sum |c_j| */
            B_FN(mv)(&m->conv_e[0][0], ce, 11, 12, oe);
            B_FN(mv)(&m->conv_o[0][0], co, 10, 10, oo);
            vd c0 = zero;
            for (int k = 0; k < 20; k += 2) {
                c0 = vd_add(c0, vd_mul(vd_set1(m->conv0[k]), ce[k / 2]));
                c0 = vd_add(c0, vd_mul(vd_set1(m->conv0[k + 1]), co[k / 2]));
            }
            c0 = vd_add(c0, vd_mul(vd_set1(m->conv0[20]), ce[10]));
            p64[0] = c0;
            for (int j = 0; j < 11; j++) p64[2 * j + 1] = oe[j];
            for (int j = 0; j < 10; j++) p64[2 * j + 2] = oo[j];
            B_FN(mv)(&m->conv32[0][0], cc, 7, 8, p32);
            const vd hh = vd_mul(vd_set1(0.5), in[1]), un = vd_set1(m->unit32), ui = vd_set1(m->unit32_inv);
            vd c64[24], c32[8], a64[4] = {zero, zero, zero, zero}, a32[4] = {zero, zero, zero, zero};
            for (int k = 0; k < 22; k++) {
                c64[k] = vd_mul(hh, p64[k]); /* (double's unit is 1) */
                a64[0] = vd_add(a64[0], B_FN(abs)(c64[k]));
            }
            c64[22] = c64[23] = zero;
            for (int k = 0; k < 8; k++) {
                c32[k] = vd_round32(vd_mul(vd_mul(hh, p32[k]), un));
                a32[0] = vd_add(a32[0], vd_mul(B_FN(abs)(c32[k]), ui));
            }
            /* the inverse through the nodes qn, and its errors at the check nodes */
            vd e6[6], q64[8], q32[8], dx32[16], w32[16], dx64[8], bdx64[8], vlo64[8], fin64[8];
            double x6[6];
            for (int k = 0; k < 6; k++) e6[k] = y[m->qn[k]], x6[k] = m->xn[m->qn[k]];
            B_FN(interp5)(e6, x6, q64);
            for (int k = 0; k < 6; k++) q32[k] = vd_round32(q64[k]);
            q64[6] = q64[7] = q32[6] = q32[7] = zero;
            for (int c = 0; c < 15; c++) {
                const int j = m->ck32[c];
                const vd x0 = B_FN(clamp1)(B_FN(horner5)(q32, y[j]));
                const vd vhi = vd_mul(vd_set1(1.5), vd_max_sel(vd_max_sel(v[j + 1], v[j - 1]), v[j]));
                dx32[c] = B_FN(abs)(vd_sub(x0, vd_set1(m->xn[j])));
                w32[c] = vd_mul(vd_mul(hh, vhi), dx32[c]);
            }
            dx32[15] = w32[15] = zero;
            for (int c = 0; c < 7; c++) {
                const int j = m->ck64[c];
                const vd x0 = B_FN(clamp1)(B_FN(horner5)(q64, y[j]));
                const vd bl = vd_div(B_FN(abs)(vd_sub(v[j], v[j - 1])), vd_set1(m->gap[j - 1]));
                const vd br = vd_div(B_FN(abs)(vd_sub(v[j + 1], v[j])), vd_set1(m->gap[j]));
                const vd B = vd_mul(vd_set1(1.5), vd_max_sel(br, bl));
                vd dx = B_FN(abs)(vd_sub(x0, vd_set1(m->xn[j])));
                dx64[c] = dx, bdx64[c] = vd_mul(B, dx);
                vlo64[c] = vd_mul(vd_set1(0.75), vd_min_sel(vd_min_sel(v[j + 1], v[j - 1]), v[j]));
                /* (curve_arclen.c's inverse() takes these only where vlo > 0) */
                for (int it = 1; it < TMK_ARCLEN_NEWTON_f64; it++) dx = vd_mul(vd_mul(vd_div(vd_mul(vd_set1(0.5), B), vlo64[c]), dx), dx);
                fin64[c] = vd_mul(vd_mul(vd_mul(in[1], B), dx), dx);
            }
            dx64[7] = bdx64[7] = vlo64[7] = fin64[7] = zero;
            B_FN(put)(b, off, B_OFF(y), y, 24);
            B_FN(put)(b, off, B_OFF(c64), c64, 24);
            B_FN(put)(b, off, B_OFF(c32), c32, 8);
            B_FN(put)(b, off, B_OFF(abs64), a64, 4);
            B_FN(put)(b, off, B_OFF(abs32), a32, 4);
            B_FN(put)(b, off, B_OFF(q64), q64, 8);
            B_FN(put)(b, off, B_OFF(q32), q32, 8);
            B_FN(put)(b, off, B_OFF(dx32), dx32, 16);
            B_FN(put)(b, off, B_OFF(w32), w32, 16);
            B_FN(put)(b, off, B_OFF(dx64), dx64, 8);
            B_FN(put)(b, off, B_OFF(bdx64), bdx64, 8);
            B_FN(put)(b, off, B_OFF(vlo64), vlo64, 8);
            B_FN(put)(b, off, B_OFF(fin64), fin64, 8);
        }
    }
}

#undef B_OFF
#undef B_L
#undef B_FN
#undef B_CAT
#undef B_CAT_
