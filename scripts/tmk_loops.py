"""tmk_loops.py -- finds the steady-state loop of each kernel in tmk's built kernel objects.

Shared by insn_count.py (instructions per sample) and mca.py (llvm-mca's model of the same loops).
Standard library only; run with Debian's /usr/bin/python3.

What is read from where:
- the objects and the flags they were built with: each build's compile_commands.json;
- lanes and unroll factors (TMK_UNROLL_DIRECT, TMK_UNROLL_LUT, VF_/VD_BATCH_UNROLL, VF_/VD_LANES)
  and the kernel kinds (TMK_KIND_LIST): the kernel source run through the compiler's preprocessor
  with those flags, so no regex reads C;
- the loops: `objdump -d` of the object. The function's instructions become a control-flow graph,
  dominators give the back edges and their natural loops, and each kernel's loop shape (LOOPS
  below) says which loop is the steady state. The choice is then checked against the source: the
  loop must store exactly the number of full vectors a pass that the named constant says.

To model a new kernel, add an entry to LOOPS (a name, the symbol pattern, the loop shape and the
constant that gives its vectors a pass); insn_count.py and mca.py pick it up.
"""

import ast
import json
import os
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass, field

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# ---- loop shapes --------------------------------------------------------------------------------
# FLAT: the innermost loop with a single path (no branch inside but its exit and back edge), no
#   call and no indirect jump, with the most floating-point arithmetic (direct, table, sampling).
# NEST: the single-path outer loop with exactly one inner loop, that inner loop single-path and
#   with the most arithmetic; the outer loop may test whether to skip the inner one (batched: the
#   weights of a pass, then the channel loop). Reported twice: the inner loop, and the outer loop
#   without it.
# PATH: the loop without call or indirect jump with the most arithmetic outside its inner loops,
#   whose body may branch (a loop that handles its partial vector inside it, e.g. the spline
#   loops, whose tails may even loop over lanes); counted along its shortest path from the header
#   back to it that stays out of inner loops and stores the expected full vectors (the
#   full-vector path: a partial vector costs extra instructions).
FLAT, NEST, PATH = "flat", "nest", "path"


@dataclass(frozen=True)
class Entry:
    """One family of loops. name and symbol may use {k} (a kernel kind), {sfx} (f32, f64), {isa};
    vectors is a number or a preprocessor macro, {V} standing for VF (f32) or VD (f64): the full
    vectors one pass of the loop stores, so samples per pass = vectors * lanes / outputs, outputs
    being the vectors one vector of samples stores (a curve's orders). kinds: None for a loop
    without kinds, "all" for every kind of TMK_KIND_LIST, or a tuple of kinds."""
    name: str
    symbol: str
    shape: str
    vectors: str
    kinds: object = None
    outputs: int = 1


# Every loop the reports look at, in report order.
LOOPS = [
    Entry("direct_{k}", "tmk_direct_{k}_{sfx}_{isa}", FLAT, "TMK_UNROLL_DIRECT", "all"),
    Entry("batched_{k}", "tmk_batched_{k}_{sfx}_{isa}", NEST, "{V}_BATCH_UNROLL", ("general",)),
    Entry("table", "tmk_lut_{sfx}_{isa}", FLAT, "TMK_UNROLL_LUT"),
    Entry("spline_{k}", "tmk_spline_{k}_{sfx}_{isa}", PATH, "1", ("general",)),
    Entry("sample", "tmk_sample_{sfx}_{isa}", FLAT, "1"),
    # Curves of one coordinate (kernels/body_curve.h: lanes are samples), value and nd derivatives
    # a vector. The quad classes (dim 2-16, a point a few four-wide vectors) are not listed: their
    # stores are quads, not full vectors, on avx2/avx512, and whether the lane loop is unrolled
    # differs by ISA, so no one shape and count holds for them.
    Entry("curve1_d0", "tmk_curve1_d0_{sfx}_{isa}", FLAT, "1"),
    Entry("curve1_d1", "tmk_curve1_d1_{sfx}_{isa}", FLAT, "2", outputs=2),
    Entry("curve1_d2", "tmk_curve1_d2_{sfx}_{isa}", FLAT, "3", outputs=3),
]

