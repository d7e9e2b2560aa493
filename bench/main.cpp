// main.cpp -- tmk_bench's command line: what to time, then the rows, the interleaved rounds and the report.
#include <benchmark/benchmark.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#include "calls.hpp"
#include "config.hpp"
#include "interleave.hpp"
#include "matrix.hpp"
#include "model.hpp"
#include "report.hpp"
#include "results.hpp"
#include "run.hpp"

namespace tb {
namespace {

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
        "  --families=LIST     only these row families (and so contests and report parts): strategies,\n"
        "                      targets, splines, curves, arclen (default: all), e.g. --families=arclen\n"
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
    Config cfg;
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
        } else if (value_of(a, "--families", v)) {
            for (const std::string &f : split(v)) {
                if (std::find_if(std::begin(family_names), std::end(family_names),
                                 [&](const char *x) { return f == x; }) == std::end(family_names))
                    bad_arg(a, ("unknown family " + f).c_str());
                cfg.families.push_back(f);
            }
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
    Model model;
    model.peaks = available_fma_peaks();
    const std::vector<Row> wanted = wanted_rows(cfg, model);
    model.count_for(wanted);
    Session session;
    Runner runner(cfg, model, session);
    const std::vector<Row> rows = runner.register_rows(wanted);
    const bool compact = !listing && (rows_mode.empty() ? report : rows_mode == "compact");
    Results results = runner.run(compact);
    if (report && !listing) {
        session.pool.clear(); // the last group's arrays: up to 2.7 GiB the rounds do not need
        run_interleaved(cfg, session, rows, results);
        print_report(cfg, model, rows, results);
    }
    benchmark::Shutdown();
    return 0;
}
