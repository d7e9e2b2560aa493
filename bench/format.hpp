// format.hpp -- the number formats of the report: ns, bytes, counts.
#ifndef TMK_BENCH_FORMAT_HPP
#define TMK_BENCH_FORMAT_HPP
#include <cstddef>
#include <string>

namespace tb {

std::string fmt(const char *f, ...) __attribute__((format(printf, 1, 2)));
std::string ns_str(double ns);   // three significant digits, or "-" when not measured
std::string bytes_str(double b); // KiB, MiB, GiB
std::string where(double bytes); // the size, and the cache level it fits when the OS says
std::string count_str(size_t n); // "10^6", "2^22" or the number

} // namespace tb
#endif
