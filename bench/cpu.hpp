// cpu.hpp -- which CPU the run measured: vendor, family, model and name (cpuid on x86, MIDR on Arm), and a short tag for the target lines.
#ifndef TMK_BENCH_CPU_HPP
#define TMK_BENCH_CPU_HPP
#include <string>

namespace tb {

struct CpuId {
    std::string vendor;  // cpuid's vendor string ("AuthenticAMD", "GenuineIntel"), or the Arm implementer
    std::string name;    // the brand string or /proc/cpuinfo's model name; the part's name on Arm
    std::string uarch;   // the microarchitecture where the (family, model) is one this file knows, else ""
    int family = -1, model = -1, stepping = -1; // x86: display family and model; Arm: architecture, part, revision
    // Whether FP adds issue to pipes of their own, apart from the multiply/FMA pipes (AMD's Zen
    // cores: FP2/FP3), or share the FMA ports (Intel's cores, and the Arm cores' uniform vector
    // pipes): issue 14 states the basis-aware kinds' targets differently for the two.
    bool separate_add_pipes() const { return vendor == "AuthenticAMD" || vendor == "HygonGenuine"; }
    // "AMD family 25 model 1 (Zen 3)": what every target line was measured on.
    std::string tag() const;
    // The whole identification on one line, for the summary's header.
    std::string line() const;
};

// This machine's, read once.
const CpuId &cpu_id();
// The name alone (the JSON's "cpu" and the plot's title).
std::string cpu_model();

} // namespace tb
#endif
