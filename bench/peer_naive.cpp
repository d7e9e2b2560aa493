// peer_naive.cpp -- the literal t*M*k formula as a plain loop: what the compiler alone makes of it.
// Built twice (see meson.build), with TMK_PEER_NAIVE naming the function each build defines.
#include "peers.hpp"

#ifndef TMK_PEER_NAIVE
#error "meson.build defines TMK_PEER_NAIVE as the function to build"
#endif

// The same expression as src/reference.c, but free to vectorize; no restrict, as a user would
// write it, so the compiler guards its vector loop with overlap checks.
TMK_PEER_SIG(TMK_PEER_NAIVE)
{
    for (size_t i = 0; i < n; i++) {
        const float p[4] = {t[i] * t[i] * t[i], t[i] * t[i], t[i], 1.0f};
        const float k[4] = {k0[i], k1[i], k2[i], k3[i]};
        float w[4];
        for (int j = 0; j < 4; j++)
            w[j] = p[0] * mf[j] + p[1] * mf[4 + j] + p[2] * mf[8 + j] + p[3] * mf[12 + j];
        out[i] = w[0] * k[0] + w[1] * k[1] + w[2] * k[2] + w[3] * k[3];
    }
}
