#!/usr/bin/env bash
# Formats RoadCast's C++ sources in place by .clang-format, with Debian 12's clang-format (14:
# another version formats a few constructs differently). --check changes nothing and fails,
# naming each file and line, when a file is not formatted (a ctest runs it).
#   tools/format.sh [--check]
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
clang_format=$(command -v clang-format-14 || true)
[ -n "$clang_format" ] || { echo "clang-format-14 is missing: tools/setup-deps.sh installs it"; exit 1; }
cd "$root"
mapfile -t files < <(find cmake fuzz idl lib services tests tools -name '*.cc' -o -name '*.h' | sort)
if [ "${1:-}" = --check ]; then
  exec "$clang_format" --dry-run -Werror "${files[@]}"
fi
"$clang_format" -i "${files[@]}"
echo "formatted ${#files[@]} files"
