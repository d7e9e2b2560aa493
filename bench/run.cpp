// run.cpp -- each google-benchmark row: checked once, timed in CPU time, quoting its reference and limits.
#include "run.hpp"
#include <benchmark/benchmark.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include "check.hpp"

namespace tb {

// A dependency's time: the value its own row measured, or, when it has not run (filtered out, or
// shuffled after this row, or a limit no row stands for), a short measurement of the same call
// here, on the ISA the caller selected.
double Runner::dependency_ns(const Row &dep)
{
    const std::string name = dep.name();
    auto it = latest_ns_.find(name);
    if (it != latest_ns_.end()) return it->second;
    double best = INFINITY;
    by_prec(dep, [&](auto zero) {
        typedef decltype(zero) S;
        const Io<S> io = io_for<S>(session_, dep);
        with_call(dep, io, [&](auto &&call) {
            // Batches of k calls, k doubled until a batch takes 5 ms, so that reading the clock
            // (a system call) stays out of the measurement; then the best of three such batches.
            auto batch = [&](long k) {
                const double t0 = cpu_seconds();
                for (long i = 0; i < k; i++) call();
                return cpu_seconds() - t0;
            };
            long k = 1;
            while (batch(k) < 0.005) k *= 2;
            for (int rep = 0; rep < 3; rep++) best = std::min(best, batch(k) / (double)k);
        });
    });
    return latest_ns_[name] = best * 1e9 / dep.units();
}

// Which kernel served the call: its kind, as the library picks it (spline_sample has one kernel,
// coefficients per segment and Horner).
std::string Runner::kernel_label(const Row &r) const
{
    if (r.kind == Kind::spline_sample || r.kind == Kind::curve) return "horner";
    return r.is_tmk() && r.kind != Kind::table && !r.is_arclen() ? tmk_kind_name(model_.kind_of(r)) : "";
}

template <class S> void Runner::run_row_as(benchmark::State &st, const Row &r)
{
    if (r.is_tmk() && tmk_isa_select(r.isa) != TMK_OK) {
        st.SkipWithError("ISA not available");
        return;
    }
    const Io<S> io = io_for<S>(session_, r);
    check_once(session_, r, io);

    double ref = NAN, bound = NAN, direct = NAN;
    std::string which;
    if (!r.is_limit()) {
        ref = r.has_reference() ? dependency_ns(reference_of(r)) : NAN;
        // create allocates and computes per segment, arc length searches tables: no streaming or
        // FMA limit describes them.
        if (!r.is_create() && !r.is_arclen())
            bound = roofline_ns(model_, r, [this](const Row &x) { return dependency_ns(x); }, which);
        if (r.is_spline()) direct = dependency_ns(direct_of_spline(r));
    }

    double t0 = 0, t1 = 0;
    with_call(r, io, [&](auto &&call) {
        t0 = cpu_seconds();
        for (auto _ : st) {
            call();
            benchmark::ClobberMemory();
        }
        t1 = cpu_seconds();
    });
    const double units = r.units(), iters = (double)st.iterations();
    const double ns = (t1 - t0) * 1e9 / (iters * units);
    // A limit is what the machine can do: keep its best measurement (google-benchmark calls a
    // row several times while it sizes the run), so noise cannot lower the bar.
    auto it = latest_ns_.find(r.name());
    latest_ns_[r.name()] = r.is_limit() && it != latest_ns_.end() ? std::min(it->second, ns) : ns;

    using C = benchmark::Counter;
    st.SetItemsProcessed((int64_t)(iters * units));
    if (r.kind == Kind::fma_peak) {
        st.counters["lane_fma_per_ns"] = C(units * 1e-9, C::kIsIterationInvariantRate);
        return;
    }
    st.SetBytesProcessed((int64_t)(iters * r.bytes()));
    st.counters["ns_per_sample"] = C(units * 1e-9, C::kIsIterationInvariantRate | C::kInvert);
    if (r.is_limit()) return;
    if (r.has_reference() || r.kind == Kind::reference) st.counters["speedup"] = r.kind == Kind::reference ? 1.0 : ref / ns;
    if (std::isfinite(bound)) st.counters["limit_frac"] = bound / ns;
    std::string label = std::isfinite(bound) ? "vs " + which : "";
    const std::string k = kernel_label(r);
    if (!k.empty()) label += " " + k;
    if (r.is_spline()) {
        // Direct's time per sample over this row's: the issue-6 ratio, as a counter and in the label.
        st.counters["vs_direct"] = direct / ns;
        char buf[64];
        std::snprintf(buf, sizeof buf, ", %.2fx direct's speed", direct / ns);
        label += buf;
    }
    st.SetLabel(label);
}

std::vector<Row> Runner::register_rows(const std::vector<Row> &rows)
{
    std::vector<Row> added;
    for (const Row &r : rows) {
        if (r.bytes() > cfg_.max_bytes) {
            std::fprintf(stderr, "tmk_bench: leaving out %s: its arrays need %.2f GiB (--max_gib)\n",
                         r.name().c_str(), r.bytes() / (1ull << 30));
            continue;
        }
        benchmark::RegisterBenchmark(r.name().c_str(), [this, r](benchmark::State &st) {
            by_prec(r, [&](auto zero) { run_row_as<decltype(zero)>(st, r); });
        });
        added.push_back(r);
        const bool matrix = !r.is_limit() && !r.is_spline() && !r.is_curve();
        if (matrix && std::find(cfg_.matrix_sizes.begin(), cfg_.matrix_sizes.end(), r.n) == cfg_.matrix_sizes.end())
            cfg_.matrix_sizes.push_back(r.n);
    }
    std::sort(cfg_.matrix_sizes.begin(), cfg_.matrix_sizes.end());
    return added;
}

namespace {

// A counter as printf would show it, or "-" where the row has none.
std::string or_dash(const char *f, double x)
{
    if (!std::isfinite(x)) return "-";
    char b[32];
    std::snprintf(b, sizeof b, f, x);
    return b;
}

// Records every repetition for the report, and shows the rows either as google-benchmark's table
// or, in report mode, as one short line each on stderr (the summary goes to stdout).
class Recorder : public benchmark::ConsoleReporter {
  public:
    Results results;
    bool compact;
    explicit Recorder(bool compact_, OutputOptions o) : ConsoleReporter(o), compact(compact_) {}

