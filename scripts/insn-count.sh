#!/bin/bash
# insn-count.sh -- recomputes the README table "Instructions per sample in the inner loops" from the built kernel objects.
#
# Run from anywhere:   bash scripts/insn-count.sh
# It installs what is missing (gcc, meson, ninja, binutils, the AArch64 cross toolchain), builds the
# library twice with -Dtests=false -Dbench=disabled -Dbuildtype=release (native x86-64 for sse2,
# avx2, avx512; cross AArch64 with cross/aarch64-linux-gnu.ini for neon), disassembles each ISA's
# kernel object with objdump and prints, on stdout, the markdown table in the README's shape
# followed by the loops it counted (address ranges, and an objdump command to look at each).
#
# How a loop is found (nothing is hard-coded but the structure of kernels/body_kind.h and
# body_tmpl.h): the function's instructions become a control-flow graph, dominators give the back
# edges and their natural loops. A candidate steady-state loop has a single path through its body
# (no branch inside it except its exits and its back edge; for the batched outer loop, also the
# test that skips the channel loop), no call and no indirect jump. Direct and table: the innermost
# candidate with the most floating-point arithmetic instructions. Batched: the candidate outer
# loop with exactly one inner loop, that inner loop having the most arithmetic. The choice is then
# checked against the source: the loop must store exactly samples-per-pass / lanes full vectors
# (4 direct, 2 table, VF_BATCH_UNROLL per channel in the batched inner loop, none in the batched
# outer loop). A cell that fails a check prints "?" and a note says why.
#
# Environment: TMK_INSN_BUILD (default build/insn) and TMK_INSN_BUILD_ARM (default
# build/insn-aarch64) pick the build directories, TMK_INSN_JOBS (default 2) the ninja jobs,
# TMK_INSN_VERBOSE=1 lists every loop of every function counted on stderr.
set -euo pipefail
. "$(dirname "$0")/lib.sh"
cd "$TMK_ROOT"
t_start=$(date +%s)

need_pkgs gcc meson ninja-build binutils gcc-aarch64-linux-gnu binutils-aarch64-linux-gnu libc6-dev-arm64-cross

build=${TMK_INSN_BUILD:-build/insn}
build_arm=${TMK_INSN_BUILD_ARM:-build/insn-aarch64}
verbose=${TMK_INSN_VERBOSE:-0}
# setup_build runs a bare "ninja -C DIR": a function of the same name caps its jobs (shared machines).
ninja() { command ninja -j"${TMK_INSN_JOBS:-2}" "$@"; }
opts=(-Dtests=false -Dbench=disabled -Dbuildtype=release)
setup_build "$build" "${opts[@]}" >&2
setup_build "$build_arm" --cross-file cross/aarch64-linux-gnu.ini "${opts[@]}" >&2
t_built=$(date +%s)

die() { echo "insn-count: $*" >&2; exit 1; }

# ---- the structure the counts are divided by, read from the sources --------------------------
# Direct: the widest unrolled loop of body_kind.h (the other one, 2 * T_L, only streams past the
# last-level cache). Table: the unrolled loop of body_tmpl.h. Batched: U * T_L, U from each ISA.
direct_mult=$(sed -n 's/^ *for (; i + \([0-9][0-9]*\) \* T_L <= n; i += \1 \* T_L) {$/\1/p' kernels/body_kind.h | sort -n | tail -1)
lut_mult=$(sed -n 's/^ *for (; i + \([0-9][0-9]*\) \* T_L <= n; i += \1 \* T_L) {$/\1/p' kernels/body_tmpl.h | sort -n | tail -1)
grep -q 'i += U \* T_L' kernels/body_kind.h || die "kernels/body_kind.h: no batched loop 'i += U * T_L' (update this script)"
unroll_default=$(sed -n 's/^#define VF_BATCH_UNROLL \([0-9][0-9]*\).*/\1/p' kernels/body.h)
if [ -z "$direct_mult" ] || [ -z "$lut_mult" ] || [ -z "$unroll_default" ]; then
  die "kernels/body_kind.h, body_tmpl.h or body.h no longer have the loops this script expects"
fi

