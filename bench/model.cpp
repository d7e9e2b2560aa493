// model.cpp -- which kernel kind serves a row, its counted FMA work, and the counts the run needs.
#include "model.hpp"
#include <cmath>
#include "testing.h"

namespace tb {

tmk_kind Model::kind_of(const Row &r) const
{
    const tmk_basis m = basis_of(r.basis);
    switch (r.kind) {
    case Kind::direct:
    case Kind::spline_eval: return tmk_call_kind(&m, r.n, 1);
    // Batched calls decide on their channel-samples, and share weights with several channels.
    case Kind::batched:
    case Kind::spline_batched: return tmk_call_kind(&m, r.n * r.nch, r.nch);
    case Kind::kernel: return tmk_basis_kind(&m);
    default: return TMK_KIND_GENERAL;
    }
}

double Model::fma_ops(const Row &r) const
{
    auto at = [](const auto &map, const auto &key) {
        auto it = map.find(key);
        return it == map.end() ? NAN : it->second.fma_class();
    };
    const tmk_kind k = kind_of(r);
    switch (r.kind) {
    case Kind::direct:
    case Kind::direct_general:
    case Kind::kernel:
    case Kind::kernel_general: return at(direct, k);
    case Kind::table: return table.fma_class();
    case Kind::batched:
    case Kind::batched_general: return at(batched, std::make_pair(k, r.nch));
    case Kind::spline_eval: return at(spline, k);
    case Kind::spline_batched: return at(spline_batched, std::make_pair(k, r.nch));
    case Kind::spline_sample: return at(sample, r.per_segment);
    // The curve kernel counts a quad (four coordinates) as one operation for dim > 1: it does the
    // work of four lanes, the unit of the FMA peak.
    case Kind::curve: return at(curve, std::make_pair(r.dim, r.nderiv)) * (r.dim > 1 ? 4 : 1);
    default: return NAN;
    }
}

int Model::peak_for(tmk_isa isa) const
{
    for (size_t i = 0; i < peaks.size(); i++)
        if (peaks[i].isa == isa) return (int)i;
    return peaks.empty() ? -1 : (int)peaks.size() - 1;
}

void Model::count_for(const std::vector<Row> &rows)
{
    reference = count_reference();
    table = count_table();
    glm = count_glm();
    for (int k = 0; k < TMK_KIND_COUNT; k++) {
        const tmk_kind kind = (tmk_kind)k;
        direct[kind] = count_direct(kind);
        spline[kind] = count_spline(kind);
        for (const Row &r : rows) {
            if (r.has_channels() && !r.is_limit() && !r.is_spline() && !batched.count({kind, r.nch}))
                batched[{kind, r.nch}] = count_batched(kind, r.nch);
            if (r.kind == Kind::spline_batched && !spline_batched.count({kind, r.nch}))
                spline_batched[{kind, r.nch}] = count_spline_batched(kind, r.nch);
        }
    }
    for (const Row &r : rows) {
        if (r.kind == Kind::spline_sample && !sample.count(r.per_segment))
            sample[r.per_segment] = count_sample(r.per_segment);
        if (r.kind == Kind::curve && !curve.count({r.dim, r.nderiv})) curve[{r.dim, r.nderiv}] = count_curve(r.dim, r.nderiv);
    }
}

} // namespace tb
