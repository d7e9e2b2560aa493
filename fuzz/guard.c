/* guard.c -- arrays that show every stray access: exact-size heap blocks (ASan reports the first element past them) behind poisoned, canary-filled prefixes, and canaries in every output. */
#include <stdlib.h>

#include <sanitizer/asan_interface.h>

#include "fuzz.h"

#define GUARD_BYTE 0x5b

FZ_HOT void *gbuf_make(gbuf *g, size_t esz, size_t pre, size_t n, size_t post, const void *init,
                       const uint8_t *canary)
{
    g->esz = esz;
    g->pre = pre;
    g->n = n;
    g->post = post;
    const size_t total = (pre + n + post) * esz;
    g->block = malloc(total ? total : 1);
    if (!g->block) fz_fail("out of memory for %zu bytes", total);
    memset(g->block, GUARD_BYTE, pre * esz);
    memset(g->block + (pre + n) * esz, GUARD_BYTE, post * esz);
    g->data = g->block + pre * esz;
    if (init)
        memcpy(g->data, init, n * esz);
    else
        for (size_t i = 0; i < n; i++) memcpy((unsigned char *)g->data + i * esz, canary, esz);
    ASAN_POISON_MEMORY_REGION(g->block, pre * esz);
    return g->data;
}

FZ_HOT void gbuf_free(gbuf *g, const char *what)
{
    ASAN_UNPOISON_MEMORY_REGION(g->block, g->pre * g->esz);
    for (size_t i = 0; i < g->pre * g->esz; i++)
        if (g->block[i] != GUARD_BYTE)
            fz_fail("%s: the guard %zu bytes before the array was written", what,
                    g->pre * g->esz - i);
    for (size_t i = (g->pre + g->n) * g->esz; i < (g->pre + g->n + g->post) * g->esz; i++)
        if (g->block[i] != GUARD_BYTE)
            fz_fail("%s: the spare byte %zu after the array was written", what,
                    i - (g->pre + g->n) * g->esz);
    free(g->block);
    g->block = NULL;
}

FZ_HOT void fz_fill_canary(const fz_prec *p, void *a, size_t n)
{
    for (size_t i = 0; i < n; i++) memcpy((unsigned char *)a + i * p->esz, p->canary, p->esz);
}

FZ_HOT void fz_check_unwritten(const fz_case *c, void *const *op, size_t nch, size_t n,
                               const char *what)
{
    const fz_prec *p = c->e->prec;
    const uint64_t cb = fz_bits(p, p->canary, 0);
    for (size_t ch = 0; ch < nch; ch++)
        for (size_t i = 0; i < n; i++)
            if (fz_bits(p, op[ch], i) != cb) fz_fail("%s wrote out[%zu][%zu]", what, ch, i);
}
