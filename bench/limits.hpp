// limits.hpp -- the machine's limits measured in the same run: register-only FMA peaks, streaming.
#ifndef TMK_BENCH_LIMITS_HPP
#define TMK_BENCH_LIMITS_HPP
#include <cstddef>
#include <vector>
#include "tmk.h"

namespace tb {

// A loop of independent fused multiply-adds on registers only, enough chains to cover the FMA
// latency on every pipe. run(iters) does iters * chains vector FMAs and returns a value to keep.
struct FmaPeak {
    const char *name; // "fma256": the row's name and what the summary calls it
    int bits, lanes, chains;
    tmk_isa isa; // the tmk ISA of that vector width, whose rows this peak bounds
    float (*run)(long iters);
    double lane_fmas(long iters) const { return (double)iters * chains * lanes; }
};

// The peaks this CPU can run (tmk_isa_available of their ISA), narrowest first.
std::vector<FmaPeak> available_fma_peaks();

// Moves the bytes of a batched call with nch channels (nch = 1: the five input arrays and one
// output of a direct call) at the speed of the memory system: out[c][i] = t[i] + k0 + k1 + k2 + k3
// of channel c, a block of samples at a time like the batched kernel, with the widest vectors
// the CPU has. nontemporal: stream the outputs past the caches (outputs 64-byte aligned).
void stream_channels(const float *t, const tmk_knots_f32 *ch, float *const *out, size_t nch,
                     size_t n, bool nontemporal);
// Moves the bytes of a curve call at the speed of the memory system: reads nin arrays (u, the
// coefficients) and writes nout arrays (one per derivative order), all in one pass, a chunk of
// each in proportion to its length at a time (about 16 KiB of output a chunk), as the curve
// kernel sweeps them; each chunk stores what the previous chunk's loads summed, so the stores
// never wait for their loads. Returns that sum (to keep). nontemporal: stream the outputs past
// the caches (any alignment: the aligned middle of each chunk streams).
float stream_arrays(const float *const *in, const size_t *in_len, size_t nin, float *const *out,
                    const size_t *out_len, size_t nout, bool nontemporal);
bool stream_nontemporal_supported();
const char *stream_isa_name(); // the vector width stream_channels uses here

} // namespace tb
#endif
