// main.cpp -- tmk_bench: google-benchmark rows for strategy x ISA x size x precision, checked, against the limits.
#include <benchmark/benchmark.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>
#include "calls.hpp"

namespace tb {

namespace {
Config cfg;
Model model;
} // namespace

// ---- Rows ------------------------------------------------------------------------------------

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
    if (kind == Kind::fma_peak) return std::string("limit/") + model.peaks[(size_t)peak].name;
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

Row reference_of(const Row &r)
{
    Row ref{Kind::reference};
    ref.basis = r.basis, ref.n = r.n, ref.prec = r.prec;
    return ref;
}

Row direct_of_spline(const Row &r)
{
    Row d{Kind::direct};
    d.isa = r.isa, d.basis = r.basis, d.prec = r.prec;
    d.n = r.kind == Kind::spline_sample ? r.nseg() * r.per_segment : r.n;
    return d;
}

tmk_isa Config::best() const
{
    // tmk_isa orders each architecture's ISAs narrowest first.
    return isas.empty() ? TMK_ISA_SCALAR : *std::max_element(isas.begin(), isas.end());
}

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
    default: return NAN;
    }
}

int Model::peak_for(tmk_isa isa) const
{
    for (size_t i = 0; i < peaks.size(); i++)
        if (peaks[i].isa == isa) return (int)i;
    return peaks.empty() ? -1 : (int)peaks.size() - 1;
}

namespace {
double median_of(std::vector<double> v)
{
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}
} // namespace

double Results::median(const std::string &name) const
{
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) {
        auto m = medians.find(name);
        if (m != medians.end()) return m->second;
        auto q = quick.find(name);
        return q == quick.end() ? NAN : q->second;
    }
    return median_of(it->second);
}

double Results::round_median(const std::string &name) const
{
    auto it = rounds.find(name);
    return it == rounds.end() ? NAN : median_of(it->second);
}

double Results::lowest(const std::string &name) const
{
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) return median(name);
    return *std::min_element(it->second.begin(), it->second.end());
}

double Results::highest(const std::string &name) const
{
    auto it = values.find(name);
    if (it == values.end() || it->second.empty()) return median(name);
    return *std::max_element(it->second.begin(), it->second.end());
}

