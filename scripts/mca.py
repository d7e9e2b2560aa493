"""mca.py -- modeled cycles per sample of every kernel loop on x86 and Arm CPU models (llvm-mca 19: a static model, not a measurement).

Run through scripts/mca.sh, which installs what is needed (llvm-19 among it) and builds the objects:
  bash scripts/mca.sh            the report: a summary (f32, each CPU at its widest ISA), then
                                 every loop, precision, ISA and CPU model with its bottleneck
  bash scripts/mca.sh --check    the summary, then every loop against scripts/mca-baseline.txt:
                                 exits 1 when one models more than 10 % slower than the table
                                 (or is missing), names those more than 10 % faster (the test
                                 command's stage 35-mca)
  bash scripts/mca.sh --update   the summary, and rewrites scripts/mca-baseline.txt from this
                                 build (after a kernel change the model should hold from now on)
  bash scripts/mca.sh --readme   only the summary, as the README shows it
By hand: /usr/bin/python3 scripts/mca.py [--check|--update|--readme] BUILD_X86 BUILD_AARCH64.

The loops are the ones tmk_loops.LOOPS lists (found as insn_count.py finds them); each is given to
llvm-mca as one code region, repeated ITERATIONS times; cycles per sample = total cycles /
(iterations x samples a pass). A batched kernel gives two rows: its channel loop (per
channel-sample) and the rest of its outer loop (`.weights`, per sample: the shared work a pass).
The bottleneck column is the busiest resource of llvm-mca's resource pressure view (units within 2 %
of the busiest, cycles an iteration on them), marked `dep` when -bottleneck-analysis finds
register or memory dependencies slowed more cycles than resource pressure did.
"""

import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tmk_loops as tl  # noqa: E402

MCA = "llvm-mca-19"          # pinned: the baseline holds only for this major version
ITERATIONS = 200             # the pipeline's fill adds ~20 cycles in all, < 2 % of the smallest loop's
JOBS = int(os.environ.get("TMK_MCA_JOBS", "2"))
THRESHOLD = 0.10             # a modeled loop this much slower than the baseline fails the check
BASELINE = os.path.join(tl.ROOT, "scripts", "mca-baseline.txt")


@dataclass(frozen=True)
class Cpu:
    name: str                # llvm-mca -mcpu
    triple: str
    isas: tuple              # the ISAs of tmk it runs
    prefix: str              # the model's resource-name prefix, dropped in the report
    note: str = ""


CPUS = [
    Cpu("skylake-avx512", "x86_64-linux-gnu", ("sse2", "avx2", "avx512"), "SKX"),
    Cpu("icelake-server", "x86_64-linux-gnu", ("sse2", "avx2", "avx512"), "ICX",
        "LLVM 19's model issues 512-bit FP arithmetic on port 0 alone (one 512-bit FMA unit, as on "
        "Ice Lake client cores, where skylake-avx512's has ports 0 and 5), so FMA-bound avx512 loops "
        "model slower on it than on skylake-avx512"),
    Cpu("znver3", "x86_64-linux-gnu", ("sse2", "avx2"), "Zn3"),
    Cpu("znver4", "x86_64-linux-gnu", ("sse2", "avx2", "avx512"), "Zn4"),
    Cpu("neoverse-n1", "aarch64-linux-gnu", ("neon",), "N1Unit"),
    Cpu("neoverse-v1", "aarch64-linux-gnu", ("neon",), "V1Unit"),
    Cpu("cortex-a72", "aarch64-linux-gnu", ("neon",), "A57Unit", "LLVM schedules it with its Cortex-A57 model"),
]
ISA_ORDER = ("sse2", "avx2", "avx512", "neon")
SFXS = ("f32", "f64")


@dataclass
class Row:
    name: str                # loop name (batched: name and name.weights)
    sfx: str
    isa: str
    spp: int                 # samples a pass (channel-samples for a batched channel loop)
    part: object             # tmk_loops.Part or None
    reason: object           # why the loop is missing, or None

    @property
    def key(self):
        return f"{self.name}.{self.sfx}"


@dataclass
class Model:
    cycles: float            # per sample
    per_iter: float          # cycles per pass
    uops: float              # per pass
    rthroughput: float       # llvm-mca's Block RThroughput (its static bound per pass)
    busiest: str
    busiest_cycles: float
    dep: bool


