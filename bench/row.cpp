// row.cpp -- row names and the rows a row is compared with.
#include "row.hpp"
#include <map>
#include <tuple>
#include <vector>

namespace tb {

const char *kind_name(Kind k)
{
    switch (k) {
    case Kind::fma_peak: return "limit/fma";
    case Kind::stream: return "limit/stream";
    case Kind::stream_nt: return "limit/stream_nt";
    case Kind::reference: return "reference";
    case Kind::direct: return "direct";
    case Kind::direct_general: return "direct_general";
    case Kind::batched: return "batched";
    case Kind::batched_general: return "batched_general";
    case Kind::table: return "table";
    case Kind::spline_eval: return "spline_eval";
    case Kind::spline_batched: return "spline_eval_batched";
    case Kind::spline_sample: return "spline_sample";
    case Kind::kernel: return "kernel";
    case Kind::kernel_general: return "kernel_general";
    case Kind::naive_native: return "peer/naive_native";
    case Kind::naive_baseline: return "peer/naive_baseline";
    case Kind::glm: return "peer/glm";
    case Kind::curve: return "curve";
    case Kind::curve_create: return "curve_create";
    case Kind::curve_peer_coeffs: return "peer/curve_coeffs";
    case Kind::curve_peer_user: return "peer/curve_user";
    case Kind::curve_stream: return "limit/curve_stream";
    case Kind::curve_stream_nt: return "limit/curve_stream_nt";
    case Kind::arclen_u: return "arclen_u";
    case Kind::arclen_sample: return "arclen_sample";
    case Kind::arclen_at: return "arclen_at";
    case Kind::arclen_create: return "arclen_create";
    case Kind::arclen_peer_u: return "peer/arclen_u";
    case Kind::arclen_peer_sample: return "peer/arclen_sample";
    case Kind::yard_general: return "yard/general";
    case Kind::yard_catmull_rom: return "yard/catmull_rom";
    case Kind::yard_batched: return "yard/batched";
    }
    return "?";
}

// Names read as a path, so --benchmark_filter can pick any slice: "direct/avx2", "/n:1024$",
// "table/.*/e:1000/", "^limit/", "_f64/", "^spline_eval/.*/sorted/". float64 rows carry "_f64"
// after the strategy, as the entry points do.
// Curves: "curve/avx2/cr0.5/d:3/o:1/p:1000/sorted/n:10000" (o: the highest derivative order),
// "curve_create/cr0.5/d:3/n:1000" (n: points); arc length: "arclen_u/avx2/cr0.5/d:3/o:0/p:1000/sorted/n:10000"
// (n arc lengths), "arclen_sample/avx2/cr0.5/d:3/o:0/p:1000/n:10000" (n points), "arclen_create/cr0.5/d:3/n:1000". Rows in another layout than the staggered one end
// in "/malloc" or "/page" before n.
std::string Row::name() const
{
    if (kind == Kind::fma_peak) return std::string("limit/") + (peak.name ? peak.name : "fma");
    std::string s = kind_name(kind);
    if (prec == Prec::f64) s += "_f64";
    if (has_isa()) s += std::string("/") + tmk_isa_name(isa);
    if (is_curve()) {
        s += std::string("/") + shape_name(shape) + "/d:" + std::to_string(dim);
        if (!is_create()) {
            s += "/o:" + std::to_string(nderiv) + "/p:" + std::to_string(npoints);
            const bool sampling = kind == Kind::arclen_sample || kind == Kind::arclen_peer_sample;
            if (!is_limit() && !sampling) s += sorted ? "/sorted" : "/random";
            if (every_block) s += "/every_block";
        }
        return s + "/n:" + std::to_string(n);
    }
    if (!is_limit() && !is_yard()) s += std::string("/") + basis_name(basis);
    if (has_channels()) s += "/c:" + std::to_string(nch);
    if (kind == Kind::table) s += "/e:" + std::to_string(entries);
    if (kind == Kind::spline_eval || kind == Kind::spline_batched)
        s += "/p:" + std::to_string(npoints) + (sorted ? "/sorted" : "/random");
    if (kind == Kind::spline_sample) s += "/seg:" + std::to_string(nseg()) + "/ps:" + std::to_string(per_segment);
    if (layout != Layout::staggered) s += std::string("/") + layout_name(layout);
    return s + "/n:" + std::to_string(n);
}

namespace {
// Distinct segments min(floor(u), nseg - 1) of the n parameters spline_u_values gives in S.
template <class S> size_t visited(size_t n, size_t nseg)
{
    std::vector<S> u(n);
    spline_u_values(u.data(), n, nseg);
    std::vector<bool> seen(nseg);
    size_t count = 0;
    for (S x : u) {
        size_t s = (size_t)x;
        if (s > nseg - 1) s = nseg - 1;
        if (!seen[s]) seen[s] = true, count++;
    }
    return count;
}
} // namespace

size_t Row::curve_blocks() const
{
    static std::map<std::tuple<size_t, size_t, int>, size_t> memo; // by n, nseg, precision
    const size_t ns = nseg();
    if (ns == 0 || n == 0) return 0;
    size_t &c = memo[std::make_tuple(n, ns, (int)prec)];
    if (c == 0) c = prec == Prec::f64 ? visited<double>(n, ns) : visited<float>(n, ns);
    return c;
}

Row mk(Kind k, size_t n, tmk_isa isa, size_t nch, size_t entries, Basis b, Prec p)
{
    Row r{k};
    r.n = n, r.isa = isa, r.nch = nch, r.entries = entries, r.basis = b, r.prec = p;
    return r;
}

Row mk_curve(Kind k, Shape sh, size_t dim, int nderiv, size_t npoints, size_t n, bool sorted, tmk_isa isa, Prec p)
{
    Row r = mk(k, n, isa, 1, 0, Basis::catmull_rom, p);
    r.shape = sh, r.dim = dim, r.nderiv = nderiv, r.npoints = npoints, r.sorted = sorted;
    if (r.is_create()) r.n = npoints, r.nderiv = 0, r.sorted = false;
    return r;
}

Row curve_spline_row(tmk_isa isa)
{
    Row r = mk(Kind::spline_batched, curve_n, isa, 3);
    r.npoints = curve_points, r.sorted = true;
    return r;
}

Row fma_row(const FmaPeak &p)
{
    Row r{Kind::fma_peak};
    r.peak = p;
    return r;
}

Row reference_of(const Row &r)
{
    return mk(Kind::reference, r.n, TMK_ISA_SCALAR, 1, 0, r.basis, r.prec);
}

Row direct_of_spline(const Row &r)
{
    return mk(Kind::direct, r.kind == Kind::spline_sample ? r.nseg() * r.per_segment : r.n, r.isa, 1, 0, r.basis, r.prec);
}

} // namespace tb
