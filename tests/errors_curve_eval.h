/* errors_curve_eval.h -- errors' curve eval part: tmk_curve_eval's checks in order, the overlap rule on fixed and random layouts against a byte-interval model, TMK_ERR_UNSUPPORTED (included once by errors_curve.c). */

#define NU 8
static const double u_vals[NU] = {0.0, 0.4, 1.0, 1.7, 2.5, 3.0, -1.0, 2.2};
static tmk_curve *cv[2][2]; /* [precision][0: dim 3 catmull-rom, 1: dim 1 closed B-spline] */
static unsigned char base_out[2][2][3][NU * 3 * 8]; /* the results in separate arrays, as bytes */

static size_t es_of(int p) { return p ? 8 : 4; }

/* Arms the arena and writes the parameters at u (then the snapshot includes them). */
static void arm_u(int p, void *u, size_t n)
{
    arm();
    for (size_t i = 0; i < n; i++) {
        const double v = u_vals[i % NU];
        const float f = (float)v;
        memcpy((unsigned char *)u + i * es_of(p), p ? (const void *)&v : (const void *)&f, es_of(p));
    }
    resnap();
}

static void make_curves(int p)
{
    tmk_curve_spec s3 = spec(TMK_CURVE_CATMULL_ROM, TMK_ENDS_OPEN, 0.5, 3), s1 = spec(TMK_CURVE_BSPLINE, TMK_ENDS_CLOSED, 0.0, 1);
    const tmk_status a = p ? tmk_curve_create_f64(&s3, place(p, pts, 6, 3, 3), 6, 3, &cv[p][0])
                           : tmk_curve_create_f32(&s3, place(p, pts, 6, 3, 3), 6, 3, &cv[p][0]);
    const tmk_status b = p ? tmk_curve_create_f64(&s1, place(p, pts, 5, 1, 1), 5, 1, &cv[p][1])
                           : tmk_curve_create_f32(&s1, place(p, pts, 5, 1, 1), 5, 1, &cv[p][1]);
    if (a != TMK_OK || b != TMK_OK) TH_FATAL("cannot create the eval curves (%d, %d)", a, b);
}

/* The separate-array results every legal layout must reproduce. */
static void make_baseline(int p)
{
    for (int k = 0; k < 2; k++) {
        unsigned char u[NU * 8];
        for (int i = 0; i < NU; i++) {
            const float f = (float)u_vals[i];
            memcpy(u + i * es_of(p), p ? (const void *)&u_vals[i] : (const void *)&f, es_of(p));
        }
        void *o[3] = {base_out[p][k][0], base_out[p][k][1], base_out[p][k][2]};
        TH_CHECK(eval(p, cv[p][k], u, NU, 2, o, k ? 1 : 3) == TMK_OK, "%s baseline", ename[p]);
    }
}

/* A call that must be refused with want and write nothing (u and outputs point into the arena,
 * already armed by the caller). */
#define CREFUSED(call, want, ...)            \
    do {                                     \
        EXPECT((call), (want), __VA_ARGS__); \
        TH_CHECK(untouched(), __VA_ARGS__);  \
    } while (0)

/* A layout that must be accepted: same bits as the baseline in every output element, and no
 * other byte of the arena changed. out[o] are byte addresses in the arena. */
static int legal(int p, int k, void *u, size_t n, int nd, unsigned char *const out[3], size_t stride, const char *desc)
{
    const size_t dim = k ? 1 : 3, es = es_of(p);
    arm_u(p, u, n);
    void *o[3] = {out[0], out[1], out[2]};
    const tmk_status st = eval(p, cv[p][k], u, n, nd, o, stride);
    EXPECT(st, TMK_OK, "%s %s", ename[p], desc);
    if (st != TMK_OK) return 0;
    int ok = 1;
    for (int q = 0; q <= nd; q++)
        for (size_t i = 0; i < n; i++)
            for (size_t d = 0; d < dim; d++) {
                unsigned char *e = out[q] + (i * stride + d) * es;
                if (memcmp(e, base_out[p][k][q] + (i % NU * dim + d) * es, es) != 0) ok = 0;
                memcpy(snap_of(p, e), e, es); /* an output: expected to change */
            }
    TH_CHECK(ok, "%s %s: the outputs differ from separate arrays", ename[p], desc);
    TH_CHECK(untouched(), "%s %s: bytes outside the output elements changed", ename[p], desc);
    return ok;
}

