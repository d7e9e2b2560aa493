"""insn_count.py -- prints the README table "Instructions per sample in the inner loops" from the built kernel objects.

Run through scripts/insn-count.sh, which installs what is needed and builds the objects; by hand:
  /usr/bin/python3 scripts/insn_count.py BUILD_X86 BUILD_AARCH64
Prints, on stdout, the markdown table in the README's shape followed by the loops it counted
(address ranges, and an objdump command to look at each); tmk_loops.py says how a loop is found.
Environment: TMK_INSN_VERBOSE=1 lists every loop of every function counted on stderr;
TMK_INSN_T0 / TMK_INSN_T_BUILT (epoch seconds) are when the entry script started and finished
building, for the time line at the end.
"""

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tmk_loops as tl  # noqa: E402

# The columns: (title, loop name from tmk_loops.LOOPS, part: loop or the batched outer part).
COLS = [
    ("direct (general)", "direct_general", "loop"),
    ("batched, per channel-sample", "batched_general", "loop"),
    ("batched, weights per sample", "batched_general", "outer"),
    ("table", "table", "loop"),
    ("direct, cardinal", "direct_cardinal", "loop"),
    ("direct, bezier", "direct_bezier", "loop"),
]


def cell(part, spp):
    s = f"{part.n / spp:.2f}"
    return s + (f" ({part.stack})" if part.stack > 0 else "")


def first_line(cmd):
    return tl.run(cmd).splitlines()[0]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    t0 = int(os.environ.get("TMK_INSN_T0", time.time()))
    t_built = int(os.environ.get("TMK_INSN_T_BUILT", time.time()))
    verbose = os.environ.get("TMK_INSN_VERBOSE", "0") not in ("", "0")
    builds = {"x86": sys.argv[1], "a64": sys.argv[2]}
    cells, notes, details = {}, [], []
    direct_mult = lut_mult = None
    for name in ("sse2", "avx2", "avx512", "neon"):
        try:
            isa = tl.load_isa(name, builds[tl.ISAS[name][0]])
        except tl.LoopError as e:
            sys.exit(f"insn-count: {e}")
        lanes = tl.const(isa, "VF_LANES")
        unroll = tl.const(isa, "VF_BATCH_UNROLL")
        direct_mult, lut_mult = tl.const(isa, "TMK_UNROLL_DIRECT"), tl.const(isa, "TMK_UNROLL_LUT")
        details.append(f"- {name}: {isa.obj} (f32, L = {lanes} lanes, U = {unroll})")
        found = {f.name: f for f in tl.isa_loops(isa, "f32", verbose, {c[1] for c in COLS})}
        done = set()
        for c, (title, lname, which) in enumerate(COLS):
            if lname in done:
                continue
            done.add(lname)
            f = found[lname]
            wc = next((w for w, col in enumerate(COLS) if col[1] == lname and col[2] == "outer"), None)
            if f.reason is not None:
                cells[name, c] = "?"
                if wc is not None:
                    cells[name, wc] = "?"
                notes.append(f"{name}, {title}{' and ' + COLS[wc][0] if wc is not None else ''}: ? because {f.reason}")
                if f.part is not None:
                    details.append(f"  - {title}: rejected {f.symbol}: loop {f.part.segs}")
                continue
            p = f.part
            cells[name, c] = cell(p, f.spp)
            details.append(f"  - {title}: {f.symbol}+0x{p.func_off:x}, loop {p.segs}: {p.n} instructions / "
                           f"{f.spp} samples; {p.arith} FP arithmetic, {p.vstores} vector stores, {p.stack} "
                           f"stack operands ({p.vstack} with a vector register) [0x{p.start:x} 0x{p.stop:x}]")
            if wc is not None:
                o = f.outer
                cells[name, wc] = cell(o, f.spp)
                details.append(f"  - {COLS[wc][0]}: outer loop {o.whole} without the channel loop, i.e. {o.segs}: "
                               f"{o.n} instructions / {f.spp} samples; {o.arith} FP arithmetic, {o.stack} stack "
                               f"operands ({o.vstack} with a vector register) [0x{o.start:x} 0x{o.stop:x}]")
    objdump = first_line(["objdump", "--version"]).replace("GNU ", "", 1)
    print(f"Static instructions of the innermost steady-state loop (`objdump -d`, {objdump}, of the")
    print(f"-Dbuildtype=release objects: {first_line(['gcc', '--version'])}; neon: "
          f"{first_line(['aarch64-linux-gnu-gcc', '--version'])}), divided by the")
    print(f"samples per pass (direct {direct_mult}L, table {lut_mult}L, batched UL; L lanes, U = VF_BATCH_UNROLL). Brackets: how many")
    print("instructions of that loop have a stack operand ((%rsp), or (%rbp) where the function keeps a frame")
    print("pointer; [sp or [x29 on AArch64), i.e. spills and reloads of basis entries, weights or pointers;")
    print("left out when none. Batched: per channel-sample = the inner channel loop / (UL); weights per sample =")
    print("the outer loop without the channel loop / (UL). Computed by scripts/insn_count.py (scripts/insn-count.sh).")
    print()
    print("| ISA |" + "".join(f" {t} |" for t, _, _ in COLS))
    print("|---|" + "---|" * len(COLS))
    for name in ("sse2", "avx2", "avx512", "neon"):
        print(f"| {name} |" + "".join(f" {cells[name, c]} |" for c in range(len(COLS))))
    print()
    if notes:
        print("Cells marked ?:")
        for n in notes:
            print(f"- {n}")
        print()
    print("Loops counted (offsets in each object's .text; [START STOP] shows one with")
    print("`objdump -d --no-show-raw-insn --start-address=START --stop-address=STOP OBJECT`, aarch64-linux-gnu-objdump for neon):")
    print()
    for d in details:
        print(d)
    t_end = int(time.time())
    print()
    print(f"time: {t_end - t0} s in all, {t_end - t_built} s counting")


if __name__ == "__main__":
    main()