# ---- one function's loops ----------------------------------------------------------------------
# Input: objdump -d --no-show-raw-insn of one object. Variables: sym, arch (x86|a64), vreg (the
# ISA's full vector register prefix on x86), mode (flat|nest), expect (full vector stores expected
# in the loop: flat; in the inner loop: nest), verbose. Output: "key value" lines; status is "ok" or
# "fail", with reason.
read_loops_awk=$(cat <<'AWK'
function hex(s,   i, c, v) {
  v = 0; s = tolower(s); sub(/^0x/, "", s)
  for (i = 1; i <= length(s); i++) {
    c = index("0123456789abcdef", substr(s, i, 1)); if (c == 0) return -1
    v = v * 16 + c - 1
  }
  return v
}
function segs(L, own_only,   i, out, s0, prev) {
  out = ""; s0 = 0; prev = 0
  for (i = 1; i <= n + 1; i++) {
    if (i <= n && ((L, i) in inl) && (!own_only || oin[L, i])) { if (!s0) s0 = i; prev = i; continue }
    if (s0) { out = out (out == "" ? "" : ",") sprintf("0x%x-0x%x", addr[s0], addr[prev]); s0 = 0 }
  }
  return out
}
function endaddr(L,   e) { e = hi[L] + 1; return e <= n ? sprintf("0x%x", addr[e]) : sprintf("0x%x", addr[hi[L]] + 1) }
function pick(need,   L, C, best) {
  best = 0
  for (L = 1; L <= nl; L++) {
    if (mode == "flat") {
      if (nch[L] || single[L] < need) continue
      if (!best || war[L] > war[best]) best = L
    } else {
      if (nch[L] != 1 || single[L] < need) continue
      C = ch[L, 1]
      if (nch[C] || single[C] < need) continue
      if (!best || war[C] > war[ch[best, 1]]) best = L
    }
  }
  return best
}
function fail(msg) { print "status fail"; print "reason " msg; exit 0 }
BEGIN { n = 0; infn = 0; fp = 0; found = 0 }
$0 == "" { infn = 0 }
index($0, "<" sym ">:") && $0 ~ /^[0-9a-f]+ </ { infn = 1; found = 1; next }
infn && /^ *[0-9a-f]+:\t/ {
  line = $0; p = index(line, ":"); a = substr(line, 1, p - 1); gsub(/ /, "", a)
  rest = substr(line, p + 2)
  if (arch == "x86") sub(/[ \t]+#.*/, "", rest); else sub(/[ \t]*\/\/.*/, "", rest)
  nt = split(rest, tok, /[ \t]+/)
  k = 1
  while (k < nt && tok[k] ~ /^(rep|repz|repnz|repe|repne|bnd|notrack|lock|data16|cs|ds|ss|es|fs|gs|addr32)$/) k++
  m = tok[k]; ops = ""
  for (j = k + 1; j <= nt; j++) ops = ops (ops == "" ? "" : " ") tok[j]
  n++; addr[n] = hex(a); idx[addr[n]] = n; mn[n] = m; op[n] = ops
  tgt[n] = -1; unc[n] = 0; ind[n] = 0; call[n] = 0; tg = ""
  for (j = k + 2; j <= nt; j++) if (tok[j] ~ /^</) { tg = tok[j - 1]; sub(/,$/, "", tg); break }
  br = 0
  if (arch == "x86") {
    if (m ~ /^j/ || m ~ /^loop/) { br = 1; if (m ~ /^jmp/) unc[n] = 1; if (ops ~ /^\*/) ind[n] = 1 }
    else if (m ~ /^ret/ || m == "ud2" || m == "hlt") unc[n] = 1
    else if (m ~ /^call/) call[n] = 1
    if (m == "mov" && ops == "%rsp,%rbp") fp = 1
  } else {
    if (m == "b" || m ~ /^b\./ || m ~ /^(cbz|cbnz|tbz|tbnz)$/) { br = 1; if (m == "b") unc[n] = 1 }
    else if (m == "br") { unc[n] = 1; ind[n] = 1 }
    else if (m == "ret" || m == "brk" || m == "udf") unc[n] = 1
    else if (m == "bl" || m == "blr") call[n] = 1
    if ((m == "mov" && ops == "x29, sp") || (m == "add" && ops ~ /^x29, sp/)) fp = 1
  }
  if (br && !ind[n] && tg ~ /^[0-9a-f]+$/) tgt[n] = hex(tg)
}
END {
  if (!found || n == 0) fail("symbol " sym " not in the disassembly")
  # Per instruction: stack operand (spill or reload; (%rbp) and [x29 only with a frame pointer),
  # floating-point arithmetic, full-width vector stores to memory other than the stack.
  for (i = 1; i <= n; i++) {
    m = mn[i]; o = op[i]; vs[i] = 0
    if (arch == "x86") {
      stk[i] = (m != "lea" && m !~ /^nop/ && (o ~ /\(%rsp/ || (fp && o ~ /\(%rbp/)))
      vstk[i] = stk[i] && o ~ /%[xyz]mm/
      ar[i] = (m ~ /^v?(fn?m(add|sub)[0-9]*[ps][sd]|(mul|add|sub|min|max|div|sqrt)[ps][sd])$/)
      if (m ~ /^v?mov(u|a|nt)p[sd]$/ || m ~ /^v?movdq[au](8|16|32|64)?$/ || m ~ /^v?movntdq$/) {
        src = o; sub(/,.*/, "", src)
        if (o ~ /\)$/ && index(src, vreg) == 1 && !stk[i]) vs[i] = 1
      }
    } else {
      stk[i] = (m !~ /^prfm/ && (o ~ /\[sp/ || (fp && o ~ /\[x29/)))
      vstk[i] = stk[i] && o ~ /(^|[ ,{])[qdsv][0-9]/
      ar[i] = (m ~ /^f(mla|mls|mul|mulx|add|sub|min|max|minnm|maxnm|div|neg|abs|madd|msub|nmadd|nmsub|sqrt)$/)
      if (!stk[i]) {
        if ((m == "str" || m == "stur") && o ~ /^q[0-9]+,/) vs[i] = 1
        else if ((m == "stp" || m == "stnp") && o ~ /^q[0-9]+,/) vs[i] = 2
        else if (m == "st1" && o ~ /^\{v[0-9]+\.4s/ && o !~ /\}\[/) { b = o; sub(/\}.*/, "", b); vs[i] = split(b, tmp, ",") }
      }
    }
  }
  for (i = 1; i <= n; i++) np[i] = 0
  for (i = 1; i <= n; i++) {
    ns[i] = 0
    if (!unc[i] && i < n) { ns[i]++; sc[i, ns[i]] = i + 1 }
    if (tgt[i] >= 0 && (tgt[i] in idx)) { ns[i]++; sc[i, ns[i]] = idx[tgt[i]] }
    for (j = 1; j <= ns[i]; j++) { s = sc[i, j]; np[s]++; pr[s, np[s]] = i }
  }
  # Dominators (Cooper, Harvey and Kennedy) over the reverse postorder from the entry.
  for (i = 1; i <= n; i++) { vis[i] = 0; po[i] = 0; idom[i] = 0 }
  npo = 0; sp = 1; dst[1] = 1; dit[1] = 0; vis[1] = 1
  while (sp > 0) {
    x = dst[sp]
    if (dit[sp] < ns[x]) {
      dit[sp]++; s = sc[x, dit[sp]]
      if (!vis[s]) { vis[s] = 1; sp++; dst[sp] = s; dit[sp] = 0 }
    } else { po[x] = ++npo; rpo[npo] = x; sp-- }
  }
  idom[1] = 1; changed = 1
  while (changed) {
    changed = 0
    for (r = npo - 1; r >= 1; r--) {
      b = rpo[r]; nd = 0
      for (j = 1; j <= np[b]; j++) {
        p = pr[b, j]
        if (!idom[p]) continue
        if (!nd) { nd = p; continue }
        f1 = p; f2 = nd
        while (f1 != f2) { while (po[f1] < po[f2]) f1 = idom[f1]; while (po[f2] < po[f1]) f2 = idom[f2] }
        nd = f1
      }
      if (nd && idom[b] != nd) { idom[b] = nd; changed = 1 }
    }
  }
  # Natural loops of the back edges (edges, branch or fall-through, to an instruction that
  # dominates their source), merged by header. A loop rotated by the compiler, entered at its
  # test, has its header at the test and its back edge falling through into it.
  nl = 0
  for (e = 1; e <= n * 2; e++) {
    i = int((e + 1) / 2); j = 2 - e % 2
    if (!vis[i] || j > ns[i]) continue
    h = sc[i, j]; d = i
    while (d != h && d != 1) d = idom[d]
    if (d != h) continue
    if (!(h in hl)) { nl++; hl[h] = nl; hdr[nl] = h; nlat[nl] = 0; inl[nl, h] = 1; sz[nl] = 1 }
    L = hl[h]; nlat[L]++
    sp = 0; if (!((L, i) in inl)) { sp = 1; stack[1] = i }
    while (sp > 0) {
      x = stack[sp--]
      if ((L, x) in inl) continue
      inl[L, x] = 1; sz[L]++
      for (j = 1; j <= np[x]; j++) { p = pr[x, j]; if (vis[p] && !((L, p) in inl)) stack[++sp] = p }
    }
  }
  for (L = 1; L <= nl; L++) { par[L] = 0; nch[L] = 0 }
  for (L = 1; L <= nl; L++) for (P = 1; P <= nl; P++)
    if (P != L && ((P, hdr[L]) in inl) && sz[P] > sz[L] && (par[L] == 0 || sz[P] < sz[par[L]])) par[L] = P
  for (L = 1; L <= nl; L++) if (par[L]) { nch[par[L]]++; ch[par[L], nch[par[L]]] = L }
  # Each loop whole, and its own part (without its inner loops).
  for (L = 1; L <= nl; L++) {
    lo[L] = 0; hi[L] = 0; own[L] = 0; ostk[L] = 0; oar[L] = 0; ovs[L] = 0; wstk[L] = 0; war[L] = 0
    wvs[L] = 0; calls[L] = 0; inds[L] = 0; forks[L] = 0; wvstk[L] = 0; ovstk[L] = 0
    for (i = 1; i <= n; i++) {
      if (!((L, i) in inl)) continue
      if (!lo[L]) lo[L] = i; hi[L] = i
      wstk[L] += stk[i]; wvstk[L] += vstk[i]; war[L] += ar[i]; wvs[L] += vs[i]; calls[L] += call[i]; inds[L] += ind[i]
      inner = 0
      for (c = 1; c <= nch[L]; c++) if ((ch[L, c], i) in inl) inner = 1
      oin[L, i] = !inner
      if (inner) continue
      own[L]++; ostk[L] += stk[i]; ovstk[L] += vstk[i]; oar[L] += ar[i]; ovs[L] += vs[i]
    }
    # A fork: a branch of the loop's own code with both ways inside the loop, unless one way runs
    # straight into an inner loop (the test that skips a channel loop that would run zero times).
    for (i = 1; i <= n; i++) {
      if (!((L, i) in oin) || !oin[L, i] || ns[i] < 2) continue
      if (!((L, sc[i, 1]) in inl) || !((L, sc[i, 2]) in inl)) continue
      benign = 0
      for (j = 1; j <= 2 && !benign; j++) {
        x = sc[i, j]
        for (step = 0; step < 64; step++) {
          if (!((L, x) in inl)) break
          if (!oin[L, x]) { benign = 1; break }
          if (ns[x] != 1) break
          x = sc[x, 1]
        }
      }
      if (!benign) forks[L]++
    }
    single[L] = (forks[L] == 0 && nlat[L] == 1 && inds[L] == 0) + (calls[L] == 0)
    if (verbose)
      printf "  %s loop %d: %s, %d insns (own %d), arith %d, vector stores %d (own %d), stack %d (own %d), forks %d, latches %d, calls %d, parent %d, inner loops %d\n", \
        sym, L, segs(L, 0), sz[L], own[L], war[L], wvs[L], ovs[L], wstk[L], ostk[L], forks[L], nlat[L], calls[L], par[L], nch[L] > "/dev/stderr"
  }
  # A backward branch outside every natural loop jumps back from a block placed out of line, or
  # closes a loop with two entries (irreducible; no steady-state loop here looks like that): noted.
  nodd = 0
  for (i = 1; i <= n; i++) {
    if (!vis[i] || tgt[i] < 0 || !(tgt[i] in idx) || idx[tgt[i]] > i) continue
    inone = 0
    for (L = 1; L <= nl && !inone; L++) if (((L, i) in inl) && ((L, idx[tgt[i]]) in inl)) inone = 1
    if (!inone) nodd++
  }
  if (verbose && nodd) printf "  %s: %d backward branches close no natural loop (blocks placed out of line, or loops with two entries)\n", sym, nodd > "/dev/stderr"
  # single: 2 = one path and no call, 1 = one path but a call (its callee is not counted).
  best = pick(2)
  if (!best && (b = pick(1))) fail(sprintf("the loop %s calls a function (a helper left out of line), so its instructions are not all in the loop", segs(mode == "flat" ? b : ch[b, 1], 0)))
  if (!best) fail(nl " loops, none with a single path" (mode == "nest" ? " holding one single-path inner loop" : ""))
  L = (mode == "flat") ? best : ch[best, 1]
  print "loop " segs(L, 0); print "insns " sz[L]; print "stack " wstk[L]; print "vstack " wvstk[L]; print "arith " war[L]; print "vstores " wvs[L]
  print "func_off " sprintf("0x%x", addr[lo[L]] - addr[1]); print "start " sprintf("0x%x", addr[lo[L]]); print "stop " endaddr(L)
  if (mode == "nest") {
    print "outer " segs(best, 0); print "own " segs(best, 1); print "own_insns " own[best]; print "own_stack " ostk[best]; print "own_vstack " ovstk[best]
    print "own_arith " oar[best]; print "own_vstores " ovs[best]
    print "ostart " sprintf("0x%x", addr[lo[best]]); print "ostop " endaddr(best)
  }
  if (wvs[L] != expect) fail(sprintf("loop %s stores %d full vectors a pass, the source says %d", segs(L, 0), wvs[L], expect))
  if (mode == "nest" && ovs[best] != 0) fail(sprintf("outer loop %s stores %d vectors outside its channel loop, the source says 0", segs(best, 1), ovs[best]))
  print "status ok"
}
AWK
)

# ---- per ISA --------------------------------------------------------------------------------------
isas=(sse2 avx2 avx512 neon)
cols=("direct (general)" "batched, per channel-sample" "batched, weights per sample" "table" "direct, cardinal" "direct, bezier")
declare -A cell
notes=() details=()
tmpd=$(mktemp -d)
trap 'rm -rf "$tmpd"' EXIT

# count COLUMN SYMBOL MODE EXPECTED_VECTORS SAMPLES_PER_PASS [WEIGHTS_COLUMN] -- one cell (two for batched)
# of the current ISA ($isa, $obj, $arch, $vreg, $od from the loop below).
count() {
  local c=$1 sym=$2 mode=$3 expect=$4 spp=$5 wc=${6:-} k v
  local -A r=()
  if ! awk -v s="$sym" '$3 == s {f = 1} END {exit !f}' "$tmpd/$isa.nm"; then
    r[status]=fail r[reason]="no symbol $sym in $(basename "$obj") (renamed? see kernels/body_tmpl.h T_FN)"
  else
    while read -r k v; do r[$k]=$v; done < <(awk -v sym="$sym" -v arch=$arch -v vreg="$vreg" -v mode="$mode" \
      -v expect="$expect" -v verbose="$verbose" "$read_loops_awk" "$tmpd/$isa.dis")
  fi
  local where="$sym: loop ${r[loop]:-none}"
  if [ "${r[status]:-fail}" != ok ]; then
    cell[$isa,$c]="?"; [ -n "$wc" ] && cell[$isa,$wc]="?"
    notes+=("$isa, ${cols[$c]}${wc:+ and ${cols[$wc]}}: ? because ${r[reason]:-the analysis printed nothing}")
    [ -n "${r[loop]:-}" ] && details+=("  - ${cols[$c]}: rejected $where")
    return 0
  fi
  cell[$isa,$c]=$(awk -v n="${r[insns]}" -v d="$spp" -v s="${r[stack]}" \
    'BEGIN {printf "%.2f", n / d; if (s > 0) printf " (%d)", s}')
  details+=("  - ${cols[$c]}: $sym+${r[func_off]}, loop ${r[loop]}: ${r[insns]} instructions / $spp samples; ${r[arith]} FP arithmetic, ${r[vstores]} vector stores, ${r[stack]} stack operands (${r[vstack]} with a vector register) [${r[start]} ${r[stop]}]")
  if [ -n "$wc" ]; then
    cell[$isa,$wc]=$(awk -v n="${r[own_insns]}" -v d="$spp" -v s="${r[own_stack]}" \
      'BEGIN {printf "%.2f", n / d; if (s > 0) printf " (%d)", s}')
    details+=("  - ${cols[$wc]}: outer loop ${r[outer]} without the channel loop, i.e. ${r[own]}: ${r[own_insns]} instructions / $spp samples; ${r[own_arith]} FP arithmetic, ${r[own_stack]} stack operands (${r[own_vstack]} with a vector register) [${r[ostart]} ${r[ostop]}]")
  fi
}

for isa in "${isas[@]}"; do
  if [ "$isa" = neon ]; then dir=$build_arm od=aarch64-linux-gnu-objdump nmtool=aarch64-linux-gnu-nm arch=a64 vreg=q
  else dir=$build od=objdump nmtool=nm arch=x86
    case $isa in sse2) vreg=%xmm ;; avx2) vreg=%ymm ;; avx512) vreg=%zmm ;; esac
  fi
  mapfile -t objs < <(find "$dir" -path "*tmk_kernels_$isa*" -name "kernels_$isa.c.o")
  [ ${#objs[@]} -eq 1 ] || die "$dir: expected one kernels_$isa.c.o, found ${#objs[@]}"
  obj=${objs[0]}
  lanes=$(sed -n 's/^#define VF_LANES \([0-9][0-9]*\).*/\1/p' "kernels/vec_$isa.h")
  unroll=$(sed -n 's/^#define VF_BATCH_UNROLL \([0-9][0-9]*\).*/\1/p' "kernels/vec_$isa.h")
  unroll=${unroll:-$unroll_default}
  [ -n "$lanes" ] || die "kernels/vec_$isa.h: no VF_LANES"
  "$od" -d --no-show-raw-insn "$obj" > "$tmpd/$isa.dis"
  "$nmtool" "$obj" > "$tmpd/$isa.nm"
  details+=("- $isa: $obj (f32, L = $lanes lanes, U = $unroll)")

  count 0 "tmk_direct_general_f32_$isa" flat "$direct_mult" $((direct_mult * lanes))
  count 1 "tmk_batched_general_f32_$isa" nest "$unroll" $((unroll * lanes)) 2
  count 3 "tmk_lut_f32_$isa" flat "$lut_mult" $((lut_mult * lanes))
  count 4 "tmk_direct_cardinal_f32_$isa" flat "$direct_mult" $((direct_mult * lanes))
  count 5 "tmk_direct_bezier_f32_$isa" flat "$direct_mult" $((direct_mult * lanes))
done

# ---- report ---------------------------------------------------------------------------------------
echo "Static instructions of the innermost steady-state loop (\`objdump -d\`, $(objdump --version | head -1 | sed "s/^GNU //"), of the"
echo "-Dbuildtype=release objects: $(gcc --version | head -1); neon: $(aarch64-linux-gnu-gcc --version | head -1)), divided by the"
echo "samples per pass (direct ${direct_mult}L, table ${lut_mult}L, batched UL; L lanes, U = VF_BATCH_UNROLL). Brackets: how many"
echo "instructions of that loop have a stack operand ((%rsp), or (%rbp) where the function keeps a frame"
echo "pointer; [sp or [x29 on AArch64), i.e. spills and reloads of basis entries, weights or pointers;"
echo "left out when none. Batched: per channel-sample = the inner channel loop / (UL); weights per sample ="
echo "the outer loop without the channel loop / (UL). Computed by scripts/insn-count.sh."
echo
line="| ISA |"; sep="|---|"
for c in "${!cols[@]}"; do line+=" ${cols[$c]} |"; sep+="---|"; done
echo "$line"; echo "$sep"
for isa in "${isas[@]}"; do
  line="| $isa |"
  for c in "${!cols[@]}"; do line+=" ${cell[$isa,$c]} |"; done
  echo "$line"
done
echo
if [ ${#notes[@]} -gt 0 ]; then
  echo "Cells marked ?:"
  printf -- '- %s\n' "${notes[@]}"
  echo
fi
echo "Loops counted (offsets in each object's .text; [START STOP] shows one with"
echo "\`objdump -d --no-show-raw-insn --start-address=START --stop-address=STOP OBJECT\`, aarch64-linux-gnu-objdump for neon):"
echo
printf '%s\n' "${details[@]}"
t_end=$(date +%s)
echo
echo "time: $((t_end - t_start)) s in all, $((t_end - t_built)) s counting"
