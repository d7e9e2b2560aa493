/* input.c -- the fuzz input: a byte reader that never runs dry, value generators per precision, and the decoding every case shares (entry, ISA, basis, sizes, offsets, styles). */
/*
 * The decoding reads bytes in a fixed order, so that an input (and every seed in fuzz/corpus) keeps
 * its meaning: change the order or the number of bytes a field takes and every seed decodes into
 * another case. A new field goes after the fields of the case it belongs to, in its driver.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fuzz.h"
#include "testing.h" /* TMK_STREAM_MIN_N: the size from which direct kernels stream */

/* ---- Reader --------------------------------------------------------------------------------- */

void src_init(fz_src *r, const uint8_t *p, size_t n)
{
    uint64_t h = 0xcbf29ce484222325u; /* FNV-1a */
    for (size_t i = 0; i < n; i++) h = (h ^ p[i]) * 0x100000001b3u;
    r->p = p;
    r->left = n;
    r->s = h | 1;
}

FZ_HOT uint8_t src_u8(fz_src *r)
{
    if (r->left) {
        r->left--;
        return *r->p++;
    }
    r->s ^= r->s << 13;
    r->s ^= r->s >> 7;
    r->s ^= r->s << 17;
    return (uint8_t)(r->s >> 29);
}

uint32_t src_u16(fz_src *r) { return (uint32_t)src_u8(r) | (uint32_t)src_u8(r) << 8; }
uint32_t src_u32(fz_src *r) { return src_u16(r) | src_u16(r) << 16; }
uint64_t src_u64(fz_src *r) { return (uint64_t)src_u32(r) | (uint64_t)src_u32(r) << 32; }

/* ---- Precisions ----------------------------------------------------------------------------- */

FZ_HOT static long double get_f32(const void *a, size_t i) { return ((const float *)a)[i]; }

static float f32_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* Zeros, ones, the edges of the normal and subnormal ranges, +-FLT_MAX, +-Inf, quiet and
 * signalling NaNs with payloads and both signs, the neighbours of 1, and t whose cube under- or
 * overflows. */
static const uint32_t f32_specials[] = {
    0x00000000, 0x80000000, 0x3f800000, 0xbf800000, 0x3f000000, 0x40000000, 0x00800000,
    0x80800000, 0x00000001, 0x807fffff, 0x7f7fffff, 0xff7fffff, 0x7f800000, 0xff800000,
    0x7fc00000, 0x7f800001, 0x7fdeadbe, 0xffc00001, 0x3f7fffff, 0x3f800001, 0x1e3ce508,
    0x60ad78ec, 0x1a000000, 0x55000000, 0x0da24260, 0x7f61b1e6, 0x000116c2, 0xbf7fffff,
};
#define NSPECIAL (sizeof f32_specials / sizeof f32_specials[0])

FZ_HOT static float gen1_f32(fz_src *r, const fz_style *st)
{
    switch (st->style) {
    case ST_RAW: return f32_bits(src_u32(r));
    case ST_SCALED: {
        const uint32_t u = src_u32(r);
        const float x = ldexpf((float)(u >> 8) * 0x1p-24f, st->param);
        return (u & 1) ? -x : x;
    }
    case ST_UNIT: {
        const uint32_t u = src_u32(r);
        if ((u & 0xff) == 0) return (u & 0x100) ? 1.0f : 0.0f;
        return (float)(u >> 8) * 0x1p-24f;
    }
    case ST_SPECIAL: return f32_bits(f32_specials[src_u8(r) % NSPECIAL]);
    case ST_MIXED: {
        const uint8_t b = src_u8(r);
        if (b < 24) return f32_bits(f32_specials[b % NSPECIAL]);
        fz_style s = *st;
        s.style = ST_SCALED;
        return gen1_f32(r, &s);
    }
    case ST_INT: return (float)(int8_t)src_u8(r);
    default: {
        float f;
        memcpy(&f, st->konst, sizeof f);
        return f;
    }
    }
}

FZ_HOT static void gen_f32(fz_src *r, const fz_style *st, void *dst, size_t n)
{
    float *d = dst;
    for (size_t i = 0; i < n; i++) d[i] = gen1_f32(r, st);
}

