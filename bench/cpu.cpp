// cpu.cpp -- the CPU's identification: cpuid leaves 0, 1 and 0x80000002-4 on x86, MIDR_EL1 (sysfs or /proc/cpuinfo) on Arm.
#include "cpu.hpp"
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace tb {
namespace {

// /proc/cpuinfo's value of the first line starting with key, or "".
std::string cpuinfo(const char *key)
{
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind(key, 0) == 0) {
            const size_t c = line.find(':');
            if (c != std::string::npos) return line.substr(c + 1 + (c + 1 < line.size() && line[c + 1] == ' '));
        }
    return "";
}

std::string trim(std::string s)
{
    while (!s.empty() && (s.back() == ' ' || s.back() == '\n' || s.back() == '\0')) s.pop_back();
    size_t b = 0;
    while (b < s.size() && s[b] == ' ') b++;
    return s.substr(b);
}

// The microarchitectures the project has run on or models (README, scripts/mca.sh), by family
// and model; the rest stay unnamed rather than guessed.
std::string x86_uarch(const std::string &vendor, int family, int model)
{
    if (vendor == "AuthenticAMD") {
        if (family == 0x17) return model >= 0x30 ? "Zen 2" : "Zen / Zen+";
        if (family == 0x19) {
            if ((model >= 0x10 && model <= 0x1f) || (model >= 0x60 && model <= 0x7f) || (model >= 0xa0 && model <= 0xaf))
                return "Zen 4";
            return "Zen 3";
        }
        if (family == 0x1a) return "Zen 5";
        return "";
    }
    if (vendor == "GenuineIntel" && family == 6) {
        switch (model) {
        case 0x55: return "Skylake-SP / Cascade Lake";
        case 0x6a:
        case 0x6c: return "Ice Lake-SP";
        case 0x8f: return "Sapphire Rapids";
        case 0xcf: return "Emerald Rapids";
        case 0xad:
        case 0xae: return "Granite Rapids";
        case 0x4f:
        case 0x56: return "Broadwell";
        case 0x3f: return "Haswell";
        case 0x8c:
        case 0x8d: return "Tiger Lake";
        case 0x97:
        case 0x9a:
        case 0xb7:
        case 0xba:
        case 0xbf: return "Alder / Raptor Lake";
        default: return "";
        }
    }
    return "";
}

#if !(defined(__x86_64__) || defined(__i386__))
std::string arm_implementer(int imp)
{
    switch (imp) {
    case 0x41: return "Arm";
    case 0x42: return "Broadcom";
    case 0x46: return "Fujitsu";
    case 0x48: return "HiSilicon";
    case 0x4e: return "NVIDIA";
    case 0x51: return "Qualcomm";
    case 0x61: return "Apple";
    case 0xc0: return "Ampere";
    default: return "implementer " + std::to_string(imp);
    }
}

std::string arm_part(int imp, int part)
{
    if (imp != 0x41) return "";
    switch (part) {
    case 0xd03: return "Cortex-A53";
    case 0xd07: return "Cortex-A57";
    case 0xd08: return "Cortex-A72";
    case 0xd0b: return "Cortex-A76";
    case 0xd0c: return "Neoverse N1";
    case 0xd40: return "Neoverse V1";
    case 0xd49: return "Neoverse N2";
    case 0xd4f: return "Neoverse V2";
    case 0xd8e: return "Neoverse N3";
    case 0xd84: return "Neoverse V3";
    default: return "";
    }
}

#endif

CpuId identify()
{
    CpuId c;
#if defined(__x86_64__) || defined(__i386__)
    unsigned a = 0, b = 0, cx = 0, d = 0;
    if (__get_cpuid(0, &a, &b, &cx, &d)) {
        char v[13];
        std::memcpy(v, &b, 4), std::memcpy(v + 4, &d, 4), std::memcpy(v + 8, &cx, 4);
        v[12] = 0;
        c.vendor = v;
    }
    if (__get_cpuid(1, &a, &b, &cx, &d)) {
        const int base = (int)(a >> 8 & 0xf), ext = (int)(a >> 20 & 0xff);
        const int model = (int)(a >> 4 & 0xf), extm = (int)(a >> 16 & 0xf);
        c.family = base == 0xf ? base + ext : base;
        c.model = base == 0x6 || base == 0xf ? (extm << 4) + model : model;
        c.stepping = (int)(a & 0xf);
    }
    unsigned top = 0;
    if (__get_cpuid(0x80000000, &top, &b, &cx, &d) && top >= 0x80000004) {
        char brand[49] = {0};
        for (unsigned l = 0; l < 3; l++) {
            unsigned r[4];
            __get_cpuid(0x80000002 + l, &r[0], &r[1], &r[2], &r[3]);
            std::memcpy(brand + 16 * l, r, 16);
        }
        c.name = trim(brand);
    }
    c.uarch = x86_uarch(c.vendor, c.family, c.model);
#else
    // MIDR_EL1: implementer [31:24], variant [23:20], architecture [19:16], part [15:4], revision [3:0].
    long long midr = -1;
    std::ifstream f("/sys/devices/system/cpu/cpu0/regs/identification/midr_el1");
    std::string s;
    if (f >> s) midr = std::strtoll(s.c_str(), nullptr, 0);
    int imp, part, rev, arch;
    if (midr >= 0) {
        imp = (int)(midr >> 24 & 0xff), part = (int)(midr >> 4 & 0xfff), rev = (int)(midr & 0xf);
        arch = (int)(midr >> 16 & 0xf);
    } else {
        auto num = [](const std::string &x) { return x.empty() ? -1 : (int)std::strtol(x.c_str(), nullptr, 0); };
        imp = num(cpuinfo("CPU implementer")), part = num(cpuinfo("CPU part")), rev = num(cpuinfo("CPU revision"));
        arch = num(cpuinfo("CPU architecture"));
    }
    if (imp >= 0) {
        c.vendor = arm_implementer(imp);
        c.family = arch, c.model = part, c.stepping = rev;
        c.uarch = arm_part(imp, part);
    }
    c.name = c.uarch;
#endif
    if (c.name.empty()) c.name = trim(cpuinfo("model name"));
    if (c.name.empty()) c.name = trim(cpuinfo("Hardware"));
    if (c.name.empty()) c.name = "unknown CPU";
    if (c.vendor.empty()) c.vendor = "unknown vendor";
    return c;
}

std::string short_vendor(const std::string &v)
{
    if (v == "AuthenticAMD") return "AMD";
    if (v == "GenuineIntel") return "Intel";
    if (v == "HygonGenuine") return "Hygon";
    return v;
}

} // namespace

std::string CpuId::tag() const
{
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s family %d model %d%s%s%s", short_vendor(vendor).c_str(), family, model,
                  uarch.empty() ? "" : " (", uarch.c_str(), uarch.empty() ? "" : ")");
    return buf;
}

std::string CpuId::line() const
{
    char buf[320];
    std::snprintf(buf, sizeof buf, "%s [%s family %d (0x%x) model %d (0x%x) stepping %d%s%s]", name.c_str(), vendor.c_str(),
                  family, (unsigned)family, model, (unsigned)model, stepping, uarch.empty() ? "" : ", ", uarch.c_str());
    return buf;
}

const CpuId &cpu_id()
{
    static const CpuId c = identify();
    return c;
}

std::string cpu_model() { return cpu_id().name; }

} // namespace tb
