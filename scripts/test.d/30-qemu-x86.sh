# 30-qemu-x86 -- the dispatcher's real CPU detection under qemu-x86_64 CPU models, and the suite on an AVX2-only CPU.
# after: 10-native (its programs, or its libtmk.so: lib.sh native_build)
# x86-64 hosts only. tests/isa_probe prints the ISA tmk picked: Nehalem must give sse2, Haswell
# avx2, Haswell without one of AVX2's prerequisites sse2 (lib.sh's TMK_QEMU_PICKS), this machine
# what /proc/cpuinfo implies; TMK_ISA forces or (unknown/unavailable) refuses.
if [ "$(uname -m)" != x86_64 ]; then
  echo "not an x86-64 host: nothing to emulate"
  return 0
fi
need_pkgs qemu-user
failed=
native_build
probe=build/test-native/tests/isa_probe
checkexe=build/test-native/tests/check

# quiet CMD... -- run CMD, show its output (without qemu's TCG warnings) only when it fails.
quiet() {
  local log rc=0
  log=$(mktemp)
  "$@" >"$log" 2>&1 || rc=$?
  [ "$rc" -eq 0 ] || grep -v "TCG doesn't support" "$log" | tail -25
  rm -f "$log"
  return "$rc"
}
# skips CMD... -- CMD exits 77 (the check program's "this ISA cannot run here").
skips() { local rc=0; "$@" >/dev/null 2>&1 || rc=$?; [ "$rc" -eq 77 ] || { echo "      exit status $rc, want 77"; return 1; }; }

native=scalar
for isa in sse2 avx2 avx512; do cpu_runs $isa && native=$isa; done

check "natively picks $native (/proc/cpuinfo)" picks "$native" "$probe" || failed=1
for mp in $TMK_QEMU_PICKS; do
  check "qemu -cpu ${mp%=*} picks ${mp##*=}" picks "${mp##*=}" qemu-x86_64 -cpu "${mp%=*}" "$probe" || failed=1
done
for isa in scalar sse2 avx2; do
  check "qemu -cpu Haswell, TMK_ISA=$isa forces $isa" picks "$isa" env TMK_ISA=$isa qemu-x86_64 -cpu Haswell "$probe" || failed=1
done
check "qemu -cpu Haswell, TMK_ISA=avx512 (unavailable) refuses" picks unknown env TMK_ISA=avx512 qemu-x86_64 -cpu Haswell "$probe" || failed=1
check "qemu -cpu Nehalem, TMK_ISA=avx2 (unavailable) refuses" picks unknown env TMK_ISA=avx2 qemu-x86_64 -cpu Nehalem "$probe" || failed=1
check "qemu -cpu Nehalem, TMK_ISA=sse2 forces sse2" picks sse2 env TMK_ISA=sse2 qemu-x86_64 -cpu Nehalem "$probe" || failed=1
for junk in bogus AVX2 "avx2 " neon unknown; do
  check "qemu -cpu Haswell, TMK_ISA='$junk' refuses" picks unknown env TMK_ISA="$junk" qemu-x86_64 -cpu Haswell "$probe" || failed=1
done
check "qemu -cpu Haswell, TMK_ISA='' picks avx2" picks avx2 env TMK_ISA= qemu-x86_64 -cpu Haswell "$probe" || failed=1
check "natively, TMK_ISA=sse2 forces sse2" picks sse2 env TMK_ISA=sse2 "$probe" || failed=1

# The whole check program on an AVX2 machine, through the real detection path. qemu 7.2 faults on
# masked-off lanes of vmaskmovps at a page end (hardware does not), so no guard-page layouts here.
# At TMK_QEMU_X86_SCALE (default 0.5) of its random cases: this is 10-native's own binary, which
# 10-native runs at full count on each of these ISAs; what only this run shows is the program on
# the ISAs that detection finds on a Haswell, which needs the code paths, not the count (at full
# count the three emulated runs were most of this stage's time). 0.5, not lower: below 0.5 check
# leaves out its largest tables (all bases' but Catmull-Rom's), fixed cases that this run keeps.
# The three runs are independent: TMK_JOBS at a time.
qx_scale=${TMK_QEMU_X86_SCALE:-0.5}
qx_out=$(mktemp -d)
for isa in avx2 sse2 scalar; do
  while [ "$(jobs -rp | wc -l)" -ge "$TMK_JOBS" ]; do wait -n || true; done
  ( rc=0; quiet env TMK_TEST_GUARD=0 TMK_TEST_SCALE="$qx_scale" qemu-x86_64 -cpu Haswell "$checkexe" --isa $isa \
      > "$qx_out/$isa" 2>&1 || rc=$?; echo "$rc" > "$qx_out/$isa.rc" ) &
done
wait
for isa in avx2 sse2 scalar; do
  check "qemu -cpu Haswell: check --isa $isa (scale $qx_scale)" sh -c 'cat "$1"; exit "$(cat "$1.rc")"' sh "$qx_out/$isa" || failed=1
done
rm -rf "$qx_out"
check "qemu -cpu Haswell: check --isa avx512 skips" skips qemu-x86_64 -cpu Haswell "$checkexe" --isa avx512 || failed=1
check "qemu -cpu Nehalem: check --isa avx2 skips" skips qemu-x86_64 -cpu Nehalem "$checkexe" --isa avx2 || failed=1
# Every check above ran; the stage fails if any did.
[ -z "${failed:-}" ]