static void test_eval(int p)
{
    const char *nm = ename[p];
    const size_t es = es_of(p);
    make_curves(p);
    make_baseline(p);
    tmk_curve *c = cv[p][0];
    void *u = el(p, 16, 0);
    unsigned char *O = el(p, 512, 0);
    void *out[3] = {O, O + 64 * es, O + 128 * es};
    void *nul[3] = {NULL, NULL, NULL};
    /* 1. n == 0 */
    arm_u(p, u, NU);
    CREFUSED(eval(p, NULL, NULL, 0, 0, NULL, 0), TMK_OK, "%s n=0, everything NULL", nm);
    void *in_place[3] = {u, u, u};
    CREFUSED(eval(p, c, u, 0, 7, in_place, 0), TMK_OK, "%s n=0, nderiv 7, out_stride 0, out = u", nm);
    /* 2. NULL curve, u, out */
    CREFUSED(eval(p, NULL, u, NU, 0, out, 3), TMK_ERR_NULL, "%s NULL curve", nm);
    CREFUSED(eval(p, c, NULL, NU, 0, out, 3), TMK_ERR_NULL, "%s NULL u", nm);
    CREFUSED(eval(p, c, u, NU, 0, NULL, 3), TMK_ERR_NULL, "%s NULL out", nm);
    CREFUSED(eval(p, c, NULL, NU, 3, out, 3), TMK_ERR_NULL, "%s NULL u and nderiv 3", nm);
    CREFUSED(eval(p, c, u, NU, 0, NULL, 0), TMK_ERR_NULL, "%s NULL out and out_stride 0", nm);
    CREFUSED(eval(p, NULL, u, SIZE_MAX, 0, out, 3), TMK_ERR_NULL, "%s NULL curve and n = SIZE_MAX", nm);
    /* 3. nderiv, out_stride */
    static const int bad_nd[] = {-1, 3, INT_MAX, INT_MIN};
    for (int q = 0; q < 4; q++) {
        CREFUSED(eval(p, c, u, NU, bad_nd[q], out, 9), TMK_ERR_INVALID, "%s nderiv %d", nm, bad_nd[q]);
        CREFUSED(eval(p, c, u, NU, bad_nd[q], nul, 9), TMK_ERR_INVALID, "%s nderiv %d and out[0] NULL", nm, bad_nd[q]);
    }
    CREFUSED(eval(p, c, u, NU, 0, out, 2), TMK_ERR_INVALID, "%s out_stride = dim - 1", nm);
    CREFUSED(eval(p, c, u, NU, 0, out, 0), TMK_ERR_INVALID, "%s out_stride 0", nm);
    CREFUSED(eval(p, c, u, NU, 0, nul, 0), TMK_ERR_INVALID, "%s out_stride 0 and out[0] NULL", nm);
    CREFUSED(eval(p, c, u, NU, 3, in_place, 3), TMK_ERR_INVALID, "%s nderiv 3 and out = u", nm);
    /* 4. NULL out[o], o <= nderiv */
    for (int nd = 0; nd <= 2; nd++) {
        void *o[3] = {out[0], out[1], out[2]};
        o[nd] = NULL;
        CREFUSED(eval(p, c, u, NU, nd, o, 3), TMK_ERR_NULL, "%s nderiv %d, out[%d] NULL", nm, nd, nd);
        CREFUSED(eval(p, c, u, SIZE_MAX, nd, o, 3), TMK_ERR_NULL, "%s nderiv %d, out[%d] NULL and n = SIZE_MAX", nm, nd, nd);
        o[0] = nd ? u : NULL;
        CREFUSED(eval(p, c, u, NU, nd, o, 3), TMK_ERR_NULL, "%s nderiv %d, out[%d] NULL, out[0] = u", nm, nd, nd);
    }
    unsigned char *lo[3] = {O, NULL, NULL};
    legal(p, 0, u, NU, 0, lo, 3, "nderiv 0, out[1] and out[2] NULL (not read)");
    lo[1] = O + 64 * es;
    legal(p, 0, u, NU, 1, lo, 3, "nderiv 1, out[2] NULL (not read)");
    /* 5. SIZE: (n-1)*out_stride + dim overflowing */
    arm_u(p, u, NU);
    CREFUSED(eval(p, c, u, SIZE_MAX, 0, out, 3), TMK_ERR_SIZE, "%s n = SIZE_MAX", nm);
    CREFUSED(eval(p, c, u, SIZE_MAX / 3 + 1, 0, out, 3), TMK_ERR_SIZE, "%s n = SIZE_MAX/3 + 1, out_stride 3", nm);
    CREFUSED(eval(p, c, u, 2, 0, out, SIZE_MAX - 1), TMK_ERR_SIZE, "%s n = 2, out_stride SIZE_MAX - 1", nm);
    CREFUSED(eval(p, c, u, SIZE_MAX, 1, in_place, 3), TMK_ERR_SIZE, "%s n = SIZE_MAX and out = u", nm);
    /* 6. OVERLAP, element by element */
    const struct { const char *desc; ptrdiff_t u_el, u_byte; int nd; ptrdiff_t o1, o2; size_t stride, n; int k; tmk_status want; } ov[] = {
        {"out[0] = u", 0, 0, 0, 0, 0, 3, NU, 0, TMK_ERR_OVERLAP},
        {"out[0] = u + n - 1 (u's last element is out's first)", -(NU - 1), 0, 0, 0, 0, 3, NU, 0, TMK_ERR_OVERLAP},
        {"u = out[0] + (n-1)*out_stride + dim - 1 (the last output element)", 7 * 3 + 2, 0, 0, 0, 0, 3, NU, 0, TMK_ERR_OVERLAP},
        {"u right after the last output element", 7 * 3 + 3, 0, 0, 0, 0, 3, NU, 0, TMK_OK},
        {"u right before out[0]", -NU, 0, 0, 0, 0, 3, NU, 0, TMK_OK},
        {"u inside the padding of point 0 (out_stride dim + n)", 3, 0, 0, 0, 0, 3 + NU, NU, 0, TMK_OK},
        {"u one element into point 1 (padding of n - 1)", 3, 0, 0, 0, 0, 3 + NU - 1, NU, 0, TMK_ERR_OVERLAP},
        {"u at a byte offset across padding and point 1", 3, 1, 0, 0, 0, 4, 2, 0, TMK_ERR_OVERLAP},
        {"u's last element partly over out[0]'s first (byte offset)", -NU, 1, 0, 0, 0, 3, NU, 0, TMK_ERR_OVERLAP},
        {"out[1] = out[0]", 200, 0, 1, 0, 0, 3, NU, 0, TMK_ERR_OVERLAP},
        {"out[1] = out[0] + 2, out_stride 6 (orders collide)", 200, 0, 1, 2, 0, 6, NU, 0, TMK_ERR_OVERLAP},
        {"out[1] = out[0] + 3, out_stride 6 (interleaved)", 200, 0, 1, 3, 0, 6, NU, 0, TMK_OK},
        {"out[1] = out[0] + 3, out_stride 5, n 2 (order 1 meets point 1)", 200, 0, 1, 3, 0, 5, 2, 0, TMK_ERR_OVERLAP},
        {"out[1] = out[0] + 3, out_stride 5, n 1", 200, 0, 1, 3, 0, 5, 1, 0, TMK_OK},
        {"out[1] = out[0] + 6, out[2] = out[0] + 3, out_stride 9", 200, 0, 2, 6, 3, 9, NU, 0, TMK_OK},
        {"out[1] = out[0] + 3, out[2] = out[0] + 5, out_stride 9", 200, 0, 2, 3, 5, 9, NU, 0, TMK_ERR_OVERLAP},
        {"out[2] = u", 200, 0, 2, 64, 200, 3, NU, 0, TMK_ERR_OVERLAP},
        {"nderiv 0, out[1] = out[0] (not used)", 200, 0, 0, 0, 0, 3, NU, 0, TMK_OK},
        {"out[1] = out[0] + n*out_stride (adjacent arrays)", 200, 0, 1, NU * 3, 0, 3, NU, 0, TMK_OK},
        {"out[1] = out[0] - n*out_stride (adjacent, below)", 200, 0, 1, -NU * 3, 0, 3, NU, 0, TMK_OK},
        {"dim 1: out[1] = out[0] + 1, out_stride 2", 200, 0, 1, 1, 0, 2, NU, 1, TMK_OK},
        {"dim 1: out[1] = out[0] + 1, out[2] = out[0] + 2, out_stride 3", 200, 0, 2, 1, 2, 3, NU, 1, TMK_OK},
        {"dim 1: out[1] = out[0] + 1, out_stride 1, n 2", 200, 0, 1, 1, 0, 1, 2, 1, TMK_ERR_OVERLAP},
        {"dim 1: out[1] = out[0] + 1, out_stride 1, n 1", 200, 0, 1, 1, 0, 1, 1, 1, TMK_OK},
        /* n 1 does not use out_stride, so any value >= dim is allowed: SIZE_MAX fits no signed
         * type, and 2^62 elements (SIZE_MAX / 4 + 1) of 4 or 8 bytes wrap to 0 bytes */
        {"n 1, out_stride SIZE_MAX: out[1] = out[0] + 2", 200, 0, 1, 2, 0, SIZE_MAX, 1, 0, TMK_ERR_OVERLAP},
        {"n 1, out_stride SIZE_MAX: out[1] = out[0] - 2", 200, 0, 1, -2, 0, SIZE_MAX, 1, 0, TMK_ERR_OVERLAP},
        {"n 1, out_stride SIZE_MAX: out[1] = out[0] + 3", 200, 0, 1, 3, 0, SIZE_MAX, 1, 0, TMK_OK},
        {"n 1, out_stride 2^62: u right after the point", 3, 0, 0, 0, 0, SIZE_MAX / 4 + 1, 1, 0, TMK_OK},
        {"n 1, out_stride 2^62: u on the point's last element", 2, 0, 0, 0, 0, SIZE_MAX / 4 + 1, 1, 0, TMK_ERR_OVERLAP},
        {"n 1, out_stride 2^62: out[1] = out[0] + 3", 200, 0, 1, 3, 0, SIZE_MAX / 4 + 1, 1, 0, TMK_OK},
    };
    for (size_t q = 0; q < sizeof ov / sizeof ov[0]; q++) {
        unsigned char *base = el(p, 600, 0);
        unsigned char *uu = base + ov[q].u_el * (ptrdiff_t)es + ov[q].u_byte;
        unsigned char *o[3] = {base, base + ov[q].o1 * (ptrdiff_t)es, base + ov[q].o2 * (ptrdiff_t)es};
        if (ov[q].o2 == 200) o[2] = uu;
        if (ov[q].want == TMK_OK) {
            legal(p, ov[q].k, uu, ov[q].n, ov[q].nd, o, ov[q].stride, ov[q].desc);
            continue;
        }
        arm_u(p, el(p, 16, 0), NU); /* u's values do not matter to a refusal; its bytes must stay */
        void *vo[3] = {o[0], o[1], o[2]};
        CREFUSED(eval(p, cv[p][ov[q].k], uu, ov[q].n, ov[q].nd, vo, ov[q].stride), ov[q].want, "%s %s", nm, ov[q].desc);
    }
    /* The partial overlaps between outputs: a byte offset into the neighbour's element. */
    arm_u(p, u, NU);
    void *pb[3] = {O, O + 3 * es - 1, NULL};
    CREFUSED(eval(p, c, u, NU, 1, pb, 6), TMK_ERR_OVERLAP, "%s out[1] = out[0] + 3 elements - 1 byte, out_stride 6", nm);
    pb[1] = O + NU * 3 * es - 1;
    CREFUSED(eval(p, c, u, NU, 1, pb, 3), TMK_ERR_OVERLAP, "%s out[1] one byte before the end of out[0]'s last element", nm);
    pb[1] = O + 2 * es + 1;
    CREFUSED(eval(p, c, u, 1, 1, pb, 6), TMK_ERR_OVERLAP, "%s n 1: out[1] = out[0] + 2 elements + 1 byte", nm);
}