FZ_HOT static void put_f32(void *a, size_t i, long double v, int below)
{
    const float f = (float)v;
    ((float *)a)[i] = below ? nextafterf(f, -INFINITY) : f;
}

const fz_prec fz_f32 = {
    "f32", sizeof(float), TC_F32, (size_t)1 << 24, get_f32, put_f32, gen_f32, {0xa5, 0xa5, 0xe5, 0x7f},
};

FZ_HOT static long double get_f64(const void *a, size_t i) { return ((const double *)a)[i]; }

static double f64_bits(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

/* As for f32, at double's edges, plus float's edges (a double input may well hold one). */
static const uint64_t f64_specials[] = {
    0x0000000000000000, 0x8000000000000000, 0x3ff0000000000000, 0xbff0000000000000,
    0x3fe0000000000000, 0x4000000000000000, 0x0010000000000000, 0x8010000000000000,
    0x0000000000000001, 0x800fffffffffffff, 0x7fefffffffffffff, 0xffefffffffffffff,
    0x7ff0000000000000, 0xfff0000000000000, 0x7ff8000000000000, 0x7ff0000000000001,
    0x7ffdeadbeefdead0, 0xfff8000000000001, 0x3fefffffffffffff, 0x3ff0000000000001,
    0x3bc79ca10c924223, 0x4415af1d78b58c40, 0x2a50000000000000, 0x5550000000000000,
    0x3810000000000000, 0x47efffffe0000000, 0x36a0000000000000, 0xbfefffffffffffff,
};
#define NSPECIAL64 (sizeof f64_specials / sizeof f64_specials[0])

FZ_HOT static double gen1_f64(fz_src *r, const fz_style *st)
{
    switch (st->style) {
    case ST_RAW: return f64_bits(src_u64(r));
    case ST_SCALED: {
        const uint64_t u = src_u64(r);
        const double x = ldexp((double)(u >> 11) * 0x1p-53, st->param * 8);
        return (u & 1) ? -x : x;
    }
    case ST_UNIT: {
        const uint64_t u = src_u64(r);
        if ((u & 0xff) == 0) return (u & 0x100) ? 1.0 : 0.0;
        return (double)(u >> 11) * 0x1p-53;
    }
    case ST_SPECIAL: return f64_bits(f64_specials[src_u8(r) % NSPECIAL64]);
    case ST_MIXED: {
        const uint8_t b = src_u8(r);
        if (b < 24) return f64_bits(f64_specials[b % NSPECIAL64]);
        fz_style s = *st;
        s.style = ST_SCALED;
        return gen1_f64(r, &s);
    }
    case ST_INT: return (double)(int8_t)src_u8(r);
    default: {
        double d;
        memcpy(&d, st->konst, sizeof d);
        return d;
    }
    }
}

FZ_HOT static void gen_f64(fz_src *r, const fz_style *st, void *dst, size_t n)
{
    double *d = dst;
    for (size_t i = 0; i < n; i++) d[i] = gen1_f64(r, st);
}

static void konst_f64(fz_src *r, fz_style *st)
{
    fz_style s = {ST_MIXED, st->param / 8, {0}};
    const double d = gen1_f64(r, &s);
    memcpy(st->konst, &d, sizeof d);
}

FZ_HOT static void put_f64(void *a, size_t i, long double v, int below)
{
    const double d = (double)v;
    ((double *)a)[i] = below ? nextafter(d, -INFINITY) : d;
}

const fz_prec fz_f64 = {
    "f64", sizeof(double), TC_F64, (size_t)1 << 53, get_f64, put_f64, gen_f64,
    {0xa5, 0xa5, 0xa5, 0xa5, 0xa5, 0xa5, 0xfc, 0x7f},
};

/* ---- Decoding ------------------------------------------------------------------------------- */

static tmk_basis builtin(int which, double c)
{
    switch (which % 5) {
    case 0: return tmk_basis_bezier();
    case 1: return tmk_basis_catmull_rom();
    case 2: return tmk_basis_bspline();
    case 3: return tmk_basis_hermite();
    default: return tmk_basis_cardinal(c);
    }
}

static void decode_basis(fz_src *r, fz_case *c)
{
    const uint8_t sel = src_u8(r) % 10, which = src_u8(r);
    fz_style st = {ST_MIXED, (int)(int8_t)src_u8(r) / 8, {0}};
    const double cc = gen1_f32(r, &st);
    static const char *const names[5] = {"bezier", "catmull-rom", "bspline", "hermite", "cardinal"};
    c->m = builtin(which, cc);
    snprintf(c->mdesc, sizeof c->mdesc, "%s", names[which % 5]);
    if (sel <= 4) return;
    if (sel == 5 || sel == 6) {
        c->m = tmk_basis_derivative(&c->m);
        if (sel == 6) c->m = tmk_basis_derivative(&c->m);
        snprintf(c->mdesc, sizeof c->mdesc, "d%s/dt %s", sel == 6 ? "2" : "", names[which % 5]);
        return;
    }
    if (sel == 7) { /* a built-in scaled by a power of two, far into or past float's range */
        const int e = (int)(int8_t)src_u8(r) * 2;
        for (int i = 0; i < 16; i++) c->m.m[i / 4][i % 4] = ldexp(c->m.m[i / 4][i % 4], e);
        snprintf(c->mdesc, sizeof c->mdesc, "%s * 2^%d", names[which % 5], e);
        return;
    }
    /* Raw entries, some forced to zero so that zero rows and columns occur. */
    const uint8_t mstyle = src_u8(r) % 4;
    const int param = (int)(int8_t)src_u8(r) * 4;
    const uint32_t zero = sel == 8 ? src_u16(r) : 0;
    for (int i = 0; i < 16; i++) {
        double v;
        switch (mstyle) {
        case 0: v = (int8_t)src_u8(r) / 4.0; break;
        case 1: {
            fz_style s = {ST_MIXED, param / 8, {0}};
            v = gen1_f32(r, &s);
            break;
        }
        case 2: {
            const uint64_t u = src_u64(r);
            memcpy(&v, &u, sizeof v);
            break;
        }
        default: {
            const uint32_t u = src_u32(r);
            v = ldexp((double)(u >> 1) * 0x1p-31, param);
            if (u & 1) v = -v;
        }
        }
        c->m.m[i / 4][i % 4] = ((zero >> i) & 1) ? 0.0 : v;
    }
    snprintf(c->mdesc, sizeof c->mdesc, "raw style %d param %d zero %#x", mstyle, param, zero);
}

static void decode_style(fz_src *r, const fz_prec *p, fz_style *st)
{
    st->style = src_u8(r) % ST_COUNT;
    st->param = (int)(int8_t)src_u8(r);
    /* ST_CONST: a mixed value, so specials are common */
    if (p->esz == sizeof(double)) {
        konst_f64(r, st);
    } else {
        fz_style raw = {ST_MIXED, st->param / 4, {0}};
        const float f = gen1_f32(r, &raw);
        memcpy(st->konst, &f, sizeof f);
    }
}

FZ_HOT static void tile(void *a, size_t esz, size_t period, size_t n)
{
    for (size_t done = period; done < n;) {
        const size_t chunk = done < n - done ? done : n - done;
        memcpy((unsigned char *)a + done * esz, a, chunk * esz);
        done += chunk;
    }
}

void *fz_draw(fz_src *r, const fz_prec *p, const fz_style *st, size_t period, size_t n)
{
    void *a = malloc((n ? n : 1) * p->esz);
    if (!a) fz_fail("out of memory for %zu elements", n);
    p->gen(r, st, a, period);
    tile(a, p->esz, period, n);
    return a;
}

void fz_decode(fz_src *r, fz_case *c)
{
    memset(c, 0, sizeof *c);
    c->e = fz_entry_at(src_u8(r), &c->drv);
    c->isa_req = (int)(src_u8(r) % 8) - 1; /* -1 .. 6: also out-of-range values */
    c->spec = src_u8(r) >= 64;
    decode_basis(r, c);
    c->drv->decode(r, c);
}

void fz_decode_layout(fz_src *r, fz_case *c)
{
    const fz_prec *p = c->e->prec;
    const unsigned flags = c->e->flags;
    const uint8_t nb = src_u8(r);
    if (nb == 255 && (flags & FZ_F_STREAM))
        c->n = TMK_STREAM_MIN_N + src_u8(r); /* the streaming path, with every head length */
    else if (nb >= 224)
        c->n = src_u16(r) % FZ_MAX_N;
    else
        c->n = nb;
    c->nch = flags & FZ_F_CHANNELS ? 1 + src_u8(r) % FZ_MAX_CH : 1;
    /* Batched calls stream past TMK_STREAM_MIN_N channel-samples (when the outputs share their
     * distance from a vector boundary): just past it, with every head length. One such case costs
     * about a second, so only an eighth of the nb == 255 batched inputs take it (the mutants of a
     * big seed would otherwise crowd the test command's fixed run). */
    if (nb == 255 && (flags & FZ_F_STREAM_CH) && src_u8(r) < 32)
        c->n = (TMK_STREAM_MIN_N + c->nch - 1) / c->nch + c->n % 64;

    const uint8_t eb = src_u8(r);
    static const size_t odd_entries[] = {0, 1, 2, 3, 4, 5, TMK_LUT_MAX_ENTRIES,
                                         TMK_LUT_MAX_ENTRIES + 1, SIZE_MAX};
    if (eb < 240)
        c->entries = 2 + src_u16(r) % 4096;
    else
        c->entries = odd_entries[eb % (sizeof odd_entries / sizeof odd_entries[0])];

    const uint8_t ob = src_u8(r);
    c->overlap = (ob < 40 && c->n >= 2 && c->n <= FZ_MAX_N) ? 1 + ob % 7 : 0;
    c->ov_c = (int)(src_u8(r) % c->nch);
    c->ov_d = (int)((c->ov_c + 1 + src_u8(r) % (c->nch > 1 ? c->nch - 1 : 1)) % c->nch);
    c->ov_j = src_u8(r) % 5; /* 0: t, 1 + j: knot j */
    if (c->n >= 2) {
        const long mag = 1 + (long)(src_u16(r) % (c->n - 1));
        c->ov_shift = (src_u8(r) & 1) ? -mag : mag;
    }
    for (size_t ch = 0; ch < c->nch; ch++) {
        const uint8_t b = src_u8(r);
        c->inplace[ch] = b < 48 ? (int)(b % 5) : -1; /* the driver drops what its entries refuse */
    }

    c->off_t = src_u8(r) & 15;
    for (size_t ch = 0; ch < c->nch; ch++) {
        c->off_out[ch] = src_u8(r) & 15;
        for (int j = 0; j < 4; j++) c->off_k[ch][j] = src_u8(r) & 15;
    }
    decode_style(r, p, &c->st_t);
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++) decode_style(r, p, &c->st_k[ch][j]);
}

