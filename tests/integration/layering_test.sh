#!/usr/bin/env bash
# lib/'s layers as written down: lib/CMakeLists.txt defines the modules bottom up, and each module's
# sources include only modules defined before it; only lib/dds includes Fast DDS (or the types
# fastddsgen makes); every folder of lib/ is a module; the README's layout lists lib/'s folders in
# the same order. Each breach is named by file and line.
#   layering_test.sh SOURCE_DIR
set -u
root=$(cd "$1" && pwd)
lib=$root/lib
mapfile -t order < <(sed -n 's/^roadcast_module(\([a-z_]*\)[ )].*/\1/p' "$lib/CMakeLists.txt")
[ ${#order[@]} -gt 10 ] || { echo "cannot read the modules of $lib/CMakeLists.txt"; exit 1; }
failures=0
fail() { echo "$1"; failures=$((failures + 1)); }

declare -A rank
for i in "${!order[@]}"; do rank[${order[$i]}]=$i; done
for folder in "$lib"/*/; do
  name=$(basename "$folder")
  [ -n "${rank[$name]+set}" ] || fail "lib/$name/ is no module of lib/CMakeLists.txt"
done

for module in "${order[@]}"; do
  for file in "$lib/$module"/*.h "$lib/$module"/*.cc; do
    [ -e "$file" ] || continue
    relative=${file#"$root"/}
    while IFS=: read -r line include; do
      used=${include%%/*}
      if [ -n "${rank[$used]+set}" ] && [ "$used" != "$module" ] && [ "${rank[$used]}" -gt "${rank[$module]}" ]; then
        fail "$relative:$line: $module includes $include, of $used, which lib/CMakeLists.txt defines after it"
      fi
    done < <(grep -n '^#include "' "$file" | sed 's/^\([0-9]*\):#include "\([^"]*\)".*/\1:\2/')
    if [ "$module" != dds ]; then
      while IFS=: read -r line text; do
        fail "$relative:$line: only lib/dds includes Fast DDS: $text"
      done < <(grep -nE '^#include [<"](fastdds|fastrtps|fastcdr|roadcast_dds)/' "$file")
    fi
  done
done

mapfile -t listed < <(sed -n '/^## Layout/,/^## /s|^lib/\([a-z_]*\)/ .*|\1|p' "$root/README.md")
[ "${listed[*]}" = "${order[*]}" ] ||
  fail "README.md's layout lists lib/ as (${listed[*]}), lib/CMakeLists.txt defines (${order[*]})"

if [ $failures -gt 0 ]; then
  echo "$failures breaches of lib/'s layers"
  exit 1
fi
echo "lib/'s ${#order[@]} modules, each including only those below it: ${order[*]}"
