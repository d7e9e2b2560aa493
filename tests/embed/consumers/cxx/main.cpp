// main.cpp -- the C++17 consumer: tmk.h from C++ (std::vector, std::array, constexpr version), Bezier against de Casteljau in long double.
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tmk.h"

static_assert(TMK_VERSION == TMK_VERSION_MAJOR * 10000 + TMK_VERSION_MINOR * 100 + TMK_VERSION_PATCH,
              "TMK_VERSION is its three parts");

namespace {

// de Casteljau: repeated linear interpolation, nothing in common with tmk's matrix form.
long double de_casteljau(std::array<long double, 4> p, long double t)
{
    for (int level = 3; level > 0; --level)
        for (int i = 0; i < level; ++i) p[i] = p[i] + t * (p[i + 1] - p[i]);
    return p[0];
}

}  // namespace

int main()
{
    constexpr std::size_t n = 513;
    std::vector<float> t(n), out(n);
    std::array<std::vector<float>, 4> k;
    for (auto &v : k) v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        t[i] = static_cast<float>(i) / static_cast<float>(n - 1);
        for (std::size_t j = 0; j < 4; ++j)
            k[j][i] = static_cast<float>(std::sin(0.37 * static_cast<double>(i) + static_cast<double>(j)) * 50.0);
    }
    const tmk_basis m = tmk_basis_bezier();
    const tmk_knots_f32 knots{{k[0].data(), k[1].data(), k[2].data(), k[3].data()}};
    if (tmk_eval_f32(&m, t.data(), knots, out.data(), n) != TMK_OK) {
        std::printf("tmk_eval_f32: %s\n", tmk_status_string(TMK_ERR_NULL));
        return 1;
    }
    // A refused call: the output partially over t.
    const tmk_status refused = tmk_eval_f32(&m, t.data(), knots, t.data() + 1, n - 1);
    int bad = refused == TMK_ERR_OVERLAP ? 0 : 1;
    for (std::size_t i = 0; i < n; ++i) {
        const long double e = de_casteljau({k[0][i], k[1][i], k[2][i], k[3][i]}, t[i]);
        long double sk = 0;
        for (std::size_t j = 0; j < 4; ++j) sk += std::fabs(static_cast<long double>(k[j][i]));
        // 2^-20 * sum|k| * sum|M| with sum|M| <= 8 for Bezier on [0,1].
        if (std::fabs(out[i] - e) > 0x1p-17L * sk) {
            if (bad++ < 5) std::printf("sample %zu: %.9g, expected %.9Lg\n", i, out[i], e);
        }
    }
    const std::string want = std::to_string(TMK_VERSION_MAJOR) + "." + std::to_string(TMK_VERSION_MINOR) +
                             "." + std::to_string(TMK_VERSION_PATCH);
    if (want != tmk_version()) ++bad;
    std::printf("C++17 consumer: tmk %s on %s, %zu samples %s\n", tmk_version(),
                tmk_isa_name(tmk_isa_active()), n, bad ? "WRONG" : "match de Casteljau");
    return bad ? 1 : 0;
}
