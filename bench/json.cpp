// json.cpp -- the report as JSON (tmk_report.json), what plot.py draws from.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>
#include "cpu.hpp"
#include "parts.hpp"

namespace tb {
namespace {

std::string jstr(const std::string &s)
{
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        if ((unsigned char)c < 0x20) {
            o += fmt("\\u%04x", c);
            continue;
        }
        o += c;
    }
    return o + "\"";
}
std::string jnum(double x) { return std::isfinite(x) ? fmt("%.6g", x) : "null"; }
std::string jcounts(const OpCounts &c)
{
    return fmt("{\"mul\": %g, \"addsub\": %g, \"fma\": %g, \"minmax\": %g, \"cvt\": %g, \"load\": %g, \"store\": %g}",
               c.mul, c.addsub, c.fma, c.minmax, c.cvt, c.load, c.store);
}
std::string jerr(const Err &e)
{
    return fmt("\"max_abs\": %s, \"max_rel\": %s, \"violations\": %ld", jnum(e.max_abs).c_str(),
               jnum(e.max_rel).c_str(), e.violations);
}

} // namespace

void write_json(const View &v, const Accuracy &acc, const std::vector<std::string> &ver,
                const std::vector<Target> &ts, const std::string &date)
{
    std::ofstream f(v.cfg.report_out);
    if (!f) {
        std::fprintf(stderr, "tmk_bench: cannot write %s\n", v.cfg.report_out.c_str());
        return;
    }
    const CpuId &cpu = cpu_id();
    f << "{\n  \"cpu\": " << jstr(cpu_model()) << ",\n  \"cpu_id\": {\"vendor\": " << jstr(cpu.vendor)
      << ", \"family\": " << cpu.family << ", \"model\": " << cpu.model << ", \"stepping\": " << cpu.stepping
      << ", \"uarch\": " << jstr(cpu.uarch) << ", \"tag\": " << jstr(cpu.tag()) << "},\n  \"date\": " << jstr(date)
      << ",\n  \"isas\": [";
    for (size_t i = 0; i < v.cfg.isas.size(); i++) f << (i ? ", " : "") << jstr(tmk_isa_name(v.cfg.isas[i]));
    f << "],\n  \"sizes\": [";
    for (size_t i = 0; i < v.cfg.sizes.size(); i++) f << (i ? ", " : "") << v.cfg.sizes[i];
    f << "],\n  \"counts\": {\"reference\": " << jcounts(v.model.reference) << ", \"table\": " << jcounts(v.model.table)
      << ", \"glm\": " << jcounts(v.model.glm);
    for (const auto &d : v.model.direct) f << ",\n    \"direct_" << tmk_kind_name(d.first) << "\": " << jcounts(d.second);
    for (const auto &c : v.model.curve)
        f << ",\n    \"curve_dim" << c.first.first << "_nderiv" << c.first.second << "\": " << jcounts(c.second);
    f << "},\n";
    f << "  \"accuracy\": {\"samples\": " << v.cfg.accuracy_samples << ", \"reference\": {" << jerr(acc.reference)
      << "}, \"direct\": {" << jerr(acc.direct) << "}, \"table\": [";
    for (size_t i = 0; i < acc.table.size(); i++)
        f << (i ? ", " : "") << "\n    {\"entries\": " << acc.table[i].first << ", \"bound\": " << jnum(acc.bound[i])
          << ", " << jerr(acc.table[i].second) << "}";
    f << "]},\n  \"ns_per_sample\": {";
    bool first = true;
    std::map<std::string, double> all = v.res.medians;
    for (const auto &kv : v.res.values) all[kv.first] = v.res.median(kv.first);
    for (const auto &kv : all) {
        f << (first ? "" : ",") << "\n    " << jstr(kv.first) << ": " << jnum(kv.second);
        first = false;
    }
    f << "},\n  \"interleaved_median_ns\": {";
    first = true;
    for (const auto &kv : v.res.rounds) {
        f << (first ? "" : ",") << "\n    " << jstr(kv.first) << ": " << jnum(v.res.round_median(kv.first));
        first = false;
    }
    f << "},\n  \"targets\": [";
    for (size_t i = 0; i < ts.size(); i++)
        f << (i ? "," : "") << "\n    {\"issue\": " << jstr(ts[i].issue) << ", \"machine\": " << jstr(cpu.tag())
          << ", \"what\": " << jstr(ts[i].what)
          << ", \"source\": " << jstr(ts[i].source) << ", \"value\": " << jnum(ts[i].value) << ", \"goal\": " << jnum(ts[i].goal) << ", \"at_most\": "
          << (ts[i].at_most ? "true" : "false") << ", \"result\": "
          << jstr(!ts[i].measured() ? "not measured" : ts[i].pass() ? "PASS" : "MISS") << "}";
    f << "],\n  \"verdict\": [";
    for (size_t i = 0; i < ver.size(); i++) f << (i ? "," : "") << "\n    " << jstr(ver[i]);
    f << "]\n}\n";
}

} // namespace tb
