# 35-mca -- the kernels' codegen held to a model: llvm-mca 19's cycles per sample of every kernel loop against scripts/mca-baseline.txt.
# after: 10-native 40-aarch64 (their kernel objects: 40-aarch64 builds build/test-aarch64 whole)
# Fails when a loop models more than 10 % slower than the table (a spill, a register copy, a load
# that no longer folds) or can no longer be found; names loops more than 10 % faster. After a kernel
# change that should stand, `bash scripts/mca.sh --update` rewrites the table (commit it with the
# change). Deterministic: a static model of the objects, no timing. x86-64 hosts only (the x86
# kernels are built natively, the neon ones with the AArch64 cross toolchain).
if [ "$(uname -m)" != x86_64 ]; then
  echo "not an x86-64 host: the model report builds the x86 kernels natively"
  return 0
fi
# The kernel objects of 10-native's tree and of 40-aarch64's plain one (configured here with its
# arguments when this stage runs first, built only as far as the kernels; 40-aarch64 builds the
# rest): release builds of the same files with the same flags, so the same objects byte for byte
# as mca.sh's own library-only trees (build/insn, build/insn-aarch64), which the test command then
# need not build.
need_pkgs "${TMK_AARCH64_PKGS[@]}"
native_build
setup_build build/test-aarch64 "${TMK_AARCH64_ARGS[@]}" -- libtmk_kernels_scalar.a libtmk_kernels_neon.a
check "llvm-mca model of every kernel loop within 10 % of scripts/mca-baseline.txt" \
  env TMK_INSN_BUILD=build/test-native TMK_INSN_BUILD_ARM=build/test-aarch64 TMK_INSN_CONFIGURED=1 bash scripts/mca.sh --check
