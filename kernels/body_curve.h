/* body_curve.h -- the curve kernel (Horner on per-segment coefficients, value and derivatives, interleaved out); body_tmpl.h includes it once per element type. */
/* In body_tmpl.h's scope (T_S, T_V, T_O, T_L, T_FN, spline_t, load_u). The segment and tau of a
 * vector of parameters come from the spline code (clamped, NaN-safe offsets, exact tau). Then:
 * one coordinate (dim 1): lanes are samples, fetch4 brings a3..a0 of every lane's segment, Horner
 * runs on whole vectors; more coordinates: a point at a time, each four coordinates one quad
 * (qf/qd of the ISA header), so a point costs four loads a quad and no transposes. Horner in one
 * fixed order for every path (h1 = a3 t + a2, h2 = h1 t + a1, value = h2 t + a0; d/du =
 * g t + h2 with g = a3 t + h1; d2/du2 = 2 (a3 t + g)), so a coordinate's result does not depend
 * on the path (lanes or quads), the lane, or the ISA within a fusedness group. */

#define T_QPFX_f32 qf
#define T_QPFX_f64 qd
#define T_Q TMK_XCAT(T_QPFX_, T_SFX)
#define T_QO(op) TMK_XCAT(T_Q, _##op)

/* Value and derivatives by Horner and its derivative recurrence: with h1 = a3 t + a2,
 * h2 = h1 t + a1, v = h2 t + a0, the derivatives are v' = g t + h2 with g = a3 t + h1, and
 * v'' = 2 (a3 t + g). The same op order serves vectors (ops O) and quads (ops Q). */
#define T_CURVE_ORDERS(O, TY, a3, a2, a1, a0, t, nd, r)                                        \
    do {                                                                                       \
        const TY h1_ = O(fma)(a3, t, a2), h2_ = O(fma)(h1_, t, a1);                            \
        (r)[0] = O(fma)(h2_, t, a0);                                                           \
        if ((nd) >= 1) {                                                                       \
            const TY g_ = O(fma)(a3, t, h1_);                                                  \
            (r)[1] = O(fma)(g_, t, h2_);                                                       \
            if ((nd) >= 2) (r)[2] = O(mul)(O(set1)((T_S)2), O(fma)(a3, t, g_));                \
        }                                                                                      \
    } while (0)

/* One coordinate: a vector of rem samples (rem <= T_L) starting at sample i. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(curve1_vec)(const T_S *TMK_RESTRICT coeffs, T_V useg, T_V ulast,
                                    const T_S *u, size_t i, size_t rem, int nd, T_S *const *out,
                                    size_t stride)
{
    size_t off[T_L];
    const T_V t = T_FN(spline_t)(T_FN(load_u)(u + i, rem), useg, ulast, 4, off);
    T_V a[4], r[3];
    T_O(fetch4)(coeffs, off, a);
    T_CURVE_ORDERS(T_O, T_V, a[0], a[1], a[2], a[3], t, nd, r);
    for (int o = 0; o <= nd; o++) {
        T_S *p = out[o] + i * stride;
        if (stride == 1) {
            if (rem == T_L) T_O(storeu)(p, r[o]);
            else T_O(store_partial)(p, r[o], rem);
        } else {
            T_S buf[T_L];
            T_O(storeu)(buf, r[o]);
            for (size_t l = 0; l < rem; l++) p[l * stride] = buf[l];
        }
    }
}

/* Several coordinates: the points of a vector of rem samples from sample i, nq quads a point.
 * whole (a constant where inlined): every quad may be stored whole -- the output is contiguous
 * (stride == dim) and none of these points is the last, so a quad's elements past dim are the
 * next point's first coordinates, which that point's own stores overwrite next. Otherwise the
 * last quad stores only its dim - 4q elements. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(curveq_vec)(const T_S *TMK_RESTRICT coeffs, size_t dim, size_t nq,
                                    T_V useg, T_V ulast, const T_S *u, size_t i, size_t rem,
                                    int whole, int nd, T_S *const *out, size_t stride)
{
    size_t off[T_L];
    const size_t pad = 4 * nq;
    T_S tau[T_L];
    T_O(storeu)(tau, T_FN(spline_t)(T_FN(load_u)(u + i, rem), useg, ulast, 4 * pad, off));
    for (size_t l = 0; l < rem; l++) {
        const T_S *c = coeffs + off[l];
        const T_Q t = T_QO(set1)(tau[l]);
        const size_t g = i + l;
        for (size_t q = 0; q < nq; q++) {
            T_Q r[3];
            T_CURVE_ORDERS(T_QO, T_Q, T_QO(loadu)(c + 4 * q), T_QO(loadu)(c + pad + 4 * q),
                           T_QO(loadu)(c + 2 * pad + 4 * q), T_QO(loadu)(c + 3 * pad + 4 * q), t, nd, r);
            for (int o = 0; o <= nd; o++) {
                T_S *p = out[o] + g * stride + 4 * q;
                if (whole || q + 1 < nq) T_QO(storeu)(p, r[o]);
                else T_QO(store_n)(p, r[o], dim - 4 * q);
            }
        }
    }
}

/* The loops, with nd and (for dim <= 4) nq constant where inlined. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void T_FN(curve_loop)(const T_S *TMK_RESTRICT coeffs, size_t dim, size_t nq, T_V useg,
                                    T_V ulast, const T_S *u, size_t n, int nd, T_S *const *out,
                                    size_t stride)
{
    size_t i = 0;
    if (dim == 1) {
        if (stride == 1) /* whole vectors of contiguous output: a loop of one path */
            for (; i + T_L <= n; i += T_L) T_FN(curve1_vec)(coeffs, useg, ulast, u, i, T_L, nd, out, 1);
        for (; i < n; i += T_L)
            T_FN(curve1_vec)(coeffs, useg, ulast, u, i, n - i < T_L ? n - i : T_L, nd, out, stride);
        return;
    }
    if (stride == dim)
        for (; i + T_L < n; i += T_L)
            T_FN(curveq_vec)(coeffs, dim, nq, useg, ulast, u, i, T_L, 1, nd, out, stride);
    for (; i < n; i += T_L)
        T_FN(curveq_vec)(coeffs, dim, nq, useg, ulast, u, i, n - i < T_L ? n - i : T_L, 0, nd, out, stride);
}