/* Random layouts: u and up to three outputs at random elements (sometimes a byte off) of one
 * region, random nderiv, n and out_stride. The model: each output element and u are byte
 * intervals; any output element meeting u or another is an overlap. */
static int meets(const unsigned char *a, size_t la, const unsigned char *b, size_t lb) { return a < b + lb && b < a + la; }
static void test_overlap_random(int p, th_rng *r)
{
    const size_t es = es_of(p);
    int seen[2] = {0, 0};
    record_on = 0;
    for (int t = 0; t < 6000; t++) {
        const int k = (int)th_below(r, 2), nd = (int)th_below(r, 3);
        const size_t dim = k ? 1 : 3, n = 1 + th_below(r, 5), stride = dim + th_below(r, 4);
        unsigned char *base = el(p, 700, 0);
        const size_t span = 3 * (n * stride + 2);
        unsigned char *uu = base + th_below(r, (uint32_t)span) * es, *o[3];
        for (int q = 0; q < 3; q++) o[q] = base + th_below(r, (uint32_t)span) * es;
        const int shift = th_below(r, 4) == 0;
        if (shift) {
            const int who = (int)th_below(r, (uint32_t)nd + 2);
            *(who ? &o[who - 1] : &uu) += 1 + th_below(r, (uint32_t)es - 1);
        }
        int overlap = 0;
        for (int q = 0; q <= nd && !overlap; q++)
            for (size_t i = 0; i < n && !overlap; i++)
                for (size_t d = 0; d < dim && !overlap; d++) {
                    const unsigned char *e = o[q] + (i * stride + d) * es;
                    if (meets(e, es, uu, n * es)) overlap = 1;
                    for (int q2 = 0; q2 < q && !overlap; q2++)
                        for (size_t i2 = 0; i2 < n && !overlap; i2++)
                            for (size_t d2 = 0; d2 < dim; d2++)
                                if (meets(e, es, o[q2] + (i2 * stride + d2) * es, es)) overlap = 1;
                }
        if (shift && !overlap) continue; /* a misaligned legal layout: not a valid C access */
        seen[overlap]++;
        char desc[160];
        snprintf(desc, sizeof desc, "random layout %d: dim %zu nderiv %d n %zu out_stride %zu u %+td out %+td %+td %+td bytes", t, dim,
                 nd, n, stride, uu - base, o[0] - base, o[1] - base, o[2] - base);
        if (!overlap) {
            legal(p, k, uu, n, nd, o, stride, desc);
            continue;
        }
        arm_u(p, el(p, 16, 0), NU);
        void *vo[3] = {o[0], o[1], o[2]};
        CREFUSED(eval(p, cv[p][k], uu, n, nd, vo, stride), TMK_ERR_OVERLAP, "%s %s", ename[p], desc);
    }
    record_on = 1;
    TH_CHECK(seen[0] > 500 && seen[1] > 500, "random layouts: %d legal, %d overlapping (want both)", seen[0], seen[1]);
    row_add("tmk_curve_eval_* random layouts (u and out[0..2] at random elements or bytes): as a byte-interval model says",
            status_names[TMK_ERR_OVERLAP]);
}

