/* dispatch.c -- picks one kernel table per process: best available first, TMK_ISA, tmk_isa_select. */
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"

/* Every ISA compiled in, best first; the first one the CPU supports wins. */
static const tmk_kernels *const compiled[] = {
#ifdef TMK_HAVE_AVX512
    &tmk_kernels_avx512,
#endif
#ifdef TMK_HAVE_AVX2
    &tmk_kernels_avx2,
#endif
#ifdef TMK_HAVE_SSE2
    &tmk_kernels_sse2,
#endif
#ifdef TMK_HAVE_NEON
    &tmk_kernels_neon,
#endif
    &tmk_kernels_scalar,
};
#define NCOMPILED (sizeof compiled / sizeof compiled[0])

/* What dispatched calls get when TMK_ISA named an ISA that cannot run here: the entry points see
 * isa == TMK_ISA_COUNT and refuse, so no kernel of it is ever called. */
static const tmk_kernels unsupported = {.isa = TMK_ISA_COUNT};

/* NULL until first use. Resolution is idempotent, so racing first calls all store the same
 * answer; a tmk_isa_select that comes first wins, since resolution only replaces NULL. */
static _Atomic(const tmk_kernels *) active = NULL;

static const char *const names[TMK_ISA_COUNT] = {"scalar", "sse2", "avx2", "avx512", "neon"};

const char *tmk_isa_name(tmk_isa isa)
{
    return (unsigned)isa < TMK_ISA_COUNT ? names[isa] : "unknown";
}

const tmk_kernels *tmk_kernels_for(tmk_isa isa)
{
    if ((unsigned)isa >= TMK_ISA_COUNT || !tmk_cpu_supports(isa)) return NULL;
    for (size_t i = 0; i < NCOMPILED; i++)
        if (compiled[i]->isa == isa) return compiled[i];
    return NULL;
}

int tmk_isa_available(tmk_isa isa) { return tmk_kernels_for(isa) != NULL; }

/* The first of compiled[] the CPU runs (scalar, the last, always does). */
static const tmk_kernels *best_supported(void)
{
    size_t i = 0;
    while (!tmk_cpu_supports(compiled[i]->isa)) i++;
    return compiled[i];
}

static const tmk_kernels *resolve(void)
{
    const tmk_kernels *pick = NULL;
    const char *env = getenv("TMK_ISA");
    if (env && *env) {
        pick = &unsupported;
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (strcmp(env, names[i]) == 0) {
                const tmk_kernels *k = tmk_kernels_for((tmk_isa)i);
                if (k) pick = k;
                break;
            }
    } else {
        pick = best_supported();
    }
    const tmk_kernels *expected = NULL;
    if (atomic_compare_exchange_strong_explicit(&active, &expected, pick, memory_order_acq_rel,
                                                memory_order_acquire))
        return pick;
    return expected;
}

const tmk_kernels *tmk_active_kernels(void)
{
    const tmk_kernels *k = atomic_load_explicit(&active, memory_order_acquire);
    return k ? k : resolve();
}

tmk_isa tmk_isa_active(void) { return tmk_active_kernels()->isa; }

const tmk_kernels *tmk_build_kernels(void)
{
    const tmk_kernels *k = atomic_load_explicit(&active, memory_order_acquire);
    if (k) return k->isa == TMK_ISA_COUNT ? &tmk_kernels_scalar : k;
    return best_supported();
}

tmk_status tmk_isa_select(tmk_isa isa)
{
    const tmk_kernels *k = tmk_kernels_for(isa);
    if (!k) return TMK_ERR_UNSUPPORTED;
    atomic_store_explicit(&active, k, memory_order_release);
    return TMK_OK;
}
