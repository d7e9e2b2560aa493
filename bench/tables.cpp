// tables.cpp -- the summary's tables: machine limits, strategies x ISAs per n, whole splines, basis-aware kernels.
#include <benchmark/benchmark.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>
#include "parts.hpp"

namespace tb {
namespace {

// ---- Summary ---------------------------------------------------------------------------------

void print_limits(const View &v)
{
    std::printf("\nMachine limits, measured in this run (the best of each limit's measurements)\n");
    const OpCounts &general = v.model.direct.at(TMK_KIND_GENERAL);
    for (const FmaPeak &p : v.model.peaks) {
        const double rate = 1.0 / v.ns(fma_row(p));
        if (!std::isfinite(rate)) continue;
        std::printf("  %s, register-only FMA loop: %6.1f lane-FMA/ns (%6.1f GFLOP/s) -> %s ns/sample for the\n"
                    "          general kernel's %g FMA-class ops a sample\n",
                    p.name, rate, 2 * rate, ns_str(general.fma_class() / rate).c_str(),
                    general.fma_class());
    }
    std::printf("  streaming the bytes of a direct call (5 arrays in, 1 out, %s loads), ns/sample and GB/s:\n",
                stream_isa_name());
    for (size_t n : v.cfg.sizes) {
        const double o = v.ns(mk(Kind::stream, n)), nt = v.ns(mk(Kind::stream_nt, n));
        if (!std::isfinite(o) && !std::isfinite(nt)) continue;
        auto both = [](double ns) { return std::isfinite(ns) ? fmt("%7s (%6.1f GB/s)", ns_str(ns).c_str(), 24 / ns) : "-"; };
        std::printf("    n=%-9zu %-22s ordinary %s   non-temporal %s\n", n, where(24.0 * (double)n).c_str(),
                    both(o).c_str(), both(nt).c_str());
    }
}

void print_matrix(const View &v)
{
    std::printf("\nStrategies, Catmull-Rom unless named: ns per sample (batched: per channel-sample), "
                "speed-up vs the\nreference at the same n, %% of the binding limit (streaming bandwidth "
                "for the same bytes, or * the FMA\npeak of the ISA's width: avx2 fma256, avx512 fma512, "
                "narrower ISAs the widest peak)\n");
    const int w = 22;
    for (size_t n : v.cfg.matrix_sizes) {
        if (!v.any_row_at(n)) continue;
        std::printf("\nn = %zu (%s)\n  %-30s", n, where(24.0 * (double)n).c_str(), "strategy");
        for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, tmk_isa_name(isa));
        std::printf("\n");
        auto line = [&](const std::string &label, auto row_of) {
            bool any = false;
            for (tmk_isa isa : v.cfg.isas) any = any || std::isfinite(v.ns(row_of(isa)));
            if (!any) return;
            std::printf("  %-30s", label.c_str());
            for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, v.cell(row_of(isa)).c_str());
            std::printf("\n");
        };
        // Speed ratios (time of the other / time of this row: above 1, this row is faster).
        auto ratio = [&](const std::string &label, auto ratio_of) {
            bool any = false;
            for (tmk_isa isa : v.cfg.isas) any = any || std::isfinite(ratio_of(isa));
            if (!any) return;
            std::printf("  %-30s", label.c_str());
            for (tmk_isa isa : v.cfg.isas) {
                const double r = ratio_of(isa);
                std::printf("%-*s", w, std::isfinite(r) ? fmt("%.2fx", r).c_str() : "-");
            }
            std::printf("\n");
        };
        auto single = [&](const std::string &label, const Row &r) {
            if (std::isfinite(v.ns(r))) std::printf("  %-30s%s\n", label.c_str(), v.cell(r).c_str());
        };
        single("reference", mk(Kind::reference, n));
        auto bases = [&](Basis b) {
            const std::string suffix = b == Basis::catmull_rom ? "" : std::string(" ") + basis_name(b);
            if (b != Basis::catmull_rom) single("reference" + suffix, mk(Kind::reference, n, TMK_ISA_SCALAR, 1, 0, b));
            line("direct" + suffix, [&](tmk_isa i) { return mk(Kind::direct, n, i, 1, 0, b); });
            line("  forced general", [&](tmk_isa i) { return mk(Kind::direct_general, n, i, 1, 0, b); });
            ratio("  gain vs general", [&](tmk_isa i) {
                return v.ns(mk(Kind::direct_general, n, i, 1, 0, b)) / v.ns(mk(Kind::direct, n, i, 1, 0, b));
            });
        };
        bases(Basis::catmull_rom);
        ratio("  gain vs glm", [&](tmk_isa i) { return v.ns(mk(Kind::glm, n)) / v.ns(mk(Kind::direct, n, i)); });
        for (size_t c : v.cfg.nchannels) {
            line(fmt("batched %zu ch", c), [&](tmk_isa i) { return mk(Kind::batched, n, i, c); });
            line("  forced general", [&](tmk_isa i) { return mk(Kind::batched_general, n, i, c); });
        }
        for (size_t e : v.cfg.entries)
            line(fmt("table %zu", e), [&](tmk_isa i) { return mk(Kind::table, n, i, 1, e); });
        // float64 beside float32: the same lines with the f64 entry points.
        const Prec d = Prec::f64;
        single("reference f64", mk(Kind::reference, n, TMK_ISA_SCALAR, 1, 0, Basis::catmull_rom, d));
        line("direct f64", [&](tmk_isa i) { return mk(Kind::direct, n, i, 1, 0, Basis::catmull_rom, d); });
        ratio("  f64/f32 samples per s", [&](tmk_isa i) {
            return v.ns(mk(Kind::direct, n, i)) / v.ns(mk(Kind::direct, n, i, 1, 0, Basis::catmull_rom, d));
        });
        for (size_t c : v.cfg.f64_channels)
            line(fmt("batched f64 %zu ch", c), [&](tmk_isa i) { return mk(Kind::batched, n, i, c, 0, Basis::catmull_rom, d); });
        for (size_t e : v.cfg.f64_entries)
            line(fmt("table f64 %zu", e), [&](tmk_isa i) { return mk(Kind::table, n, i, 1, e, Basis::catmull_rom, d); });
        if (n == v.cfg.sizes.front())
            for (Basis b : other_bases) bases(b);
        single("peer naive -march=native", mk(Kind::naive_native, n));
        single("peer naive baseline", mk(Kind::naive_baseline, n));
        single("peer glm::catmullRom", mk(Kind::glm, n));
    }
}

