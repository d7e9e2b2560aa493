// row.cpp -- row names and the rows a row is compared with.
#include "row.hpp"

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
    }
    return "?";
}

// Names read as a path, so --benchmark_filter can pick any slice: "direct/avx2", "/n:1024$",
// "table/.*/e:1000/", "^limit/", "_f64/", "^spline_eval/.*/sorted/". float64 rows carry "_f64"
// after the strategy, as the entry points do.
std::string Row::name() const
{
    if (kind == Kind::fma_peak) return std::string("limit/") + (peak.name ? peak.name : "fma");
    std::string s = kind_name(kind);
    if (prec == Prec::f64) s += "_f64";
    if (is_tmk()) s += std::string("/") + tmk_isa_name(isa);
    if (!is_limit()) s += std::string("/") + basis_name(basis);
    if (has_channels()) s += "/c:" + std::to_string(nch);
    if (kind == Kind::table) s += "/e:" + std::to_string(entries);
    if (kind == Kind::spline_eval || kind == Kind::spline_batched)
        s += "/p:" + std::to_string(npoints) + (sorted ? "/sorted" : "/random");
    if (kind == Kind::spline_sample) s += "/seg:" + std::to_string(nseg()) + "/ps:" + std::to_string(per_segment);
    return s + "/n:" + std::to_string(n);
}

Row mk(Kind k, size_t n, tmk_isa isa, size_t nch, size_t entries, Basis b, Prec p)
{
    Row r{k};
    r.n = n, r.isa = isa, r.nch = nch, r.entries = entries, r.basis = b, r.prec = p;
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
