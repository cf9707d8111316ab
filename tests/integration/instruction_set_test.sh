#!/usr/bin/env bash
# The programs use no instruction beyond the target they were built for: a default x86-64 build
# (x86-64-v3: AVX2 and FMA) runs on any such vehicle computer, so none of its code may touch an
# AVX-512 register (zmm, or a k mask), which this machine would run but an AVX2 one would die of
# (SIGILL). Only the programs' own code is checked: the shared libraries they load choose their
# instructions at run time. Usage: instruction_set_test.sh TARGET_ARCH PROGRAM...
set -euo pipefail
arch=$1; shift
case "$arch" in
  x86-64|x86-64-v2|x86-64-v3) ;;
  *) echo "built for '$arch': nothing to check beyond it"; exit 77 ;;
esac
command -v objdump >/dev/null || { echo "objdump (binutils) is missing"; exit 1; }
fail=0
for p in "$@"; do
  n=$(objdump -d --no-show-raw-insn "$p" | grep -cE '%zmm[0-9]|%k[0-7]\b' || true)
  echo "[ measured ] $(basename "$p"): $n AVX-512 instructions"
  [ "$n" -eq 0 ] || { echo "$p uses AVX-512 in a build for $arch:"; objdump -d --no-show-raw-insn "$p" | grep -m5 -E '%zmm[0-9]|%k[0-7]\b'; fail=1; }
done
exit $fail
