# 35-mca -- the kernels' codegen held to a model: llvm-mca 19's cycles per sample of every kernel loop against scripts/mca-baseline.txt.
# Fails when a loop models more than 10 % slower than the table (a spill, a register copy, a load
# that no longer folds) or can no longer be found; names loops more than 10 % faster. After a kernel
# change that should stand, `bash scripts/mca.sh --update` rewrites the table (commit it with the
# change). Deterministic: a static model of the objects, no timing. x86-64 hosts only (the x86
# kernels are built natively, the neon ones with the AArch64 cross toolchain).
if [ "$(uname -m)" != x86_64 ]; then
  echo "not an x86-64 host: the model report builds the x86 kernels natively"
  return 0
fi
check "llvm-mca model of every kernel loop within 10 % of scripts/mca-baseline.txt" bash scripts/mca.sh --check