    void ReportRuns(const std::vector<Run> &runs) override
    {
        for (const Run &run : runs) {
            const std::string name = run.run_name.function_name;
            if (run.error_occurred && compact)
                GetOutputStream() << "  " << name << ": " << run.error_message << "\n";
            // Repetitions are kept one by one; of the aggregates only the median, for runs with
            // --benchmark_report_aggregates_only.
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            if ((run.run_type != Run::RT_Iteration && !median) || run.error_occurred) continue;
            auto get = [&](const char *c) {
                auto it = run.counters.find(c);
                return it == run.counters.end() ? NAN : it->second.value;
            };
            const bool fma = name.rfind("limit/fma", 0) == 0;
            const double value = fma ? get("lane_fma_per_ns") : get("ns_per_sample");
            if (median)
                results.medians[name] = value;
            else
                results.values[name].push_back(value);
            results.labels[name] = run.report_label;
            if (compact) {
                std::ostream &o = GetOutputStream();
                char line[256];
                if (fma)
                    std::snprintf(line, sizeof line, "  %-44s %9.2f lane-FMA/ns\n", name.c_str(), get("lane_fma_per_ns"));
                else if (name.rfind("limit/", 0) == 0)
                    std::snprintf(line, sizeof line, "  %-44s %9.4f ns/sample %8.2f GB/s\n", name.c_str(),
                                  get("ns_per_sample"), get("bytes_per_second") * 1e-9);
                else
                    std::snprintf(line, sizeof line, "  %-44s %9.4f ns/sample %8s %7s %s\n", name.c_str(),
                                  get("ns_per_sample"), or_dash("%.1fx", get("speedup")).c_str(),
                                  or_dash("%.1f%%", 100 * get("limit_frac")).c_str(), run.report_label.c_str());
                o << line << std::flush;
            }
        }
        if (!compact) ConsoleReporter::ReportRuns(runs);
    }
};

} // namespace

Results Runner::run(bool compact)
{
    Recorder rec(compact, isatty(1) ? benchmark::ConsoleReporter::OO_ColorTabular : benchmark::ConsoleReporter::OO_Tabular);
    if (compact) rec.SetOutputStream(&std::cerr);
    benchmark::RunSpecifiedBenchmarks(&rec);
    for (const auto &kv : latest_ns_)
        if (!rec.results.values.count(kv.first) && !rec.results.medians.count(kv.first))
            rec.results.quick[kv.first] = kv.first.rfind("limit/fma", 0) == 0 ? 1.0 / kv.second : kv.second;
    return rec.results;
}

} // namespace tb
