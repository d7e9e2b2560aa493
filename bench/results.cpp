// results.cpp -- medians and extremes of what the rows and the rounds measured.
#include "results.hpp"
#include <algorithm>
#include <cmath>

namespace tb {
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

} // namespace tb
