// peers.hpp -- the loops tmk is compared with, each built in its own library with its own flags.
#ifndef TMK_BENCH_PEERS_HPP
#define TMK_BENCH_PEERS_HPP
#include <cstddef>

// mf: the basis rounded to float, row-major, as the library's kernels take it.
#define TMK_PEER_SIG(name)                                                                   \
    void name(const float *mf, const float *t, const float *k0, const float *k1, const float *k2, \
              const float *k3, float *out, size_t n)

TMK_PEER_SIG(tmk_peer_naive_native);   // peer_naive.cpp, -O3 -march=native
TMK_PEER_SIG(tmk_peer_naive_baseline); // peer_naive.cpp, -O3 for the baseline of the architecture
TMK_PEER_SIG(tmk_peer_glm);            // peer_glm.cpp: glm::catmullRom (Catmull-Rom only, mf unused)

#endif