/* Run with TMK_ISA naming an ISA that cannot run: create is not dispatched; eval's earlier checks
 * keep their statuses, a valid call is TMK_ERR_UNSUPPORTED and writes nothing, until
 * tmk_isa_select succeeds. */
int errors_curve_unsupported(void)
{
    guard_init();
    make_points();
    for (int p = 0; p < 2; p++) {
        const char *nm = ename[p];
        make_curves(p);
        tmk_curve *c = cv[p][0];
        void *u = el(p, 16, 0);
        unsigned char *O = el(p, 512, 0);
        void *out[3] = {O, O + 64 * es_of(p), O + 128 * es_of(p)}, *in_place[3] = {u, u, u}, *nul[3] = {O, NULL, NULL};
        arm_u(p, u, NU);
        CREFUSED(eval(p, c, u, 0, 0, out, 3), TMK_OK, "%s TMK_ISA unavailable: n = 0", nm);
        CREFUSED(eval(p, c, NULL, NU, 0, out, 3), TMK_ERR_NULL, "%s TMK_ISA unavailable: NULL u", nm);
        CREFUSED(eval(p, c, u, NU, 3, out, 3), TMK_ERR_INVALID, "%s TMK_ISA unavailable: nderiv 3", nm);
        CREFUSED(eval(p, c, u, NU, 1, nul, 3), TMK_ERR_NULL, "%s TMK_ISA unavailable: out[1] NULL", nm);
        CREFUSED(eval(p, c, u, SIZE_MAX, 0, out, 3), TMK_ERR_SIZE, "%s TMK_ISA unavailable: n = SIZE_MAX", nm);
        CREFUSED(eval(p, c, u, NU, 0, in_place, 3), TMK_ERR_OVERLAP, "%s TMK_ISA unavailable: out = u", nm);
        CREFUSED(eval(p, c, u, NU, 2, out, 3), TMK_ERR_UNSUPPORTED, "%s TMK_ISA unavailable: valid call", nm);
    }
    TH_CHECK(tmk_isa_active() == TMK_ISA_COUNT, "tmk_isa_active() with an unavailable TMK_ISA");
    TH_CHECK(tmk_isa_select(TMK_ISA_SCALAR) == TMK_OK, "tmk_isa_select(scalar)");
    for (int p = 0; p < 2; p++) {
        make_baseline(p);
        unsigned char *o[3] = {el(p, 512, 0), el(p, 600, 0), el(p, 700, 0)};
        legal(p, 0, el(p, 16, 0), NU, 2, o, 3, "after tmk_isa_select(scalar): valid call");
        tmk_curve_destroy(cv[p][0]);
        tmk_curve_destroy(cv[p][1]);
    }
    th_guard_free(&pts_guard);
    return th_finish();
}
