#!/usr/bin/env bash
# tools/setup-deps.sh against a machine it is told about by stand-ins for dpkg-query, apt-get and
# npm (first on PATH, each logging its call): with every package there it installs nothing; with
# one missing it installs that one alone; under ROADCAST_NO_SETUP=1 it installs nothing and names
# the missing package.
#   setup_deps_test.sh SOURCE_DIR
set -u
root=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
# dpkg-query -W -f=... PACKAGE: installed unless PACKAGE is in $work/missing.
cat > "$work/bin/dpkg-query" <<'STUB'
#!/usr/bin/env bash
p=${!#}
grep -qx "$p" "$STAND_IN/missing" 2>/dev/null && exit 1
printf 'install ok installed'
STUB
printf '#!/usr/bin/env bash\necho "apt-get $*" >> "$STAND_IN/calls"\n' > "$work/bin/apt-get"
printf '#!/usr/bin/env bash\necho "npm $*" >> "$STAND_IN/calls"\n' > "$work/bin/npm"
printf '#!/usr/bin/env bash\nexec "$@"\n' > "$work/bin/sudo"
printf '#!/usr/bin/env bash\nexit 0\n' > "$work/bin/node"
chmod +x "$work/bin/"*
export STAND_IN=$work PATH="$work/bin:$PATH"
fail=0
run() {  # run NAME [VAR=VALUE ...]: setup-deps' stderr into $work/NAME.err, calls into $work/calls
  local name=$1; shift
  : > "$work/calls"
  env "$@" "$root/tools/setup-deps.sh" > "$work/$name.out" 2> "$work/$name.err" || { echo "$name: setup-deps failed"; cat "$work/$name.err"; fail=1; }
}

: > "$work/missing"
run complete
grep -q "apt-get" "$work/calls" && { echo "all there, yet apt-get ran: $(cat "$work/calls")"; fail=1; }

echo libspectra-dev > "$work/missing"
run one_missing
grep -q "apt-get install .*libspectra-dev" "$work/calls" || { echo "libspectra-dev missing, not installed: $(cat "$work/calls")"; fail=1; }
grep "apt-get install" "$work/calls" | grep -q "libeigen3-dev" && { echo "installed what was there: $(cat "$work/calls")"; fail=1; }

run told_not ROADCAST_NO_SETUP=1
[ -s "$work/calls" ] && { echo "ROADCAST_NO_SETUP=1, yet it ran: $(cat "$work/calls")"; fail=1; }
grep -q "libspectra-dev" "$work/told_not.err" || { echo "ROADCAST_NO_SETUP=1 did not name what is missing: $(cat "$work/told_not.err")"; fail=1; }

[ $fail -eq 0 ] && echo "setup-deps installs only what is missing, and nothing under ROADCAST_NO_SETUP=1"
exit $fail
