// common.hpp -- what the harness's files share: bases by name, random inputs, aligned buffers, bounds.
#ifndef TMK_BENCH_COMMON_HPP
#define TMK_BENCH_COMMON_HPP
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <utility>
#include "tmk.h"

namespace tb {

// Catmull-Rom runs everywhere; the others at one size, to show what the basis does to the cost.
enum class Basis { catmull_rom, bezier, bspline, hermite, catmull_rom_deriv };
const Basis other_bases[] = {Basis::bezier, Basis::bspline, Basis::hermite, Basis::catmull_rom_deriv};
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
};

// 64-byte aligned float arrays. Array number `slot` starts slot * 64 * 17 bytes (mod 4 KiB) past
// a page boundary: large allocations are page-aligned, and the 21 arrays of a 4-channel batched
// call would otherwise all map to the same cache sets, more ways than any L1 has, so the run
// would measure that coincidence instead of the kernel.
struct Buffer {
    void *base = nullptr;
    float *data = nullptr;
    Buffer() = default;
    Buffer(size_t n, size_t slot)
    {
        const size_t offset = (slot * 64 * 17) % 4096, bytes = n * sizeof(float) + offset;
        base = std::aligned_alloc(4096, (bytes + 4095) / 4096 * 4096);
        if (!base) std::abort();
        data = reinterpret_cast<float *>(static_cast<char *>(base) + offset);
    }
    Buffer(Buffer &&o) noexcept : base(o.base), data(o.data) { o.base = nullptr, o.data = nullptr; }
    Buffer &operator=(Buffer &&o) noexcept
    {
        std::swap(base, o.base);
        std::swap(data, o.data);
        return *this;
    }
    Buffer(const Buffer &) = delete;
    Buffer &operator=(const Buffer &) = delete;
    ~Buffer() { std::free(base); }
    float *get() const { return data; }
    explicit operator bool() const { return data != nullptr; }
};

// tmk.h's accuracy contract for one sample, as a distance from the exact value.
inline double direct_bound(const tmk_basis &m, double t, const double k[4])
{
    double s = 0;
    for (int j = 0; j < 4; j++) {
        double terms = 0, p = 1;
        for (int r = 3; r >= 0; r--, p *= std::fabs(t)) terms += p * std::fabs(m.m[r][j]);
        s += std::fabs(k[j]) * terms;
    }
    return 0x1p-20 * s + 0x1p-140;
}
inline double table_bound(const tmk_basis &m, double e, const double k[4])
{
    double sk = 0, s = 0;
    for (int j = 0; j < 4; j++) {
        double col = 0;
        for (int r = 0; r < 4; r++) col += std::fabs(m.m[r][j]);
        sk += std::fabs(k[j]);
        s += std::fabs(k[j]) * col;
    }
    return e * sk + 0x1p-19 * s + 0x1p-140;
}
// The exact value for float inputs and the double basis, in long double: its rounding error is
// far below a float ulp of the terms.
inline long double exact_value(const tmk_basis &m, float t, const float k[4])
{
    long double v = 0;
    for (int j = 0; j < 4; j++) {
        long double w = ((m.m[0][j] * (long double)t + m.m[1][j]) * t + m.m[2][j]) * t + m.m[3][j];
        v += w * k[j];
    }
    return v;
}

} // namespace tb
#endif