# Read from every object beside those LOOPS names (the reports print them).
CONSTANTS = ("VF_LANES", "VD_LANES", "VF_BATCH_UNROLL", "VD_BATCH_UNROLL", "TMK_UNROLL_DIRECT",
             "TMK_UNROLL_DIRECT_STREAM", "TMK_UNROLL_LUT")

# The ISAs the reports cover, each with its build (native x86-64 or cross AArch64) and the
# disassembler, and on x86 the full vector register prefix (vector stores are counted by it).
X86, A64 = "x86", "a64"
ISAS = {
    "sse2": (X86, "%xmm"),
    "avx2": (X86, "%ymm"),
    "avx512": (X86, "%zmm"),
    "neon": (A64, "q"),
}
OBJDUMP = {X86: "objdump", A64: "aarch64-linux-gnu-objdump"}


class LoopError(Exception):
    pass


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw).stdout


# ---- the objects and their constants --------------------------------------------------------------

@dataclass
class Isa:
    name: str
    arch: str
    vreg: str
    obj: str                 # as the old script printed it: BUILD_DIR/relative output path
    compile: dict            # the compile_commands.json entry
    consts: dict = field(default_factory=dict)
    kinds: list = field(default_factory=list)
    funcs: dict = field(default_factory=dict)


def compile_entry(build, isa):
    with open(os.path.join(build, "compile_commands.json")) as f:
        db = json.load(f)
    hits = [e for e in db if f"tmk_kernels_{isa}" in e.get("output", "")
            and os.path.basename(e.get("output", "")) == f"kernels_{isa}.c.o"]
    if len(hits) != 1:
        raise LoopError(f"{build}: expected one kernels_{isa}.c.o in compile_commands.json, found {len(hits)}")
    return hits[0]


_NUM = (ast.Expression, ast.BinOp, ast.UnaryOp, ast.Constant, ast.Add, ast.Sub, ast.Mult,
        ast.FloorDiv, ast.Div, ast.USub, ast.UAdd)


def _int_expr(s):
    s = re.sub(r"(?<=\d)[uUlL]+\b", "", s.strip())
    tree = ast.parse(s, mode="eval")
    if not all(isinstance(n, _NUM) for n in ast.walk(tree)):
        raise ValueError(s)
    v = eval(compile(tree, "<macro>", "eval"))
    if v != int(v):
        raise ValueError(s)
    return int(v)


def probe(entry, names):
    """The integer values of macros NAMES and the kinds of TMK_KIND_LIST, as the kernel file sees
    them after its last line (body.h's defaults included), with the flags it was built with."""
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    src = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    cmd, skip = [], 0
    for a in args:
        if skip:
            skip -= 1
        elif a in ("-o", "-MQ", "-MF", "-MT"):
            skip = 1
        elif a in ("-c", "-MD", "-MMD") or os.path.normpath(os.path.join(entry["directory"], a)) == src:
            pass
        else:
            cmd.append(a)
    text = (f'#include "{src}"\n#define TMK_PROBE_KIND_(E, k, s) k\n'
            f'tmk_probe_kinds TMK_KIND_LIST(TMK_PROBE_KIND_)\n'
            + "".join(f'tmk_probe_value "{n}" = {n}\n' for n in names))
    out = subprocess.run(cmd + ["-E", "-P", "-x", "c", "-"], input=text, cwd=entry["directory"],
                         check=True, capture_output=True, text=True).stdout
    values, kinds = {}, None
    for line in out.splitlines():
        if line.startswith("tmk_probe_kinds"):
            kinds = line.split()[1:]
        m = re.match(r'tmk_probe_value "(\w+)" = (.*)$', line)
        if m:
            try:
                values[m.group(1)] = _int_expr(m.group(2))
            except (ValueError, SyntaxError):
                pass  # not defined (it expanded to itself) or not a number
    if not kinds or kinds == ["TMK_KIND_LIST(TMK_PROBE_KIND_)"]:
        raise LoopError(f"{src}: TMK_KIND_LIST does not expand to a list of kinds")
    return values, kinds


