/* curve_layout.c -- the memory of one fuzzed curve evaluation: where u and each order's output lie (own blocks, interleaved, side by side, moved onto each other), which elements each owns, and guarded, snapshotted blocks that show every stray write. */
#include <limits.h>
#include <stdlib.h>

#include "curve.h"

int cl_lay_out(const cl_shape *sh, int full, cl_lay *L)
{
    static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    const size_t n = sh->n, dim = sh->dim;
    memset(L, 0, sizeof *L);
    for (int r = 0; r < CL_NREG; r++) L->blk[r] = r < sh->nout || r == CL_U ? r : -1;
    if (full && n && (n - 1) > (CL_MAX_ELEMS - dim) / sh->out_stride) return 0;
    for (int o = 0; o < sh->nout; o++) L->fp[o] = full && n ? (n - 1) * sh->out_stride + dim : dim;
    L->fp[CL_U] = n;
    if (sh->lay == LAY_INTERLEAVED || (sh->lay == LAY_MOVED && (sh->perm & 1))) {
        long p = 0;
        for (int k = 0; k < 3; k++) {
            const int o = perms[sh->perm][k];
            if (o >= sh->nout) continue;
            L->blk[o] = 0, L->pos[o] = p;
            p += (long)dim + sh->gaps[k];
        }
    }
    const int t = sh->mv_to < sh->nout ? sh->mv_to : 0;
    if (sh->lay == LAY_U_BESIDE) { /* after, before, or in the padding after the first point */
        L->blk[CL_U] = L->blk[t];
        const long g = sh->gaps[0];
        L->pos[CL_U] = sh->perm % 3 == 0 ? L->pos[t] + (long)L->fp[t] + g
                       : sh->perm % 3 == 1 ? L->pos[t] - (long)n - g : L->pos[t] + (long)dim + g;
    } else if (sh->lay == LAY_MOVED) {
        const int a = sh->mv_from, b = sh->mv_to;
        const long s = sh->mv_shift != LONG_MIN ? sh->mv_shift
                       : sh->perm & 2 ? (long)L->fp[b] : -(long)L->fp[a];
        L->blk[a] = L->blk[b];
        L->pos[a] = L->pos[b] + s;
    }
    size_t total = 0;
    for (int b = 0; b < CL_NREG; b++) {
        long lo = LONG_MAX, hi = 0;
        for (int r = 0; r < CL_NREG; r++)
            if (L->blk[r] == b && L->pos[r] < lo) lo = L->pos[r];
        if (lo == LONG_MAX) continue;
        L->used[b] = 1;
        for (int r = 0; r < CL_NREG; r++)
            if (L->blk[r] == b) {
                L->pos[r] -= lo;
                if (L->pos[r] + (long)L->fp[r] > hi) hi = L->pos[r] + (long)L->fp[r];
            }
        L->blen[b] = (size_t)hi;
        total += L->blen[b];
    }
    return total <= 2 * CL_MAX_ELEMS;
}

int cl_mark(const cl_shape *sh, const cl_lay *L, uint8_t *own[CL_NREG])
{
    int twice = 0;
    for (int b = 0; b < CL_NREG; b++) own[b] = L->used[b] ? calloc(L->blen[b] + 1, 1) : NULL;
    for (int r = 0; r < CL_NREG && !twice; r++) {
        if (L->blk[r] < 0) continue;
        uint8_t *m = own[L->blk[r]] + L->pos[r];
        const size_t np = r == CL_U ? 1 : sh->n, w = r == CL_U ? sh->n : sh->dim;
        for (size_t i = 0; i < np && !twice; i++)
            for (size_t d = 0; d < w; d++) {
                uint8_t *e = &m[i * sh->out_stride + d];
                twice |= *e != 0;
                *e = (uint8_t)(1 + r);
            }
    }
    return twice;
}

void cl_mem_make(const fz_prec *p, const cl_shape *sh, const cl_lay *L, const void *u, cl_mem *M)
{
    for (int b = 0; b < CL_NREG; b++) {
        M->snap[b] = NULL;
        if (!L->used[b]) continue;
        const unsigned pre = L->blk[CL_U] == b ? sh->off_u : (sh->off_out + 5u * (unsigned)b) & 15u;
        gbuf_make(&M->g[b], p->esz, pre, L->blen[b], 0, NULL, p->canary);
    }
    for (int r = 0; r < CL_NREG; r++)
        M->ptr[r] = L->blk[r] < 0 ? NULL
                    : (unsigned char *)M->g[L->blk[r]].data + (size_t)L->pos[r] * p->esz;
    memcpy(M->ptr[CL_U], u, sh->n * p->esz);
    for (int b = 0; b < CL_NREG; b++) {
        if (!L->used[b]) continue;
        M->snap[b] = malloc(L->blen[b] * p->esz);
        memcpy(M->snap[b], M->g[b].data, L->blen[b] * p->esz);
    }
}

void cl_mem_check(const fz_prec *p, const cl_lay *L, const cl_mem *M, uint8_t *const own[CL_NREG],
                  const char *what)
{
    const size_t esz = p->esz;
    for (int b = 0; b < CL_NREG; b++) {
        if (!L->used[b]) continue;
        const unsigned char *now = M->g[b].data;
        if (!memcmp(now, M->snap[b], L->blen[b] * esz)) continue;
        for (size_t e = 0; e < L->blen[b]; e++) {
            const int r = own ? own[b][e] - 1 : -1;
            if ((r < 0 || r == CL_U) && memcmp(now + e * esz, M->snap[b] + e * esz, esz))
                fz_fail("%s changed element %zu of block %d (owner %d)", what, e, b, r);
        }
    }
}

void cl_mem_free(const cl_lay *L, cl_mem *M)
{
    for (int b = 0; b < CL_NREG; b++) {
        if (!L->used[b]) continue;
        gbuf_free(&M->g[b], "curve eval block");
        free(M->snap[b]);
    }
}

long cl_shift(uint8_t shb, long ov_shift, size_t out_stride, size_t dim)
{
    const long k = 1 + (long)(ov_shift < 0 ? -ov_shift : ov_shift) % 4, sg = shb & 8 ? -1 : 1;
    const long os = out_stride <= 64 ? (long)out_stride : 64;
    switch (shb % 6) {
    case 0: return 0;
    case 1: return sg * (1 + (long)((shb >> 4) % (dim > 1 ? dim - 1 : 1)));
    case 2: return sg * k * os;
    case 3: return sg * k * os + (long)dim;
    case 4: return ov_shift;
    default: return LONG_MIN; /* resolved against the footprints */
    }
}

void cl_gather(const fz_prec *p, const cl_shape *sh, const cl_mem *M, void *g)
{
    const size_t no = (size_t)sh->nout, esz = p->esz;
    for (size_t i = 0; i < sh->n; i++)
        for (size_t o = 0; o < no; o++)
            memcpy((unsigned char *)g + (i * no + o) * sh->dim * esz,
                   (unsigned char *)M->ptr[o] + i * sh->out_stride * esz, sh->dim * esz);
}