void fz_decode_t(fz_src *r, fz_case *c)
{
    /* Past the cache-sized cases, tile a prime period: every sample still sits in every lane and
     * alignment, and the long double work stays that of one period. */
    c->period = c->n > FZ_MAX_N ? 4099 : c->n;
    c->t = fz_draw(r, c->e->prec, &c->st_t, c->period, c->n);
}

void fz_free_case(fz_case *c)
{
    free(c->t);
    for (size_t ch = 0; ch < c->nch; ch++) free(c->pts[ch]);
    for (size_t ch = 0; ch < c->nch; ch++)
        for (int j = 0; j < 4; j++) free(c->k[ch][j]);
    free(c->ext);
}

void fz_print_case(const fz_case *c)
{
    fprintf(stderr,
            "case: %s on %s, n=%zu nch=%zu entries=%zu basis=%s overlap=%d (shift %ld) "
            "inplace=%d, styles t %d/%d k0 %d/%d, offsets t %u out %u\n",
            c->e->name, fz_cur_isa, c->n, c->nch, c->entries, c->mdesc, c->overlap, c->ov_shift,
            c->inplace[0], c->st_t.style, c->st_t.param, c->st_k[0][0].style,
            c->st_k[0][0].param, c->off_t, c->off_out[0]);
    if (c->drv->describe) c->drv->describe(c);
    for (int r = 0; r < 4; r++)
        fprintf(stderr, "  M[%d] = %a %a %a %a\n", r, c->m.m[r][0], c->m.m[r][1], c->m.m[r][2],
                c->m.m[r][3]);
}