// ---- Whole splines ---------------------------------------------------------------------------

std::string spline_label(const Row &r)
{
    const char *b = r.basis == Basis::catmull_rom ? "" : r.basis == Basis::bezier ? " bezier" : basis_name(r.basis);
    const char *d = r.prec == Prec::f64 ? " f64" : "";
    if (r.kind == Kind::spline_sample) return fmt("sample%s%s %zu seg x %zu", d, b, r.nseg(), r.per_segment);
    const std::string ch = r.kind == Kind::spline_batched ? fmt(" %zu ch", r.nch) : "";
    return fmt("eval%s%s%s %s p=%s", d, ch.c_str(), b, r.sorted ? "sorted" : "random", count_str(r.npoints).c_str());
}

void print_splines(const View &v)
{
    // One line per configuration, in the order the rows were registered, ISAs as columns.
    std::vector<Row> configs;
    std::set<std::string> seen;
    for (const Row &r : v.rows) {
        if (!r.is_spline() || r.name() == curve_spline_row(r.isa).name()) continue; // that one: the curve section
        Row c = r;
        c.isa = TMK_ISA_SCALAR;
        if (seen.insert(c.name()).second) configs.push_back(c);
    }
    if (configs.empty()) return;
    std::printf("\nWhole splines, Catmull-Rom unless named (p = control values; eval: 10^6 parameters u): ns per\n"
                "sample (batched: per channel-sample), speed-up vs the reference per sample at the same n, %% of the\n"
                "binding limit (bandwidth of the same bytes, or * the FMA peak); below, direct's time per sample at\n"
                "the same n over this row's (spline_sample: at n = segments x per_segment; interleaved medians where\n"
                "the rounds ran): above 1, faster than direct\n");
    const int w = 22;
    std::printf("  %-30s", "");
    for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, tmk_isa_name(isa));
    std::printf("\n");
    for (const Row &c : configs) {
        auto at = [&](tmk_isa isa) {
            Row r = c;
            r.isa = isa;
            return r;
        };
        std::printf("  %-30s", spline_label(c).c_str());
        for (tmk_isa isa : v.cfg.isas) std::printf("%-*s", w, v.cell(at(isa)).c_str());
        std::printf("\n  %-30s", "  x direct's speed");
        for (tmk_isa isa : v.cfg.isas) {
            const double r = v.ratio(direct_of_spline(at(isa)), at(isa));
            std::printf("%-*s", w, std::isfinite(r) ? fmt("%.2fx", r).c_str() : "-");
        }
        std::printf("\n");
    }
}