/* One function a dim class (1: lanes are samples; q1: one quad a point, dim 2-4; qn: more) and
 * order count, each a symbol of its own, so that scripts/tmk_loops.py can find each loop for the
 * model report (noclone keeps the name). */
#if defined(__GNUC__) && !defined(__clang__)
#define T_CURVE_OWN __attribute__((noinline, noclone))
#elif defined(__GNUC__)
#define T_CURVE_OWN __attribute__((noinline))
#else
#define T_CURVE_OWN
#endif
#define T_CURVE_FN(CLASS, NQ, ND)                                                               \
    static T_CURVE_OWN void T_FN(curve##CLASS##_d##ND)(const T_S *TMK_RESTRICT coeffs, size_t dim, \
                                                       size_t nq, T_S nseg_down, T_S last_down, \
                                                       const T_S *u, size_t n, T_S *const *out, \
                                                       size_t stride)                           \
    {                                                                                           \
        (void)nq;                                                                               \
        T_FN(curve_loop)(coeffs, dim, NQ, T_O(set1)(nseg_down), T_O(set1)(last_down), u, n, ND, \
                         out, stride);                                                          \
    }
#define T_CURVE_FNS(ND) T_CURVE_FN(1, 0, ND) T_CURVE_FN(q1, 1, ND) T_CURVE_FN(qn, nq, ND)
T_CURVE_FNS(0)
T_CURVE_FNS(1)
T_CURVE_FNS(2)
#undef T_CURVE_FNS
#undef T_CURVE_FN
#undef T_CURVE_OWN

static TMK_CURVE_SIG(T_FN(curve), T_S)
{
    const size_t nq = dim == 1 ? 0 : TMK_CURVE_PAD(dim) / 4;
#define T_CURVE_CASE(ND)                                                                        \
    if (dim == 1) T_FN(curve1_d##ND)(coeffs, 1, 0, nseg_down, last_down, u, n, out, out_stride); \
    else if (nq == 1) T_FN(curveq1_d##ND)(coeffs, dim, 1, nseg_down, last_down, u, n, out, out_stride); \
    else T_FN(curveqn_d##ND)(coeffs, dim, nq, nseg_down, last_down, u, n, out, out_stride);
    switch (nderiv) {
    case 0: T_CURVE_CASE(0) break;
    case 1: T_CURVE_CASE(1) break;
    default: T_CURVE_CASE(2) break;
    }
#undef T_CURVE_CASE
}

#undef T_CURVE_ORDERS
#undef T_QO
#undef T_Q
#undef T_QPFX_f64
#undef T_QPFX_f32