namespace {

// ---- Timing ----------------------------------------------------------------------------------------

double per_item_units(const Row &r)
{
    return r.kind == Kind::fma_peak ? model.peaks[(size_t)r.peak].lane_fmas(1 << 12) : r.items();
}

// ns per item of each row as last measured in this process, so a row can quote its reference
// and its limits from the same run.
std::map<std::string, double> latest_ns;

// A dependency's time: the value its own row measured, or, when it has not run (filtered out, or
// shuffled after this row, or a limit no row stands for), a short measurement of the same call
// here, on the ISA the caller selected.
double dependency_ns(const Row &dep)
{
    const std::string name = dep.name();
    auto it = latest_ns.find(name);
    if (it != latest_ns.end()) return it->second;
    double best = INFINITY;
    by_prec(dep, [&](auto zero) {
        typedef decltype(zero) S;
        const Io<S> io = io_for<S>(dep);
        with_call(model, dep, io, [&](auto &&call) {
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
    return latest_ns[name] = best * 1e9 / per_item_units(dep);
}

// Which kernel served the call: its kind, as the library picks it (spline_sample has one kernel,
// coefficients per segment and Horner).
std::string kernel_label(const Row &r)
{
    if (r.kind == Kind::spline_sample) return "horner";
    return r.is_tmk() && r.kind != Kind::table ? tmk_kind_name(model.kind_of(r)) : "";
}

template <class S> void run_row_as(benchmark::State &st, const Row &r)
{
    if (r.is_tmk() && tmk_isa_select(r.isa) != TMK_OK) {
        st.SkipWithError("ISA not available");
        return;
    }
    const Io<S> io = io_for<S>(r);
    check_once(model, r, io);

    double ref = NAN, bound = NAN, direct = NAN;
    std::string which;
    if (!r.is_limit()) {
        ref = r.kind == Kind::reference ? NAN : dependency_ns(reference_of(r));
        bound = roofline_ns(model, r, dependency_ns, which);
        if (r.is_spline()) direct = dependency_ns(direct_of_spline(r));
    }

    double t0 = 0, t1 = 0;
    with_call(model, r, io, [&](auto &&call) {
        t0 = cpu_seconds();
        for (auto _ : st) {
            call();
            benchmark::ClobberMemory();
        }
        t1 = cpu_seconds();
    });
    const double units = per_item_units(r), iters = (double)st.iterations();
    const double ns = (t1 - t0) * 1e9 / (iters * units);
    // A limit is what the machine can do: keep its best measurement (google-benchmark calls a
    // row several times while it sizes the run), so noise cannot lower the bar.
    auto it = latest_ns.find(r.name());
    latest_ns[r.name()] = r.is_limit() && it != latest_ns.end() ? std::min(it->second, ns) : ns;

    using C = benchmark::Counter;
    st.SetItemsProcessed((int64_t)(iters * units));
    if (r.kind == Kind::fma_peak) {
        st.counters["lane_fma_per_ns"] = C(units * 1e-9, C::kIsIterationInvariantRate);
        return;
    }
    st.SetBytesProcessed((int64_t)(iters * r.bytes()));
    st.counters["ns_per_sample"] = C(units * 1e-9, C::kIsIterationInvariantRate | C::kInvert);
    if (r.is_limit()) return;
    st.counters["speedup"] = r.kind == Kind::reference ? 1.0 : ref / ns;
    st.counters["limit_frac"] = bound / ns;
    std::string label = "vs " + which;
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

void run_row(benchmark::State &st, const Row &r)
{
    by_prec(r, [&](auto zero) { run_row_as<decltype(zero)>(st, r); });
}

// ---- The matrix ----------------------------------------------------------------------------------

// Rows are collected first, each name once, then registered grouped by n and precision (the pool
// holds one group), each group in the order its rows were wanted: limits, references, tmk rows
// (a spline row after the direct row it quotes), peers; so a row finds what it quotes already
// measured.
class Matrix {
    std::vector<Row> rows_;
    std::set<std::string> names_;

  public:
    void want(const Row &r)
    {
        if (names_.insert(r.name()).second) rows_.push_back(r);
    }
    std::vector<Row> ordered() const
    {
        std::vector<Row> v = rows_;
        std::stable_sort(v.begin(), v.end(), [](const Row &a, const Row &b) {
            return a.n != b.n ? a.n < b.n : a.prec < b.prec;
        });
        return v;
    }
};

Row mk(Kind k, size_t n, tmk_isa isa, Prec p = Prec::f32, Basis b = Basis::catmull_rom)
{
    Row r{k};
    r.n = n, r.isa = isa, r.prec = p, r.basis = b;
    return r;
}

// Every strategy at one n and precision on the given ISAs; stream limits and the peers only for
// float, the other bases only where asked.
void strategies(Matrix &m, size_t n, Prec p, const std::vector<tmk_isa> &isas, const std::vector<size_t> &channels,
                const std::vector<size_t> &entries, bool basis_rows, bool batched_general)
{
    if (p == Prec::f32) {
        std::set<size_t> stream_ch(channels.begin(), channels.end());
        stream_ch.insert(1);
        for (size_t c : stream_ch)
            for (Kind k : {Kind::stream, Kind::stream_nt}) {
                if (k == Kind::stream_nt && !stream_nontemporal_supported()) continue;
                Row r = mk(k, n, TMK_ISA_SCALAR);
                r.nch = c;
                m.want(r);
            }
    }
    std::vector<Basis> bases = {Basis::catmull_rom};
    if (basis_rows) bases.insert(bases.end(), std::begin(other_bases), std::end(other_bases));
    for (Basis b : bases) m.want(mk(Kind::reference, n, TMK_ISA_SCALAR, p, b));
    for (tmk_isa isa : isas) {
        // Each basis as the library serves it, then forced through the general kernel.
        for (Kind k : {Kind::direct, Kind::direct_general})
            for (Basis b : bases) m.want(mk(k, n, isa, p, b));
        for (Kind k : {Kind::batched, Kind::batched_general}) {
            if (k == Kind::batched_general && !batched_general) continue;
            Row r = mk(k, n, isa, p);
            for (size_t c : channels) {
                r.nch = c;
                m.want(r);
            }
        }
        Row r = mk(Kind::table, n, isa, p);
        for (size_t e : entries) {
            r.entries = e;
            m.want(r);
        }
    }
    if (p == Prec::f32)
        for (Kind k : {Kind::naive_native, Kind::naive_baseline, Kind::glm}) {
#ifndef TMK_BENCH_HAVE_GLM
            if (k == Kind::glm) continue;
#endif
            m.want(mk(k, n, TMK_ISA_SCALAR));
        }
}

// Issue 6's spline rows on one ISA and precision: spline_eval with random and sorted u at 10^6
// parameters over 10^3 and 10^6 control values (Catmull-Rom, one channel and three; a Bezier
// step-3 chain), spline_sample over 4096 segments; each after the direct row it is compared with.
// sorted_only: the rows the targets name (sorted u; sampling at 256 per segment).
void splines(Matrix &m, tmk_isa isa, Prec p, bool sorted_only, bool batched)
{
    auto want = [&](const Row &r) {
        m.want(direct_of_spline(r));
        m.want(r);
    };
    const size_t n = 1000000;
    for (size_t np : {(size_t)1000, (size_t)1000000})
        for (bool sorted : {true, false}) {
            if (sorted_only && !sorted) continue;
            Row r = mk(Kind::spline_eval, n, isa, p);
            r.npoints = np, r.sorted = sorted;
            want(r);
            if (!batched) continue;
            r.kind = Kind::spline_batched;
            r.nch = 3;
            want(r);
        }
    if (!sorted_only) {
        Row r = mk(Kind::spline_eval, n, isa, p, Basis::bezier);
        r.npoints = 1000, r.sorted = true; // 333 segments of step 3
        want(r);
    }
    for (size_t ps : {(size_t)16, (size_t)256}) {
        if (sorted_only && ps != 256) continue;
        Row r = mk(Kind::spline_sample, 4096 * ps + 1, isa, p);
        r.npoints = 4096 + 3, r.per_segment = ps;
        want(r);
    }
}

// The default run: the strategy matrix over cfg.sizes on every ISA, plus on the best ISA only the
// rows that answer a target question (issue 3: direct and batched 4 channels at n = 512 and
// 4096; issue 6: f64 direct at L1, the sorted-u spline rows, spline_sample at 256 per segment,
// and the direct rows they are compared with). --full: all of it on every ISA, float64 beside
// float32 at cfg.f64_sizes, every spline row, and direct on and off at n = 1, 4, 16.
std::vector<Row> wanted_rows()
{
    Matrix m;
    for (size_t p = 0; p < model.peaks.size(); p++) {
        Row r{Kind::fma_peak};
        r.peak = (int)p;
        m.want(r);
    }
    for (size_t n : cfg.sizes)
        strategies(m, n, Prec::f32, cfg.isas, cfg.nchannels, cfg.entries, n == cfg.sizes.front(), cfg.full);
    const tmk_isa best = cfg.best();
    const std::vector<tmk_isa> extra = cfg.full ? cfg.isas : std::vector<tmk_isa>{best};
    // Issue 3's batched targets, as served and (what issue 3 wrote them for) forced general.
    for (tmk_isa isa : extra)
        for (size_t n : {(size_t)512, (size_t)4096})
            for (Kind k : {Kind::direct, Kind::direct_general, Kind::batched, Kind::batched_general}) {
                Row r = mk(k, n, isa);
                if (r.has_channels()) r.nch = 4;
                m.want(r);
            }
    for (size_t n : cfg.f64_sizes) {
        if (cfg.full) {
            strategies(m, n, Prec::f64, cfg.isas, cfg.f64_channels, cfg.f64_entries, false, false);
        } else {
            m.want(mk(Kind::reference, n, TMK_ISA_SCALAR, Prec::f64));
            m.want(mk(Kind::direct, n, best, Prec::f64));
        }
    }
    for (tmk_isa isa : extra) {
        splines(m, isa, Prec::f32, !cfg.full, true);
        if (cfg.full) splines(m, isa, Prec::f64, false, false);
    }
    if (cfg.full)
        for (size_t n : {(size_t)1, (size_t)4, (size_t)16})
            for (tmk_isa isa : cfg.isas)
                for (Kind k : {Kind::direct, Kind::direct_general}) m.want(mk(k, n, isa));
    return m.ordered();
}

// The counts the registered rows' FMA bounds need.
void count_for(const std::vector<Row> &rows)
{
    model.reference = count_reference();
    model.table = count_table();
    model.glm = count_glm();
    for (int k = 0; k < TMK_KIND_COUNT; k++) {
        const tmk_kind kind = (tmk_kind)k;
        model.direct[kind] = count_direct(kind);
        model.spline[kind] = count_spline(kind);
        for (const Row &r : rows) {
            if (r.has_channels() && !r.is_limit() && !r.is_spline() && !model.batched.count({kind, r.nch}))
                model.batched[{kind, r.nch}] = count_batched(kind, r.nch);
            if (r.kind == Kind::spline_batched && !model.spline_batched.count({kind, r.nch}))
                model.spline_batched[{kind, r.nch}] = count_spline_batched(kind, r.nch);
        }
    }
    for (const Row &r : rows)
        if (r.kind == Kind::spline_sample && !model.sample.count(r.per_segment))
            model.sample[r.per_segment] = count_sample(r.per_segment);
}

std::vector<Row> register_rows(const std::vector<Row> &rows)
{
    std::vector<Row> added;
    for (const Row &r : rows) {
        if (r.bytes() > cfg.max_bytes) {
            std::fprintf(stderr, "tmk_bench: leaving out %s: its arrays need %.2f GiB (--max_gib)\n",
                         r.name().c_str(), r.bytes() / (1ull << 30));
            continue;
        }
        benchmark::RegisterBenchmark(r.name().c_str(), [r](benchmark::State &st) { run_row(st, r); });
        added.push_back(r);
        const bool matrix = !r.is_limit() && !r.is_spline();
        if (matrix && std::find(cfg.matrix_sizes.begin(), cfg.matrix_sizes.end(), r.n) == cfg.matrix_sizes.end())
            cfg.matrix_sizes.push_back(r.n);
    }
    std::sort(cfg.matrix_sizes.begin(), cfg.matrix_sizes.end());
    return added;
}

// ---- Display -------------------------------------------------------------------------------------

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
                    std::snprintf(line, sizeof line, "  %-44s %9.4f ns/sample %8.1fx %6.1f%% %s\n",
                                  name.c_str(), get("ns_per_sample"), get("speedup"),
                                  100 * get("limit_frac"), run.report_label.c_str());
                o << line << std::flush;
            }
        }
        if (!compact) ConsoleReporter::ReportRuns(runs);
    }
};

// ---- Command line ----------------------------------------------------------------------------------

void usage(const char *argv0)
{
    std::printf(
        "usage: %s [google-benchmark flags] [options]\n"
        "  --report            after the rows, print the summary and the lookup-table tradeoff report\n"
        "  --report_out=FILE   also write the report as JSON (for plot.py)\n"
        "  --full              the whole matrix (default: the documented subset, see below)\n"
        "  --isa=LIST          tmk ISAs to time, e.g. avx2,avx512 (default: every available one)\n"
        "  --sizes=LIST        n values of the strategy matrix, e.g. 1024,2^22 (default 1024,65536,\n"
        "                      2^24; full: 256,512,1024,4096,65536,2^22,2^24); other bases at the smallest\n"
        "  --channels=LIST     batched channel counts (default 1,4,8; full: 1,2,3,4,8)\n"
        "  --entries=LIST      table sizes (default and full: 16,64,256,1000,4096,65536)\n"
        "  --f64_sizes=LIST    n of the float64 rows (default 512,1024: direct on the best ISA; full:\n"
        "                      512,1024,2^22: direct, batched 1 and 4 channels, tables 1000 and 65536)\n"
        "  --rounds=R          interleaved rounds of the target comparisons (default 31, 0: none)\n"
        "  --round_ms=X        CPU milliseconds of one variant's batch of calls in a round (default 2)\n"
        "  --accuracy_samples=N t values for the accuracy table (default 2^20)\n"
        "  --max_gib=X         leave out rows whose arrays exceed X GiB (default 3.5)\n"
        "  --rows=compact|full how to show rows (default: compact with --report, else full)\n"
        "Besides the matrix, the default run times on the best ISA only the rows a target names\n"
        "(spline_eval with sorted u, spline_sample at 256 per segment, f64 direct at n = 512 and 1024,\n"
        "direct and batched, served and forced general, at n = 512 and 4096); --full times every row\n"
        "on every ISA.\n"
        "google-benchmark flags work as usual: --benchmark_filter, --benchmark_repetitions,\n"
        "--benchmark_min_time (1.7.1: seconds, no suffix), --benchmark_out, --benchmark_out_format.\n"
        "Rows are grouped by n; a shuffled order (--benchmark_enable_random_interleaving) works but\n"
        "rebuilds the input arrays whenever n changes.\n\n",
        argv0);
}

[[noreturn]] void bad_arg(const std::string &a, const char *why)
{
    std::fprintf(stderr, "tmk_bench: %s: %s (see --help)\n", a.c_str(), why);
    std::exit(2);
}

std::vector<std::string> split(const std::string &s)
{
    std::vector<std::string> v;
    size_t p = 0;
    while (p <= s.size()) {
        size_t q = s.find(',', p);
        if (q == std::string::npos) q = s.size();
        if (q > p) v.push_back(s.substr(p, q - p));
        p = q + 1;
    }
    return v;
}

// "4096", "2^22", "64k", "16M".
size_t parse_count(const std::string &s, const std::string &arg)
{
    char *end = nullptr;
    unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (end == s.c_str()) bad_arg(arg, "not a number");
    if (*end == '^') {
        const unsigned long long e = std::strtoull(end + 1, &end, 10);
        if (e > 40) bad_arg(arg, "exponent too large");
        unsigned long long p = 1;
        for (unsigned long long i = 0; i < e; i++) p *= v;
        v = p;
    } else if (*end == 'k' || *end == 'K') {
        v <<= 10, end++;
    } else if (*end == 'M') {
        v <<= 20, end++;
    }
    if (*end || v == 0) bad_arg(arg, "not a positive count");
    return (size_t)v;
}

std::vector<size_t> parse_counts(const std::string &list, const std::string &arg)
{
    std::vector<size_t> v;
    for (const std::string &s : split(list)) v.push_back(parse_count(s, arg));
    if (v.empty()) bad_arg(arg, "empty list");
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

std::vector<tmk_isa> parse_isas(const std::string &list, const std::string &arg)
{
    std::vector<tmk_isa> v;
    for (const std::string &s : split(list)) {
        int found = -1;
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (s == tmk_isa_name((tmk_isa)i)) found = i;
        if (found < 0) bad_arg(arg, ("unknown ISA " + s).c_str());
        if (!tmk_isa_available((tmk_isa)found)) bad_arg(arg, (s + " is not available on this machine").c_str());
        v.push_back((tmk_isa)found);
    }
    return v;
}

bool value_of(const std::string &a, const char *flag, std::string &v)
{
    const size_t l = std::strlen(flag);
    if (a.compare(0, l, flag) != 0 || a.size() <= l || a[l] != '=') return false;
    v = a.substr(l + 1);
    return true;
}

} // namespace
} // namespace tb

int main(int argc, char **argv)
{
    using namespace tb;
    // google-benchmark consumes its own flags; note the two the summary should quote first.
    bool listing = false;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i], v;
        if (value_of(a, "--benchmark_min_time", v)) cfg.min_time = v;
        if (value_of(a, "--benchmark_repetitions", v)) cfg.repetitions = v;
        if (a.rfind("--benchmark_list_tests", 0) == 0) listing = a.find("=false") == std::string::npos;
        // google-benchmark answers --help with its own flags and exits: ours first.
        if (a == "--help" || a == "-h") usage(argv[0]);
    }
    benchmark::Initialize(&argc, argv);

    bool report = false;
    std::string rows_mode, isas, sizes, channels, entries, f64_sizes;
    for (int i = 1; i < argc; i++) {
        const std::string a = argv[i];
        std::string v;
        if (a == "--report") {
            report = true;
        } else if (a == "--full") {
            cfg.full = true;
        } else if (value_of(a, "--report_out", v)) {
            cfg.report_out = v;
        } else if (value_of(a, "--isa", v)) {
            isas = v;
        } else if (value_of(a, "--sizes", v)) {
            sizes = v;
        } else if (value_of(a, "--channels", v)) {
            channels = v;
        } else if (value_of(a, "--entries", v)) {
            entries = v;
        } else if (value_of(a, "--f64_sizes", v)) {
            f64_sizes = v;
        } else if (value_of(a, "--rounds", v)) {
            cfg.rounds = std::atoi(v.c_str());
            if (cfg.rounds < 0) bad_arg(a, "a count of rounds");
        } else if (value_of(a, "--round_ms", v)) {
            cfg.round_ms = std::atof(v.c_str());
            if (!(cfg.round_ms > 0)) bad_arg(a, "a positive time");
        } else if (value_of(a, "--accuracy_samples", v)) {
            cfg.accuracy_samples = parse_count(v, a);
        } else if (value_of(a, "--max_gib", v)) {
            cfg.max_bytes = std::atof(v.c_str()) * (1ull << 30);
        } else if (value_of(a, "--rows", v) && (v == "compact" || v == "full")) {
            rows_mode = v;
        } else {
            bad_arg(a, "unknown option");
        }
    }
    if (isas.empty()) {
        for (int i = 0; i < TMK_ISA_COUNT; i++)
            if (tmk_isa_available((tmk_isa)i)) cfg.isas.push_back((tmk_isa)i);
    } else {
        cfg.isas = parse_isas(isas, "--isa");
    }
    cfg.sizes = parse_counts(!sizes.empty() ? sizes : cfg.full ? "256,512,1024,4096,65536,2^22,2^24" : "1024,65536,2^24", "--sizes");
    cfg.nchannels = parse_counts(!channels.empty() ? channels : cfg.full ? "1,2,3,4,8" : "1,4,8", "--channels");
    cfg.entries = parse_counts(!entries.empty() ? entries : "16,64,256,1000,4096,65536", "--entries");
    cfg.f64_sizes = parse_counts(!f64_sizes.empty() ? f64_sizes : cfg.full ? "512,1024,2^22" : "512,1024", "--f64_sizes");
    for (size_t e : cfg.entries)
        if (e < 2 || e > TMK_LUT_MAX_ENTRIES) bad_arg("--entries", "a table has 2 .. 2^20 entries");
    cfg.contest_isas = cfg.full ? cfg.isas : std::vector<tmk_isa>{cfg.best()};

    // The counts must come from the code the library runs: refuse to go on if they drifted.
    const std::string drift = check_counted_code();
    if (!drift.empty()) {
        std::fprintf(stderr, "tmk_bench: the counted code no longer matches the library:\n%s", drift.c_str());
        return 2;
    }
    model.peaks = available_fma_peaks();
    const std::vector<Row> wanted = wanted_rows();
    count_for(wanted);
    const std::vector<Row> rows = register_rows(wanted);
    const bool compact = !listing && (rows_mode.empty() ? report : rows_mode == "compact");
    Recorder rec(compact, isatty(1) ? benchmark::ConsoleReporter::OO_ColorTabular
                                    : benchmark::ConsoleReporter::OO_Tabular);
    if (compact) rec.SetOutputStream(&std::cerr);
    benchmark::RunSpecifiedBenchmarks(&rec);
    for (const auto &kv : latest_ns)
        if (!rec.results.values.count(kv.first) && !rec.results.medians.count(kv.first))
            rec.results.quick[kv.first] = kv.first.rfind("limit/fma", 0) == 0 ? 1.0 / kv.second : kv.second;
    if (report && !listing) {
        pool.clear(); // the last group's arrays: up to 2.7 GiB the rounds do not need
        run_interleaved(cfg, model, rows, rec.results);
        print_report(cfg, model, rows, rec.results);
    }
    benchmark::Shutdown();
    for (auto &l : luts) tmk_lut_destroy(l.second);
    return 0;
}