# ---- disassembly -----------------------------------------------------------------------------------

_PREFIXES = {"rep", "repz", "repnz", "repe", "repne", "bnd", "notrack", "lock", "data16", "cs",
             "ds", "ss", "es", "fs", "gs", "addr32"}


@dataclass
class Insn:
    addr: int
    m: str                   # mnemonic
    ops: str                 # operands, single-spaced
    text: str                # the instruction as printed, without comment (for llvm-mca)
    tgt: int = -1            # direct branch target
    unc: bool = False        # never falls through
    ind: bool = False        # indirect branch
    call: bool = False


def parse_objdump(text, arch):
    """{symbol: ([Insn], frame_pointer)} from `objdump -d --no-show-raw-insn`."""
    funcs, cur, fp = {}, None, False
    for line in text.splitlines():
        if line == "":
            if cur is not None:
                funcs[cur[0]] = (cur[1], fp)
            cur = None
            continue
        m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
        if m:
            cur, fp = (m.group(1), []), False
            continue
        if cur is None or not re.match(r"^ *[0-9a-f]+:\t", line):
            continue
        a, rest = line.split(":", 1)
        rest = rest[1:]
        rest = re.sub(r"[ \t]+#.*", "", rest) if arch == X86 else re.sub(r"[ \t]*//.*", "", rest)
        tok = rest.split()
        if not tok:
            continue
        k = 0
        while k < len(tok) - 1 and tok[k] in _PREFIXES:
            k += 1
        mn, ops = tok[k], " ".join(tok[k + 1:])
        ins = Insn(int(a.strip(), 16), mn, ops, rest.strip())
        tg = ""
        for j in range(k + 2, len(tok)):
            if tok[j].startswith("<"):
                tg = tok[j - 1].rstrip(",")
                break
        br = False
        if arch == X86:
            if mn.startswith("j") or mn.startswith("loop"):
                br = True
                ins.unc = mn.startswith("jmp")
                ins.ind = ops.startswith("*")
            elif mn.startswith("ret") or mn in ("ud2", "hlt"):
                ins.unc = True
            elif mn.startswith("call"):
                ins.call = True
            if mn == "mov" and ops == "%rsp,%rbp":
                fp = True
        else:
            if mn == "b" or mn.startswith("b.") or mn in ("cbz", "cbnz", "tbz", "tbnz"):
                br = True
                ins.unc = mn == "b"
            elif mn == "br":
                ins.unc = ins.ind = True
            elif mn in ("ret", "brk", "udf"):
                ins.unc = True
            elif mn in ("bl", "blr"):
                ins.call = True
            if (mn == "mov" and ops == "x29, sp") or (mn == "add" and ops.startswith("x29, sp")):
                fp = True
        if br and not ins.ind and re.fullmatch(r"[0-9a-f]+", tg):
            ins.tgt = int(tg, 16)
        cur[1].append(ins)
    if cur is not None:
        funcs[cur[0]] = (cur[1], fp)
    return funcs


def load_isa(name, build):
    arch, vreg = ISAS[name]
    entry = compile_entry(build, name)
    isa = Isa(name, arch, vreg, os.path.join(build, entry["output"]), entry)
    names = sorted({n for e in LOOPS for s in ("VF", "VD") for n in [e.vectors.replace("{V}", s)]
                    if not n.isdigit()} | set(CONSTANTS))
    isa.consts, isa.kinds = probe(entry, names)
    dis = run([OBJDUMP[arch], "-d", "--no-show-raw-insn", isa.obj])
    isa.funcs = parse_objdump(dis, arch)
    return isa


# ---- one function's loops -----------------------------------------------------------------------

