// common.hpp -- what the harness's files share: bases by name, random inputs, aligned buffers, precisions.
#ifndef TMK_BENCH_COMMON_HPP
#define TMK_BENCH_COMMON_HPP
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include "tmk.h"

namespace tb {

// Catmull-Rom runs everywhere; the others at one size, to show what the basis does to the cost.
enum class Basis { catmull_rom, bezier, bspline, hermite, catmull_rom_deriv };
const Basis other_bases[] = {Basis::bezier, Basis::bspline, Basis::hermite, Basis::catmull_rom_deriv};
const Basis all_bases[] = {Basis::catmull_rom, Basis::bezier, Basis::bspline, Basis::hermite, Basis::catmull_rom_deriv};
inline const char *basis_name(Basis b)
{
    switch (b) {
    case Basis::bezier: return "bezier";
    case Basis::bspline: return "bspline";
    case Basis::hermite: return "hermite";
    case Basis::catmull_rom_deriv: return "catmull_rom_deriv";
    default: return "catmull_rom";
    }
}
inline tmk_basis basis_of(Basis b)
{
    switch (b) {
    case Basis::bezier: return tmk_basis_bezier();
    case Basis::bspline: return tmk_basis_bspline();
    case Basis::hermite: return tmk_basis_hermite();
    case Basis::catmull_rom_deriv: {
        const tmk_basis cr = tmk_basis_catmull_rom();
        return tmk_basis_derivative(&cr);
    }
    default: return tmk_basis_catmull_rom();
    }
}

// splitmix64: fixed seeds give the same inputs on every run and for every n (a longer array
// extends a shorter one), whatever order the rows run in.
struct Rng {
    uint64_t s;
    explicit Rng(uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
    uint64_t next()
    {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    float unit() { return (float)(next() >> 40) * 0x1p-24f; } // [0, 1), every value exact
    float sym() { return 2.0f * unit() - 1.0f; }              // [-1, 1)
    double unit53() { return (double)(next() >> 11) * 0x1p-53; }
    // The same ranges in the element type S, with all of S's bits random.
    template <class S> S unit_as() { return sizeof(S) == 4 ? (S)unit() : (S)unit53(); }
    template <class S> S sym_as() { return 2 * unit_as<S>() - 1; }
};

// 64-byte aligned arrays. Array number `slot` (< 64) starts slot * 64 * 17 bytes (mod 4 KiB) past
// a page boundary: large allocations are page-aligned, and the 21 arrays of a 4-channel batched
// call would otherwise all map to the same cache sets, more ways than any L1 has, so the run
// would measure that coincidence instead of the kernel.
struct Buffer {
    void *base = nullptr;
    char *data = nullptr;
    Buffer(size_t bytes, size_t slot)
    {
        const size_t offset = (slot * 64 * 17) % 4096;
        base = std::aligned_alloc(4096, (bytes + offset + 4095) / 4096 * 4096);
        if (!base) std::abort();
        data = static_cast<char *>(base) + offset;
    }
    Buffer(const Buffer &) = delete;
    Buffer &operator=(const Buffer &) = delete;
    ~Buffer() { std::free(base); }
    template <class S> S *get() const { return reinterpret_cast<S *>(data); }
};

// Element precision of a row: float32 or float64 entry points.
enum class Prec { f32, f64 };
template <class S> constexpr Prec prec_of() { return sizeof(S) == 4 ? Prec::f32 : Prec::f64; }

} // namespace tb
#endif
