// tables_curves.cpp -- the summary's curve section (issue 12) and issue 14's yardsticks and 4 KiB aliasing.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
#include "parts.hpp"

namespace tb {
namespace {

// A row's time (interleaved median where the rounds ran, else its own), and the share of its
// binding limit taken from the same kind of measurement.
struct Timed {
    double ns, share;
    std::string which;
};
Timed timed(const View &v, const Row &r)
{
    Timed t{v.nsi(r), NAN, ""};
    if (!r.is_create() && !r.is_arclen() && r.kind != Kind::fma_peak)
        t.share = roofline_ns(v.model, r, [&v](const Row &x) { return v.nsi(x); }, t.which) / t.ns;
    return t;
}
std::string share_str(const Timed &t)
{
    if (!std::isfinite(t.share)) return "";
    return fmt("%3.0f%% of %s", 100 * t.share, t.which == "bw" ? "streaming" : t.which.c_str());
}

std::string curve_label(const Row &r)
{
    static const char *const orders[] = {"value", "value + d/du", "value + d/du + d2/du2"};
    return fmt("%s%s dim %zu, %s, %s u", shape_name(r.shape), r.prec == Prec::f64 ? " f64" : "", r.dim, orders[r.nderiv],
               r.sorted ? "sorted" : "random");
}

} // namespace

void print_curves(const View &v)
{
    bool any = false;
    for (const Row &r : v.rows) any = any || r.kind == Kind::curve;
    if (!any) return;
    std::printf("\nCurve objects (issue 12): tmk_curve_eval, open curves, orders in separate interleaved arrays\n"
                "(out_stride = dim), u spanning the curve. ns per point (a call's time / n; interleaved medians where\n"
                "the rounds ran, else the rows), %% of the binding limit: the curve's own streaming limit for its bytes\n"
                "(u in, the outputs, 4 x TMK_CURVE_PAD(dim) coefficients of each segment the u visit), or * the FMA peak\n"
                "(quad ops x 4 lanes for dim > 1). cr0.5: centripetal Catmull-Rom; basis_cr: the Catmull-Rom basis, step 1.\n");
    const Shape cr = Shape::cr_centripetal;
    for (tmk_isa isa : v.cfg.isas) {
        std::vector<Row> small, big;
        for (const Row &r : v.rows)
            if (r.kind == Kind::curve && r.isa == isa) (r.n == curve_n ? small : big).push_back(r);
        if (small.empty() && big.empty()) continue;
        const Row value = mk_curve(Kind::curve, cr, 3, 0, curve_points, curve_n, true, isa);
        const double v0 = v.nsi(value);
        std::printf("  %s, %s points, %s u                     ns/point   limit\n", tmk_isa_name(isa),
                    count_str(curve_points).c_str(), count_str(curve_n).c_str());
        for (const Row &r : small) {
            const Timed t = timed(v, r);
            std::string note;
            if (r.shape == cr && r.dim == 3 && r.sorted && r.prec == Prec::f32 && r.nderiv > 0)
                note = fmt("   %.2fx the value alone's time", t.ns / v0);
            std::printf("    %-44s %8s   %s%s\n", curve_label(r).c_str(), ns_str(t.ns).c_str(), share_str(t).c_str(),
                        note.c_str());
        }
        const Row sp = curve_spline_row(isa);
        const double s = v.nsi(sp) * (double)sp.nch;
        if (std::isfinite(s))
            std::printf("    spline_eval_batched, uniform Catmull-Rom, 3 channels (one array each), same u: %s ns a "
                        "point:\n      the curve's value takes %.2fx its time\n",
                        ns_str(s).c_str(), v0 / s);
        for (Kind k : {Kind::curve_peer_coeffs, Kind::curve_peer_user}) {
            const double p = v.nsi(mk_curve(k, cr, 3, 0, curve_points, curve_n));
            if (std::isfinite(p))
                std::printf("    %-66s %8s ns: the curve is %.2fx as fast\n",
                            k == Kind::curve_peer_coeffs ? "peer: a plain loop over the curve's own coefficients (-O3 -march=native)"
                                                         : "peer: the loop a user writes without tmk (segment, tangents, Hermite)",
                            ns_str(p).c_str(), p / v0);
        }
        if (!big.empty()) {
            std::printf("  %s, %s points, %s u\n", tmk_isa_name(isa), count_str(curve_big).c_str(), count_str(curve_big).c_str());
            for (const Row &r : big) {
                const Timed t = timed(v, r);
                std::printf("    %-44s %8s   %s (%.1f GB/s)\n", curve_label(r).c_str(), ns_str(t.ns).c_str(),
                            share_str(t).c_str(), r.bytes() / (t.ns * (double)r.n));
            }
            double f = 1;
            Row so = big.front().stream_equivalent(f);
            for (bool every : {false, true}) {
                so.every_block = every;
                const double o = v.nsi(so), nt = v.nsi(so.nontemporal());
                std::printf("    streaming %s (%s a call): %s ns/point ordinary, %s non-temporal\n",
                            every ? "every segment's coefficients, u, outputs" : "the bytes a sorted call reads",
                            bytes_str(so.bytes()).c_str(), ns_str(o).c_str(), ns_str(nt).c_str());
            }
            for (const Row &r : big) {
                if (!r.sorted) continue;
                so.every_block = true;
                const double best = std::min(v.nsi(so), v.nsi(so.nontemporal()));
                std::printf("    %s against the every-block stream: %.0f%% (the target's limit: the prefetchers fetch the skipped blocks)\n",
                            curve_label(r).c_str(), 100 * best / v.nsi(r));
            }
        }
    }
    std::string create;
    for (const Row &r : v.rows)
        if (r.kind == Kind::curve_create && std::isfinite(v.nsi(r)))
            create += fmt("\n    %-10s %s points%s: %s", shape_name(r.shape), count_str(r.npoints).c_str(),
                          r.prec == Prec::f64 ? " (f64)" : "", ns_str(v.nsi(r)).c_str());
    if (!create.empty()) std::printf("  create and destroy, dim 3, flags 0, ns per point:%s\n", create.c_str());
}

void print_yardsticks(const View &v)
{
    const std::vector<tmk_isa> yisas = v.cfg.yard_isas();
    if (yisas.empty() || !v.interleaved()) return;
    auto at = [](Row r, Layout l) {
        r.layout = l;
        return r;
    };
    std::printf("\nIntrinsics yardsticks (issue 14, bench/yardstick.cpp: the same formulas written the obvious way),\n"
                "n = 1024, interleaved medians, ns per sample (batched: per channel-sample); lib/yard = the library's\n"
                "time over the yardstick's on the same arrays (<= %.2f passes)\n", tie);
    const Layout both[] = {Layout::malloc, Layout::staggered};
    for (tmk_isa isa : yisas) {
        std::printf("  %-8s %-32s %-10s %8s %8s %8s\n", tmk_isa_name(isa), "kernel", "arrays", "library", "yard", "lib/yard");
        struct Pair {
            const char *what;
            Row lib, yard;
        };
        const Pair pairs[] = {
            {"general (direct, forced general)", mk(Kind::direct_general, 1024, isa), mk(Kind::yard_general, 1024, isa)},
            {"Catmull-Rom (direct, as served)", mk(Kind::direct, 1024, isa), mk(Kind::yard_catmull_rom, 1024, isa)},
            {"batched 4 ch (forced general)", mk(Kind::batched_general, 1024, isa, 4), mk(Kind::yard_batched, 1024, isa, 4)},
        };
        for (const Pair &p : pairs)
            for (Layout l : both) {
                const double a = v.nsi(at(p.lib, l)), y = v.nsi(at(p.yard, l));
                std::printf("  %-8s %-32s %-10s %8s %8s %8.2f\n", "", p.what, layout_name(l), ns_str(a).c_str(),
                            ns_str(y).c_str(), a / y);
            }
    }
    std::printf("\n4 KiB aliasing (issue 14): the same calls with the arrays placed three ways, n = 1024, interleaved\n"
                "medians, ns per sample. malloc: plain malloc one array after another, as users allocate; page: every\n"
                "array at a page start; staggered: the harness's offsets (64 x 17 bytes apart modulo 4 KiB). A store\n"
                "to out[i] whose address bits 0-11 match a later load's (t[j], k[j] a few vectors ahead) stalls that load.\n");
    const Layout all[] = {Layout::malloc, Layout::page, Layout::staggered};
    for (tmk_isa isa : yisas) {
        std::printf("  %-8s %-38s %9s %9s %9s %16s\n", tmk_isa_name(isa), "", "malloc", "page", "staggered", "malloc/staggered");
        struct Line {
            const char *what;
            Row r;
        };
        const Line lines[] = {
            {"direct, general kernel (forced)", mk(Kind::direct_general, 1024, isa)},
            {"direct Catmull-Rom (cardinal kernel)", mk(Kind::direct, 1024, isa)},
            {"yardstick general", mk(Kind::yard_general, 1024, isa)},
            {"yardstick Catmull-Rom", mk(Kind::yard_catmull_rom, 1024, isa)},
            {"loads and stores only (stream limit)", mk(Kind::stream, 1024)},
        };
        for (const Line &l : lines) {
            if (l.r.kind == Kind::stream && isa != yisas.front()) continue; // one ISA: the widest vectors the CPU has
            std::printf("  %-8s %-38s", "", l.what);
            for (Layout x : all) std::printf(" %9s", ns_str(v.nsi(at(l.r, x))).c_str());
            std::printf(" %15.2fx\n", v.nsi(at(l.r, Layout::malloc)) / v.nsi(at(l.r, Layout::staggered)));
        }
    }
    // Where the arrays started (t, k0..k3, out), from the general kernel's row of the first ISA.
    std::printf("  array offsets modulo 4 KiB (hex; t, k0, k1, k2, k3, out):");
    for (Layout x : all) {
        auto it = v.res.offsets.find(at(mk(Kind::direct_general, 1024, yisas.front()), x).name());
        std::printf("  %s:%s", layout_name(x), it == v.res.offsets.end() ? " -" : it->second.c_str());
    }
    std::printf("\n");
}

} // namespace tb