def is_copy(ins, arch):
    """A register-to-register vector copy (what an FMA form that overwrites a live input costs)."""
    if arch == X86:
        return (re.fullmatch(r"v?mov(a|u)p[sd]|v?movdq[au](8|16|32|64)?", ins.m) is not None
                and re.fullmatch(r"%[xyz]mm\d+,%[xyz]mm\d+", ins.ops) is not None)
    return (ins.m == "mov" and re.fullmatch(r"v\d+\.16b, v\d+\.16b", ins.ops) is not None) or \
        (ins.m == "orr" and re.fullmatch(r"(v\d+)\.16b, (v\d+)\.16b, \2\.16b", ins.ops) is not None)


class Function:
    """The control-flow graph of one function, its dominators and natural loops, with per loop
    the counts the shapes are chosen by."""

    def __init__(self, sym, insns, fp, arch, vreg, verbose=False):
        self.sym, self.ins, self.arch, self.verbose = sym, insns, arch, verbose
        n = self.n = len(insns)
        if n == 0:
            raise LoopError(f"symbol {sym} not in the disassembly")
        idx = {x.addr: i for i, x in enumerate(insns)}
        self.stk, self.vstk, self.ar, self.vs = [0] * n, [0] * n, [0] * n, [0] * n
        for i, x in enumerate(insns):
            m, o = x.m, x.ops
            if arch == X86:
                stk = m != "lea" and not m.startswith("nop") and ("(%rsp" in o or (fp and "(%rbp" in o))
                self.vstk[i] = int(stk and re.search(r"%[xyz]mm", o) is not None)
                self.ar[i] = int(re.fullmatch(r"v?(fn?m(add|sub)[0-9]*[ps][sd]|(mul|add|sub|min|max|div|sqrt)[ps][sd])", m) is not None)
                if re.fullmatch(r"v?mov(u|a|nt)p[sd]|v?movdq[au](8|16|32|64)?|v?movntdq", m):
                    src = o.split(",", 1)[0]
                    if o.endswith(")") and src.startswith(vreg) and not stk:
                        self.vs[i] = 1
            else:
                stk = not m.startswith("prfm") and ("[sp" in o or (fp and "[x29" in o))
                self.vstk[i] = int(stk and re.search(r"(^|[ ,{])[qdsv][0-9]", o) is not None)
                self.ar[i] = int(re.fullmatch(r"f(mla|mls|mul|mulx|add|sub|min|max|minnm|maxnm|div|neg|abs|madd|msub|nmadd|nmsub|sqrt)", m) is not None)
                if not stk:
                    if m in ("str", "stur") and re.match(r"q[0-9]+,", o):
                        self.vs[i] = 1
                    elif m in ("stp", "stnp") and re.match(r"q[0-9]+,", o):
                        self.vs[i] = 2
                    elif m == "st1" and re.match(r"\{v[0-9]+\.(4s|2d)", o) and "}[" not in o:
                        self.vs[i] = o.split("}", 1)[0].count(",") + 1
            self.stk[i] = int(stk)
        # Successors: fall-through first, then the branch target.
        self.succ = [[] for _ in range(n)]
        self.pred = [[] for _ in range(n)]
        for i, x in enumerate(insns):
            if not x.unc and i < n - 1:
                self.succ[i].append(i + 1)
            if x.tgt >= 0 and x.tgt in idx:
                self.succ[i].append(idx[x.tgt])
            for s in self.succ[i]:
                self.pred[s].append(i)
        self._dominators()
        self._loops()

    def _dominators(self):
        """Cooper, Harvey and Kennedy over the reverse postorder from the entry."""
        n, succ = self.n, self.succ
        vis, po, rpo = [False] * n, [0] * n, []
        vis[0] = True
        stack = [[0, 0]]
        while stack:
            top = stack[-1]
            x = top[0]
            if top[1] < len(succ[x]):
                s = succ[x][top[1]]
                top[1] += 1
                if not vis[s]:
                    vis[s] = True
                    stack.append([s, 0])
            else:
                rpo.append(x)
                po[x] = len(rpo)
                stack.pop()
        # rpo holds the postorder here; walk it backwards.
        idom = [-1] * n
        idom[0] = 0
        changed = True
        while changed:
            changed = False
            for b in reversed(rpo[:-1]):
                nd = -1
                for p in self.pred[b]:
                    if idom[p] < 0:
                        continue
                    if nd < 0:
                        nd = p
                        continue
                    f1, f2 = p, nd
                    while f1 != f2:
                        while po[f1] < po[f2]:
                            f1 = idom[f1]
                        while po[f2] < po[f1]:
                            f2 = idom[f2]
                    nd = f1
                if nd >= 0 and idom[b] != nd:
                    idom[b] = nd
                    changed = True
        self.vis, self.idom = vis, idom

    def _loops(self):
        """Natural loops of the back edges (edges, branch or fall-through, to an instruction that
        dominates their source), merged by header. A loop rotated by the compiler, entered at its
        test, has its header at the test and its back edge falling through into it."""
        n, vis, idom = self.n, self.vis, self.idom
        loops, by_hdr = [], {}
        for i in range(n):
            if not vis[i]:
                continue
            for h in self.succ[i]:
                d = i
                while d != h and d != 0:
                    d = idom[d]
                if d != h:
                    continue
                if h not in by_hdr:
                    by_hdr[h] = len(loops)
                    loops.append({"hdr": h, "nlat": 0, "body": {h}})
                L = loops[by_hdr[h]]
                L["nlat"] += 1
                stack = [] if i in L["body"] else [i]
                while stack:
                    x = stack.pop()
                    if x in L["body"]:
                        continue
                    L["body"].add(x)
                    stack.extend(p for p in self.pred[x] if vis[p] and p not in L["body"])
        for L in loops:
            L["par"], L["ch"] = None, []
        for a, L in enumerate(loops):
            for b, P in enumerate(loops):
                if b != a and L["hdr"] in P["body"] and len(P["body"]) > len(L["body"]) and \
                        (L["par"] is None or len(P["body"]) < len(loops[L["par"]]["body"])):
                    L["par"] = b
        for a, L in enumerate(loops):
            if L["par"] is not None:
                loops[L["par"]]["ch"].append(a)
        for a, L in enumerate(loops):
            body = L["body"]
            inner = set().union(*(loops[c]["body"] for c in L["ch"])) if L["ch"] else set()
            L["own"] = body - inner
            L["lo"], L["hi"] = min(body), max(body)
            L["calls"] = sum(self.ins[i].call for i in body)
            L["inds"] = sum(self.ins[i].ind for i in body)
            L["war"] = sum(self.ar[i] for i in body)
            L["oar"] = sum(self.ar[i] for i in L["own"])
            forks = 0
            for i in sorted(L["own"]):
                s = self.succ[i]
                if len(s) < 2 or s[0] not in body or s[1] not in body:
                    continue
                benign = False
                for x in s[:2]:
                    for _ in range(64):
                        if x not in body:
                            break
                        if x not in L["own"]:
                            benign = True
                            break
                        if len(self.succ[x]) != 1:
                            break
                        x = self.succ[x][0]
                    if benign:
                        break
                if not benign:
                    forks += 1
            L["forks"] = forks
            # 2 = one path and no call; 1 = one of the two.
            L["single"] = int(forks == 0 and L["nlat"] == 1 and L["inds"] == 0) + int(L["calls"] == 0)
            if self.verbose:
                own = L["own"]
                print(f"  {self.sym} loop {a + 1}: {self.segs(body)}, {len(body)} insns (own {len(own)}), "
                      f"arith {L['war']}, vector stores {self.count(self.vs, body)} (own {self.count(self.vs, own)}), "
                      f"stack {self.count(self.stk, body)} (own {self.count(self.stk, own)}), forks {forks}, "
                      f"latches {L['nlat']}, calls {L['calls']}, parent {0 if L['par'] is None else L['par'] + 1}, "
                      f"inner loops {len(L['ch'])}", file=sys.stderr)
        self.loops = loops
        if self.verbose:
            # A backward branch outside every natural loop: a block placed out of line, or a loop
            # with two entries (irreducible; no steady-state loop here looks like that).
            idx = {x.addr: i for i, x in enumerate(self.ins)}
            nodd = 0
            for i, x in enumerate(self.ins):
                if not vis[i] or x.tgt < 0 or x.tgt not in idx or idx[x.tgt] > i:
                    continue
                if not any(i in L["body"] and idx[x.tgt] in L["body"] for L in loops):
                    nodd += 1
            if nodd:
                print(f"  {self.sym}: {nodd} backward branches close no natural loop (blocks placed "
                      f"out of line, or loops with two entries)", file=sys.stderr)

    # -- helpers over sets of instruction indices
    @staticmethod
    def count(arr, body):
        return sum(arr[i] for i in body)

    def segs(self, body):
        out, s0, prev = [], None, None
        for i in range(self.n + 1):
            if i < self.n and i in body:
                if s0 is None:
                    s0 = i
                prev = i
                continue
            if s0 is not None:
                out.append(f"0x{self.ins[s0].addr:x}-0x{self.ins[prev].addr:x}")
                s0 = None
        return ",".join(out)

    def end_addr(self, body):
        hi = max(body)
        return self.ins[hi + 1].addr if hi + 1 < self.n else self.ins[hi].addr + 1

    def _pick(self, shape, need):
        best = None
        for a, L in enumerate(self.loops):
            if shape == FLAT:
                if L["ch"] or L["single"] < need:
                    continue
                if best is None or L["war"] > self.loops[best]["war"]:
                    best = a
            elif shape == NEST:
                if len(L["ch"]) != 1 or L["single"] < need:
                    continue
                C = self.loops[L["ch"][0]]
                if C["ch"] or C["single"] < need:
                    continue
                if best is None or C["war"] > self.loops[self.loops[best]["ch"][0]]["war"]:
                    best = a
            else:
                if L["calls"] or L["inds"] or L["nlat"] != 1:
                    continue
                if best is None or L["oar"] > self.loops[best]["oar"]:
                    best = a
        return best

    def _paths(self, L, limit=4096):
        """The paths from the header of L back to it that stay out of its inner loops, each a list
        of instruction indices."""
        body, h, out = L["own"], L["hdr"], []
        stack = [(h, [h])]
        while stack and len(out) < limit:
            x, path = stack.pop()
            for s in reversed(self.succ[x]):
                if s == h:
                    out.append(path)
                elif s in body and s not in path:
                    stack.append((s, path + [s]))
        return out

    def part(self, idxs, name):
        """A counted part of the function: instruction indices in the order they run."""
        body = set(idxs)
        return Part(name, [self.ins[i] for i in idxs], self.segs(body),
                    len(idxs), self.count(self.stk, idxs), self.count(self.vstk, idxs),
                    self.count(self.ar, idxs), self.count(self.vs, idxs),
                    sum(is_copy(self.ins[i], self.arch) for i in idxs),
                    self.ins[min(body)].addr - self.ins[0].addr,
                    self.ins[min(body)].addr, self.end_addr(body))

    def find(self, shape, expect):
        """The steady-state loop of SHAPE, checked to store EXPECT full vectors a pass (in the inner
        loop for NEST). Returns (main Part, outer Part or None, failure reason or None); the parts
        are set even when the check fails, so that a report can say what it rejected."""
        best = self._pick(shape, 2)
        if best is None and shape != PATH:
            b = self._pick(shape, 1)
            if b is not None:
                L = self.loops[b] if shape == FLAT else self.loops[self.loops[b]["ch"][0]]
                return None, None, (f"the loop {self.segs(L['body'])} calls a function (a helper left "
                                    f"out of line), so its instructions are not all in the loop")
        if best is None:
            if shape == PATH:
                return None, None, f"{len(self.loops)} loops, none without calls and with one latch"
            what = " holding one single-path inner loop" if shape == NEST else ""
            return None, None, f"{len(self.loops)} loops, none with a single path{what}"
        B = self.loops[best]
        if shape == PATH:
            paths = [p for p in self._paths(B) if self.count(self.vs, p) == expect]
            if not paths:
                main = self.part(sorted(B["body"]), "loop")
                return main, None, (f"no path through loop {main.segs} outside its inner loops stores "
                                    f"{expect} full vectors, as the source says a pass does")
            return self.part(min(paths, key=len), "path"), None, None
        L = B if shape == FLAT else self.loops[B["ch"][0]]
        main = self.part(sorted(L["body"]), "loop")
        outer = self.part(sorted(B["own"]), "own") if shape == NEST else None
        if outer is not None:
            outer.whole = self.segs(B["body"])
            outer.start, outer.stop = self.ins[B["lo"]].addr, self.end_addr(B["body"])
        if main.vstores != expect:
            return main, outer, (f"loop {main.segs} stores {main.vstores} full vectors a pass, "
                                 f"the source says {expect}")
        if outer is not None and outer.vstores != 0:
            return main, outer, (f"outer loop {outer.segs} stores {outer.vstores} vectors outside its "
                                 f"channel loop, the source says 0")
        return main, outer, None