// ---- Basis-aware kernels, interleaved -------------------------------------------------------------

void print_interleaved(const View &v)
{
    if (!v.interleaved()) return;
    std::printf("\nBasis-aware kernels through the public entry points (argument checks and recognition "
                "included):\nmedians of %d interleaved rounds, each timing every variant of one n in turn for "
                "about %.1f ms of\nCPU time, the order rotated every round. ns per sample; gain = forced "
                "general's time / served's.\n",
                v.cfg.rounds, v.cfg.round_ms);
    const size_t big = (size_t)1 << 24;
    for (tmk_isa isa : v.cfg.contest_isas) {
        std::printf("  %s, n = 1024      %10s %10s %7s | kernels alone: %7s %7s %7s | %s\n", tmk_isa_name(isa),
                    "served", "general", "gain", "served", "general", "gain", "kernel");
        for (Basis b : all_bases) {
            auto at = [&](Kind k) { return v.nsi(mk(k, 1024, isa, 1, 0, b)); };
            const double d = at(Kind::direct), g = at(Kind::direct_general), kd = at(Kind::kernel), kg = at(Kind::kernel_general);
            std::printf("    %-20s %10s %10s %6.2fx |                %7s %7s %6.2fx | %s\n", basis_name(b), ns_str(d).c_str(),
                        ns_str(g).c_str(), g / d, ns_str(kd).c_str(), ns_str(kg).c_str(), kg / kd,
                        tmk_kind_name(v.model.kind_of(mk(Kind::direct, 1024, isa, 1, 0, b))));
        }
        // The entry point's cost: a served call's time over its kernel's, per call.
        std::printf("    entry point cost per call at n = 1024 (served call - its kernel alone), ns:");
        for (Basis b : all_bases)
            std::printf(" %s %.1f", basis_name(b),
                        1024 * (v.nsi(mk(Kind::direct, 1024, isa, 1, 0, b)) - v.nsi(mk(Kind::kernel, 1024, isa, 1, 0, b))));
        std::printf("\n");
        const double glm = v.nsi(mk(Kind::glm, 1024));
        if (std::isfinite(glm))
            std::printf("    glm::catmullRom loop %10s: Catmull-Rom served is %.2fx as fast\n", ns_str(glm).c_str(),
                        glm / v.nsi(mk(Kind::direct, 1024, isa)));
        std::printf("    n <= 16 (both general: below TMK_SPECIALIZE_MIN_N = %d), ns per call, on / off:", TMK_SPECIALIZE_MIN_N);
        for (size_t n : {(size_t)1, (size_t)4, (size_t)16}) {
            const double on = v.nsi(mk(Kind::direct, n, isa)) * (double)n, off = v.nsi(mk(Kind::direct_general, n, isa)) * (double)n;
            std::printf("  n=%zu %s/%s", n, ns_str(on).c_str(), ns_str(off).c_str());
        }
        const double d = v.nsi(mk(Kind::direct, big, isa)), o = v.nsi(mk(Kind::stream, big)), nt = v.nsi(mk(Kind::stream_nt, big));
        std::printf("\n    n = 2^24: direct %s, streaming the same bytes %s (ordinary) %s (non-temporal): %.0f%% of the best\n",
                    ns_str(d).c_str(), ns_str(o).c_str(), ns_str(nt).c_str(), 100 * std::min(o, nt) / d);
    }
}

} // namespace

void print_tables(const View &v)
{
    print_limits(v);
    print_matrix(v);
    print_splines(v);
    print_interleaved(v);
}

} // namespace tb