def rows_of(isa):
    rows = []
    for sfx in SFXS:
        for f in tl.isa_loops(isa, sfx):
            rows.append(Row(f.name, sfx, isa.name, f.spp, f.part if f.reason is None else None, f.reason))
            if f.shape == tl.NEST:
                rows.append(Row(f.name + ".weights", sfx, isa.name, f.spp,
                                f.outer if f.reason is None else None, f.reason))
    return rows


# ---- llvm-mca ----------------------------------------------------------------------------------

_TARGET = re.compile(r"(\s)[0-9a-f]+ <[^>]*>$")


def region_text(row, n, arch):
    """One code region: the loop's instructions in the order they run, branches to a local label."""
    c = "#"  # llvm-mca finds its markers in "#" comments on AArch64 too (not in "//" ones)
    label = f".Ltmk{n}"
    lines = [f"{c} LLVM-MCA-BEGIN {row.key}", f"{label}:"]
    for ins in row.part.insns:
        lines.append("\t" + (_TARGET.sub(r"\1" + label, ins.text) if ins.tgt >= 0 else ins.text))
    lines.append(f"{c} LLVM-MCA-END")
    return "\n".join(lines) + "\n"


def run_mca(cpu, text):
    p = subprocess.run([MCA, f"-mtriple={cpu.triple}", f"-mcpu={cpu.name}", f"-iterations={ITERATIONS}",
                        "-bottleneck-analysis", "-instruction-info=false", "-"],
                       input=text, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def _num(pat, text):
    m = re.search(pat, text, re.M)
    if not m:
        raise ValueError(f"llvm-mca output without {pat!r}")
    return float(m.group(1))


def short(idx, name, prefix):
    """SKXPort0 -> Port0; the second unit of N1UnitD ([1.1]) -> D.1."""
    name = name[len(prefix):] if name.startswith(prefix) else name
    return name + ("." + idx.split(".")[1] if "." in idx else "")


def parse_region(text, prefix, spp):
    iters = _num(r"^Iterations:\s+(\d+)", text)
    cycles = _num(r"^Total Cycles:\s+(\d+)", text)
    uops = _num(r"^Total uOps:\s+(\d+)", text)
    rtp = _num(r"^Block RThroughput:\s+([\d.]+)", text)
    res_p = re.search(r"^\s+Resource Pressure\s+\[\s*([\d.]+)%", text, re.M)
    dep_p = re.search(r"^\s+Data Dependencies:\s+\[\s*([\d.]+)%", text, re.M)
    dep = bool(res_p and dep_p and float(dep_p.group(1)) > float(res_p.group(1)))
    names = re.findall(r"^\[([\d.]+)\]\s+- (\S+)", text.split("Resource pressure per iteration:")[0]
                       .split("\nResources:\n")[-1], re.M)
    m = re.search(r"Resource pressure per iteration:\n(.*)\n(.*)\n", text)
    if not m:
        raise ValueError("llvm-mca output without a resource pressure view")
    cols = m.group(1).split()
    vals = [0.0 if v == "-" else float(v) for v in m.group(2).split()]
    label = {i: n for i, n in names}
    units = [(short(c.strip("[]"), label[c.strip("[]")], prefix), v) for c, v in zip(cols, vals)]
    top = max(v for _, v in units)
    busy = [u for u, v in units if v >= 0.98 * top]
    return Model(cycles / iters / spp, cycles / iters, uops / iters, rtp, join_units(busy), top, dep)


def join_units(units):
    """Port0, Port5 -> Port0+5; FP0, FP1 -> FP0+1."""
    out, stem = [], None
    for u in units:
        m = re.fullmatch(r"(.*?)(\d+)", u)
        if m and m.group(1) == stem:
            out[-1] += "+" + m.group(2)
        else:
            out.append(u)
            stem = m.group(1) if m else None
    return ",".join(out)


def model(cpu, arch, rows):
    """{row key: Model or error string} for the rows of one ISA on one CPU model."""
    todo = [r for r in rows if r.part is not None]
    text = "".join(region_text(r, n, arch) for n, r in enumerate(todo))
    rc, out, err = run_mca(cpu, text)
    if rc != 0:
        # One region the model cannot take (an instruction it has no scheduling data for) would
        # sink the others: take them one by one.
        res = {}
        for n, r in enumerate(todo):
            rc1, out1, err1 = run_mca(cpu, region_text(r, n, arch))
            res[r.key] = parse_region(out1, cpu.prefix, r.spp) if rc1 == 0 else \
                (err1.strip().splitlines() or ["llvm-mca failed"])[0]
        return res
    parts = re.split(r"^\[\d+\] Code Region - (\S+)\n", out, flags=re.M)
    by_key = dict(zip(parts[1::2], parts[2::2]))
    spp = {r.key: r.spp for r in todo}
    return {k: parse_region(v, cpu.prefix, spp[k]) for k, v in by_key.items()}


def version():
    out = subprocess.run([MCA, "--version"], capture_output=True, text=True, check=True).stdout
    m = re.search(r"LLVM version (\S+)", out)
    return (m.group(0) if m else out.split("\n")[1].strip()), (m.group(1) if m else "?")


# ---- report ------------------------------------------------------------------------------------

def fmt(m):
    if m is None:
        return "?"
    if isinstance(m, str):
        return "error"
    return f"{m.cycles:.3f}"


def fmt_full(m):
    if not isinstance(m, Model):
        return fmt(m)
    return f"{m.cycles:.3f} {'dep ' if m.dep else ''}{m.busiest} {m.busiest_cycles:.1f}"


def summary(results, rows):
    """f32, each CPU at its widest ISA, cycles a sample and the busiest resource: the README's table."""
    cols = [(c, c.isas[-1]) for c in CPUS]
    lines = ["| loop (f32) | " + " | ".join(f"{c.name} {i}" for c, i in cols) + " |",
             "|---|" + "---|" * len(cols)]
    for name in dict.fromkeys(r.name for i in ISA_ORDER for r in rows[i] if r.sfx == "f32"):
        cells = []
        for c, i in cols:
            m = results[c.name, i].get(f"{name}.f32")
            cells.append(f"{m.cycles:.3f} {m.busiest}" if isinstance(m, Model) else fmt(m))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def report(results, rows, ver, full):
    gcc = tl.run(["gcc", "--version"]).splitlines()[0]
    agcc = tl.run(["aarch64-linux-gnu-gcc", "--version"]).splitlines()[0]
    head = [f"Modeled cycles per sample: a static model ({MCA}, {ver}), not a measurement. Each kernel's",
            "steady-state loop (scripts/tmk_loops.py, the loops insn_count.py counts) in the -Dbuildtype=release",
            f"objects ({gcc}; neon: {agcc}), {ITERATIONS} iterations per",
            "loop; cycles per sample = total cycles / (iterations x samples a pass). The model takes every load",
            "as an L1 hit and knows nothing of caches, frequency licences, 4 KiB aliasing or move elimination.",
            "batched_general: the channel loop, per channel-sample; .weights: the rest of the outer loop, per sample.",
            "Computed by scripts/mca.py (bash scripts/mca.sh)."]
    print("\n".join(head))
    print()
    print("\n".join(summary(results, rows)))
    if not full:
        return
    for c in CPUS:
        if c.note:
            print(f"\n{c.name}: {c.note}.")
    print("\nEvery loop: cycles per sample, then the busiest resource of the model (cycles a pass on it;")
    print("dep: dependencies cost more cycles than resource pressure in -bottleneck-analysis).")
    for sfx in SFXS:
        for isa in ISA_ORDER:
            cpus = [c for c in CPUS if isa in c.isas]
            print(f"\n{isa}, {sfx}:\n")
            print("| loop | samples a pass | instructions (copies) a pass | " + " | ".join(c.name for c in cpus) + " |")
            print("|---|---|---|" + "---|" * len(cpus))
            for r in rows[isa]:
                if r.sfx != sfx:
                    continue
                what = f"{r.part.n} ({r.part.copies})" if r.part else f"? ({r.reason})"
                cells = [fmt_full(results[c.name, isa].get(r.key)) for c in cpus]
                print(f"| {r.name} | {r.spp} | {what} | " + " | ".join(cells) + " |")
    errs = [(c, i, k, m) for (c, i), res in results.items() for k, m in res.items() if isinstance(m, str)]
    for c, i, k, m in errs:
        print(f"error: {c} {i} {k}: {m}")


# ---- baseline ----------------------------------------------------------------------------------

def flat(results):
    """{(cpu, isa, loop, sfx): cycles per sample}."""
    out = {}
    for (c, i), res in results.items():
        for k, m in res.items():
            name, sfx = k.rsplit(".", 1)
            out[c, i, name, sfx] = m.cycles if isinstance(m, Model) else None
    return out


def write_baseline(path, values, major):
    """VALUES in report order: CPU, ISA, then the rows of the ISA."""
    with open(path, "w") as f:
        f.write("# mca-baseline.txt -- the modeled cycles per sample that scripts/test.d/35-mca.sh holds every kernel loop to (fails above +10 %).\n")
        f.write(f"# llvm-mca {major} (scripts/mca.py); regenerate after a kernel change with: bash scripts/mca.sh --update\n")
        f.write("# cpu isa loop precision cycles-per-sample\n")
        for k in values:
            if values[k] is not None:
                f.write(f"{k[0]} {k[1]} {k[2]} {k[3]} {values[k]:.4f}\n")


def read_baseline(path):
    base, major = {}, None
    with open(path) as f:
        for line in f:
            m = re.match(r"# llvm-mca (\S+)", line)
            if m:
                major = m.group(1)
            if line.startswith("#") or not line.strip():
                continue
            c, i, name, sfx, v = line.split()
            base[c, i, name, sfx] = float(v)
    return base, major


def check(path, values, major):
    base, bmajor = read_baseline(path)
    print(f"\nCheck against {os.path.relpath(path, tl.ROOT)} (llvm-mca {bmajor}; fails above +{THRESHOLD:.0%}):")
    if bmajor != major:
        print(f"FAIL  the baseline is from llvm-mca {bmajor}, this is {major}: the models differ, run --update")
        return False
    worse, better, missing = [], [], []
    for k, b in base.items():
        v = values.get(k)
        if v is None:
            missing.append(k)
        elif v > b * (1 + THRESHOLD):
            worse.append((k, b, v))
        elif v < b * (1 - THRESHOLD):
            better.append((k, b, v))
    new = [k for k, v in values.items() if v is not None and k not in base]
    for k, b, v in worse:
        print(f"REGRESSION  {' '.join(k)}: {b:.3f} -> {v:.3f} cycles a sample ({v / b - 1:+.0%})")
    for k in missing:
        print(f"MISSING     {' '.join(k)}: in the baseline, not found or not modeled now")
    for k, b, v in better:
        print(f"improved    {' '.join(k)}: {b:.3f} -> {v:.3f} cycles a sample ({v / b - 1:+.0%}); "
              f"bash scripts/mca.sh --update keeps it")
    for k in new:
        print(f"new         {' '.join(k)}: {values[k]:.3f} cycles a sample, not in the baseline "
              f"(bash scripts/mca.sh --update adds it)")
    print(f"mca: {len(base)} loops checked: {len(worse)} slower by more than {THRESHOLD:.0%}, "
          f"{len(missing)} missing, {len(better)} faster by more than {THRESHOLD:.0%}, {len(new)} new")
    return not worse and not missing


def main():
    args = sys.argv[1:]
    mode = args.pop(0) if args and args[0].startswith("--") else None
    if mode not in (None, "--check", "--update", "--readme") or len(args) != 2:
        sys.exit(__doc__)
    builds = {tl.X86: args[0], tl.A64: args[1]}
    ver, major = version()
    major = major.split(".")[0]
    isas, rows = {}, {}
    for name in ISA_ORDER:
        isas[name] = tl.load_isa(name, builds[tl.ISAS[name][0]])
        rows[name] = rows_of(isas[name])
    pairs = [(c, i) for c in CPUS for i in c.isas]
    with ThreadPoolExecutor(max_workers=max(1, JOBS)) as ex:
        res = list(ex.map(lambda p: model(p[0], isas[p[1]].arch, rows[p[1]]), pairs))
    results = {}
    for (c, i), r in zip(pairs, res):
        results[c.name, i] = {row.key: r.get(row.key) for row in rows[i]}
    report(results, rows, ver, mode is None)
    values = flat(results)
    if mode == "--update":
        write_baseline(BASELINE, values, major)
        print(f"\nwrote {os.path.relpath(BASELINE, tl.ROOT)}: {sum(v is not None for v in values.values())} loops")
    elif mode == "--check":
        sys.exit(0 if check(BASELINE, values, major) else 1)


if __name__ == "__main__":
    main()