@dataclass
class Part:
    kind: str                # loop, path (PATH shape) or own (a NEST's outer loop without its inner)
    insns: list
    segs: str
    n: int
    stack: int
    vstack: int
    arith: int
    vstores: int
    copies: int
    func_off: int
    start: int
    stop: int
    whole: str = ""          # own: the whole outer loop


# ---- the loops of an ISA -------------------------------------------------------------------------

@dataclass
class Found:
    name: str                # e.g. direct_general; NEST adds name + ".weights" for the outer part
    sfx: str
    symbol: str
    shape: str
    lanes: int
    vectors: int
    part: object             # Part, or None
    outer: object            # Part for NEST, else None
    reason: object           # None when the loop passed its check
    outputs: int = 1

    @property
    def spp(self):
        return self.vectors * self.lanes // self.outputs


def expand(isa, sfx):
    """(name, symbol, shape, vectors macro, outputs) of every LOOPS entry for this ISA and precision."""
    V = "VF" if sfx == "f32" else "VD"
    for e in LOOPS:
        kinds = [None] if e.kinds is None else (isa.kinds if e.kinds == "all" else list(e.kinds))
        for k in kinds:
            f = dict(k=k, sfx=sfx, isa=isa.name)
            yield e.name.format(**f), e.symbol.format(**f), e.shape, e.vectors.replace("{V}", V), e.outputs


