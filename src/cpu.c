/* cpu.c -- what this CPU and OS can run: cpuid + xgetbv on x86, HWCAP on AArch64. */
#include "internal.h"

#if defined(TMK_DISPATCH_NATIVE)
/* Built for one known CPU (-Ddispatch=native): the compiler flags guarantee TMK_NATIVE_ISA, so
 * nothing is detected and nothing else is built. */
int tmk_cpu_supports(tmk_isa isa) { return isa == TMK_ISA_SCALAR || isa == TMK_NATIVE_ISA; }

#elif defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#include <stdatomic.h>

/* xgetbv by its encoding, so this file needs no -mxsave (shared code gets no -m flags). */
static uint64_t xgetbv0(void)
{
    uint32_t lo, hi;
    __asm__ volatile(".byte 0x0f, 0x01, 0xd0" : "=a"(lo), "=d"(hi) : "c"(0));
    return ((uint64_t)hi << 32) | lo;
}

static int probe(tmk_isa isa)
{
    unsigned a, b, c, d;
    if (isa == TMK_ISA_SCALAR) return 1;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return 0;
    const int sse2 = (d >> 26) & 1;
    if (isa == TMK_ISA_SSE2) return sse2;
    if (isa != TMK_ISA_AVX2 && isa != TMK_ISA_AVX512) return 0;
    const int fma = (c >> 12) & 1, osxsave = (c >> 27) & 1, avx = (c >> 28) & 1;
    if (!sse2 || !fma || !osxsave || !avx) return 0;
    /* The CPU having AVX is not enough: the OS must save the wider registers (XCR0). */
    const uint64_t xcr0 = xgetbv0();
    if ((xcr0 & 0x6) != 0x6) return 0;
    if (!__get_cpuid_count(7, 0, &a, &b, &c, &d)) return 0;
    const int avx2 = (b >> 5) & 1;
    if (isa == TMK_ISA_AVX2) return avx2;
    /* avx512.c is built with -mavx512f -mavx512vl -mavx512dq, so the compiler may use any of them. */
    const int f = (b >> 16) & 1, dq = (b >> 17) & 1, vl = (b >> 31) & 1;
    return avx2 && f && dq && vl && (xcr0 & 0xE6) == 0xE6;
}

/* cpuid traps to the hypervisor in a VM (microseconds), so ask once and keep the answers as bits;
 * racing first askers compute and store the same value. */
int tmk_cpu_supports(tmk_isa isa)
{
    static atomic_int known = -1;
    int bits = atomic_load_explicit(&known, memory_order_relaxed);
    if (bits < 0) {
        bits = 0;
        for (int i = 0; i < TMK_ISA_COUNT; i++) bits |= probe((tmk_isa)i) << i;
        atomic_store_explicit(&known, bits, memory_order_relaxed);
    }
    return (unsigned)isa < TMK_ISA_COUNT && ((bits >> isa) & 1);
}

#elif defined(__aarch64__) && defined(__linux__)
#include <sys/auxv.h>
#ifndef HWCAP_ASIMD
#define HWCAP_ASIMD (1 << 1)
#endif

int tmk_cpu_supports(tmk_isa isa)
{
    if (isa == TMK_ISA_SCALAR) return 1;
    if (isa == TMK_ISA_NEON) return (getauxval(AT_HWCAP) & HWCAP_ASIMD) != 0;
    return 0;
}

#elif defined(__aarch64__)
/* Advanced SIMD is architectural on AArch64; without a way to ask the OS, trust the architecture. */
int tmk_cpu_supports(tmk_isa isa) { return isa == TMK_ISA_SCALAR || isa == TMK_ISA_NEON; }

#else
int tmk_cpu_supports(tmk_isa isa) { return isa == TMK_ISA_SCALAR; }
#endif
