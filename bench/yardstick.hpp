// yardstick.hpp -- plain intrinsics versions of the library's formulas (yardstick.cpp, one build per x86 ISA).
#ifndef TMK_BENCH_YARDSTICK_HPP
#define TMK_BENCH_YARDSTICK_HPP
#include <cstddef>

#define TMK_YARD_DECL(isa)                                                                          \
    void tmk_yard_general_##isa(const float *mf, const float *t, const float *k0, const float *k1,  \
                                const float *k2, const float *k3, float *out, size_t n);            \
    void tmk_yard_catmull_rom_##isa(const float *t, const float *k0, const float *k1, const float *k2, \
                                    const float *k3, float *out, size_t n);                         \
    void tmk_yard_batched4_##isa(const float *mf, const float *t, const float *const k[4][4],       \
                                 float *const out[4], size_t n);
TMK_YARD_DECL(avx2)
TMK_YARD_DECL(avx512)
#undef TMK_YARD_DECL

#endif