def const(isa, macro):
    if macro.isdigit():
        return int(macro)
    if macro not in isa.consts:
        raise LoopError(f"{isa.compile['file']}: {macro} does not expand to a number")
    return isa.consts[macro]


def find_loop(isa, sym, shape, vectors, lanes, sfx, name, verbose=False, outputs=1):
    if sym not in isa.funcs:
        return Found(name, sfx, sym, shape, lanes, vectors, None, None,
                     f"no symbol {sym} in {os.path.basename(isa.obj)} (renamed? see kernels/body_tmpl.h T_FN)",
                     outputs)
    insns, fp = isa.funcs[sym]
    try:
        fn = Function(sym, insns, fp, isa.arch, isa.vreg, verbose)
    except LoopError as e:
        return Found(name, sfx, sym, shape, lanes, vectors, None, None, str(e), outputs)
    main, outer, reason = fn.find(shape, vectors)
    return Found(name, sfx, sym, shape, lanes, vectors, main, outer, reason, outputs)


def isa_loops(isa, sfx, verbose=False, only=None):
    """Every loop of LOOPS (or those named in ONLY) in this ISA's object for one precision, in
    LOOPS order."""
    lanes = const(isa, "VF_LANES" if sfx == "f32" else "VD_LANES")
    return [find_loop(isa, sym, shape, const(isa, vec), lanes, sfx, name, verbose, out)
            for name, sym, shape, vec, out in expand(isa, sfx) if only is None or name in only]
