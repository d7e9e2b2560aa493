#!/bin/bash
# mca.sh -- the llvm-mca model report of every kernel loop (scripts/mca.py), and its check against scripts/mca-baseline.txt.
#
#   bash scripts/mca.sh             the report (a static model, labelled with its LLVM version)
#   bash scripts/mca.sh --check     the report, then fails when a loop models > 10 % slower than the table
#   bash scripts/mca.sh --update    rewrites scripts/mca-baseline.txt from this build
#   bash scripts/mca.sh --readme    only the README's summary table
# Installs what is missing (llvm-19 for llvm-mca-19, and what scripts/kernel-objects.sh needs) and
# builds the kernel objects in the directories insn-count.sh uses (TMK_INSN_BUILD, TMK_INSN_BUILD_ARM).
set -euo pipefail
. "$(dirname "$0")/lib.sh"
. "$(dirname "$0")/kernel-objects.sh"
cd "$TMK_ROOT"
kernel_objects llvm-19
exec /usr/bin/python3 scripts/mca.py "$@" "$KO_BUILD" "$KO_BUILD_ARM"
