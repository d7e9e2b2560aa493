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

// Spline and curve parameters: len values u in [0, nseg], random (their rows sort them for
// "sorted"). One generator, so the harness can also count which segments they visit.
template <class S> void spline_u_values(S *p, size_t len, size_t nseg)
{
    Rng r(3000);
    for (size_t i = 0; i < len; i++) p[i] = (S)(r.unit53() * (double)nseg);
}

// How a row's arrays are placed in memory. staggered: 64-byte aligned, array number `slot` (< 64)
// starting slot * 64 * 17 bytes (mod 4 KiB) past a page boundary: large allocations are
// page-aligned, and the 21 arrays of a 4-channel batched call would otherwise all map to the same
// cache sets, more ways than any L1 has, so the run would measure that coincidence instead of the
// kernel. malloc: plain std::malloc, one array after the other, as users allocate (small arrays
// then sit a few bytes apart modulo 4 KiB, so a store to out[i] and the loads of t[j], k[j] a few
// vectors ahead share their address bits 0-11: 4 KiB aliasing). page: every array at the start
// of a page (aligned_alloc(4096)), the same offset for all.
enum class Layout { staggered, malloc, page };
inline const char *layout_name(Layout l)
{
    return l == Layout::malloc ? "malloc" : l == Layout::page ? "page" : "staggered";
}

struct Buffer {
    void *base = nullptr;
    char *data = nullptr;
    Buffer(size_t bytes, size_t slot, Layout layout = Layout::staggered)
    {
        if (layout == Layout::malloc) {
            base = std::malloc(bytes ? bytes : 1);
            if (!base) std::abort();
            data = static_cast<char *>(base);
            return;
        }
        const size_t offset = layout == Layout::page ? 0 : (slot * 64 * 17) % 4096;
        base = std::aligned_alloc(4096, (bytes + offset + 4095) / 4096 * 4096);
        if (!base) std::abort();
        data = static_cast<char *>(base) + offset;
    }
    Buffer(const Buffer &) = delete;
    Buffer &operator=(const Buffer &) = delete;
    ~Buffer() { std::free(base); }
    template <class S> S *get() const { return reinterpret_cast<S *>(data); }
};

// The curves of the curve rows (issue 12): Catmull-Rom centripetal (alpha = 0.5, the targets'
// case) and uniform (alpha = 0), B-spline, Bezier chain, Hermite, and the basis kind (here the
// Catmull-Rom basis, step 1: the uniform curve again by the general route); all open.
enum class Shape { cr_centripetal, cr_uniform, bspline, bezier, hermite, basis };
const Shape all_shapes[] = {Shape::cr_centripetal, Shape::cr_uniform, Shape::bspline, Shape::bezier, Shape::hermite,
                            Shape::basis};
inline const char *shape_name(Shape s)
{
    switch (s) {
    case Shape::cr_uniform: return "cr0";
    case Shape::bspline: return "bspline";
    case Shape::bezier: return "bezier";
    case Shape::hermite: return "hermite";
    case Shape::basis: return "basis_cr";
    default: return "cr0.5";
    }
}
// Segments of an open curve of the shape on npoints points (tmk.h's table); 0 when it has none.
inline size_t shape_segments(Shape s, size_t npoints)
{
    if (npoints < 4) return 0;
    switch (s) {
    case Shape::bezier: return (npoints - 1) % 3 == 0 ? (npoints - 1) / 3 : 0;
    case Shape::hermite: return npoints % 2 == 0 ? npoints / 2 - 1 : 0;
    default: return npoints - 3;
    }
}

// Element precision of a row: float32 or float64 entry points.
enum class Prec { f32, f64 };
template <class S> constexpr Prec prec_of() { return sizeof(S) == 4 ? Prec::f32 : Prec::f64; }

} // namespace tb
#endif
