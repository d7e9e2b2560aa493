// format.cpp -- the number formats of the report.
#include "format.hpp"
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace tb {

std::string fmt(const char *f, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, f);
    std::vsnprintf(buf, sizeof buf, f, ap);
    va_end(ap);
    return buf;
}

// ns with three significant digits, or "-" when not measured.
std::string ns_str(double ns)
{
    if (!std::isfinite(ns)) return "-";
    return ns < 1 ? fmt("%.3f", ns) : ns < 10 ? fmt("%.2f", ns) : fmt("%.1f", ns);
}

std::string bytes_str(double b)
{
    if (b < 1 << 20) return fmt("%.0f KiB", b / 1024);
    if (b < 1 << 30) return fmt("%.1f MiB", b / (1 << 20));
    return fmt("%.2f GiB", b / (1 << 30));
}

// Where a row's arrays live: their size, and the cache level they fit when the OS tells us.
std::string where(double bytes)
{
    std::string s = bytes_str(bytes);
    const auto &caches = benchmark::CPUInfo::Get().caches;
    if (caches.empty()) return s;
    for (const auto &c : caches)
        if (c.type != "Instruction" && bytes <= (double)c.size) return s + ", fits L" + std::to_string(c.level);
    return s + ", memory";
}

// "10^6" for powers of ten and "2^22" for powers of two past 1000, else the number.
std::string count_str(size_t n)
{
    int e = 0;
    for (size_t x = n; x >= 10 && x % 10 == 0; x /= 10) e++;
    if (n >= 1000 && std::pow(10.0, e) == (double)n) return fmt("10^%d", e);
    if (n >= 65536 && (n & (n - 1)) == 0) return fmt("2^%d", (int)std::log2((double)n));
    return fmt("%zu", n);
}

} // namespace tb
