# 70-coverage -- line and branch coverage of src/ and kernels/ by the whole suite on every ISA this machine runs, per file,
# with every line not covered and why it cannot be reached here; fails below 99 % of lines or 90 % of branches.
# What is measured: a -O0 build with gcov (-Db_coverage=true), where each line and branch of the source is one of the
# object (optimisation merges, duplicates and removes them), running tests/meson.build's suite and the dispatcher under
# 30-qemu-x86's emulated CPUs. Only the library's objects count (tests/fused_model.c instantiates kernels/body_tmpl.h
# over its own model ops: not the library's code). What a branch is in the templates: each kind x element type x ISA
# is its own instantiation, and gcovr merges one source line's branches over them by position, so a branch counts as
# taken when one instantiation took it; an ISA this CPU cannot run is left out with its objects (said below).
# always_inline bodies would instead be counted once per inlined copy, and their callers pass constants (batched_pass's
# nt, the curve loops' dim and nd), so half of a copy's branches could never be taken: here always_inline means
# noinline (-Dalways_inline=noinline), which at -O0 changes what is counted, not what runs.
# --exclude-unreachable-branches drops what gcc attributes to lines without code; C throws nothing, so
# --exclude-throw-branches would change nothing. scripts/coverage-reasons.txt says why each remaining line or branch
# cannot be reached; scripts/coverage.py prints the report and the verdict.
need_pkgs gcovr
cov=build/test-coverage
setup_build "$cov" -Dbench=disabled -Dbuildtype=debug -Db_coverage=true -Dc_args=-Dalways_inline=noinline
find "$cov" -name '*.gcda' -delete
rc=0
# At a quarter of the random cases (TMK_COVERAGE_SCALE): coverage needs the paths, and the fixed
# cases, ends and bad inputs hold them; at 0.25 the same lines and branches are covered as at full
# count (99.8 % and 96.0 %, the same 3 lines and 42 branches missed; 2026-12-17, Zen 3) with the tests taking about half as long.
TMK_TEST_SCALE="${TMK_COVERAGE_SCALE:-0.25}" meson_test "$cov" --timeout-multiplier 3 || rc=1
if [ "$(uname -m)" = x86_64 ]; then
  need_pkgs qemu-user
  for mp in $TMK_QEMU_PICKS; do
    check "coverage build: qemu -cpu ${mp%=*} picks ${mp##*=}" \
      picks "${mp##*=}" qemu-x86_64 -cpu "${mp%=*}" "$cov/tests/isa_probe" || rc=1
  done
fi

# The library's objects, but not those of an ISA this CPU cannot run; what is left out, and why.
dirs=("$cov"/libtmk.a.p "$cov"/libtmk.so.*.p "$cov"/libtmk_reference.a.p)
notes=()
for k in kernels/*.c; do
  isa=$(basename "$k" .c)
  if [ ! -d "$cov/libtmk_kernels_$isa.a.p" ]; then
    notes+=("$k, kernels/vec_$isa.h: not built for $(uname -m) (40-aarch64 runs every test on neon under qemu-aarch64)")
  elif cpu_runs "$isa"; then
    dirs+=("$cov/libtmk_kernels_$isa.a.p")
  else
    notes+=("$k, kernels/vec_$isa.h: this CPU cannot run $isa (/proc/cpuinfo), so its tests skip; a CPU that has it covers them")
  fi
done
notes+=("src/cpu.c's AArch64 and -Ddispatch=native code: compiled out here (#if), gcov sees no lines")
gcovr -r . --filter 'src/' --filter 'kernels/' --exclude-unreachable-branches \
  --json "$cov/coverage.json" "${dirs[@]}"
check "coverage of src/ and kernels/: >= 99 % of lines, >= 90 % of branches, a reason for each line not covered" \
  /usr/bin/python3 scripts/coverage.py "$cov/coverage.json" scripts/coverage-reasons.txt 99 90 "${notes[@]}" || rc=1
[ "$rc" -eq 0 ]
