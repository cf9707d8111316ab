#!/usr/bin/env bash
# The Debian package as a user meets it. Builds it from this build tree (cpack -G DEB), checks it
# with lintian (no error), reads its control data (conffiles, maintainer scripts, the units, the
# dependencies dpkg-shlibdeps found), then in a clean Debian 12 root made by debootstrap and booted
# by systemd-nspawn (systemd as its PID 1, a network namespace of its own: nothing it does leaves
# it): installs the package with apt, starts roadcast.target, sees forecasts from a replay with the
# package's own roadcast-replay and roadcast-echo, scores the units' sandbox (systemd-analyze
# security, at most 3.0 for each), kills a service ten times in a row and finds it running, sees forecasts
# over shared memory in the sandbox, upgrades the package (the running services restarted), stops the target, runs the discovery server's
# unit (with fastdds-tools, which the package suggests), purges the package, and finds
# nothing left behind (every file of the root compared before and after; the roadcast user gone,
# no file its uid owned).
# Needs root, debootstrap, systemd-nspawn and Debian's mirror: for the root once (kept in the build
# tree as a tarball) and for the package's dependencies each run. ROADCAST_KEEP_PACKAGE_TEST=1 keeps
# the work folder (the booted root's /result says every step). Usage: package_test.sh BUILD_DIR
set -euo pipefail
build=$1
[ "$(id -u)" -eq 0 ] || { echo "needs root (debootstrap, systemd-nspawn)"; exit 77; }
for tool in cpack lintian debootstrap systemd-nspawn dpkg-deb; do
  command -v "$tool" >/dev/null || { echo "$tool is missing (tools/setup-deps.sh installs it)"; exit 1; }
done
work=$(mktemp -d /tmp/roadcast-package.XXXXXX)
trap '[ -n "${ROADCAST_KEEP_PACKAGE_TEST:-}" ] || rm -rf "$work"' EXIT
fail=0

echo "== the package"
cpack -G DEB -B "$work/out" --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/out/roadcast_*.deb)
echo "built $(basename "$deb"), $(du -h "$deb" | cut -f1)"
lintian --tag-display-limit 0 "$deb" >"$work/lintian.txt" 2>&1 || true
errors=$(grep -c '^E:' "$work/lintian.txt" || true)
warnings=$(grep -c '^W:' "$work/lintian.txt" || true)
echo "[ measured ] lintian: $errors errors, $warnings warnings ($(grep '^W:' "$work/lintian.txt" | awk '{print $3}' | sort | uniq -c | tr -s ' ' | paste -sd, -))"
[ "$errors" -eq 0 ] || { grep '^E:' "$work/lintian.txt"; fail=1; }

mkdir "$work/control" "$work/files"
dpkg-deb -e "$deb" "$work/control"
dpkg-deb -x "$deb" "$work/files"
etc_files=$(cd "$work/files" && find etc -type f | sed 's|^|/|' | sort)
[ -n "$etc_files" ] && [ "$etc_files" = "$(sort "$work/control/conffiles")" ] || {
  echo "the conffiles are not the files in /etc:"; echo "$etc_files"; echo "--"; cat "$work/control/conffiles"; fail=1; }
for script in postinst prerm postrm; do [ -x "$work/control/$script" ] || { echo "no $script"; fail=1; }; done
unit="$work/files/lib/systemd/system/roadcast-service@.service"
grep -qx 'ExecStart=/usr/bin/roadcast-%i --domain ${ROADCAST_DOMAIN} --config /etc/roadcast/%i.pbtxt' "$unit" || {
  echo "the unit does not start the packaged program:"; grep ExecStart "$unit"; fail=1; }
[ -f "$work/files/lib/systemd/system/roadcast.target" ] || { echo "no roadcast.target"; fail=1; }
for name in roadcast-service@.service roadcast-discovery-server.service; do
  cmp -s "$work/files/lib/systemd/system/$name.d/roadcast-sandbox.conf" "$(dirname "$0")/../../deploy/systemd/roadcast-sandbox.conf" ||
    { echo "$name has no sandbox drop-in"; fail=1; }
done
discovery_unit="$work/files/lib/systemd/system/roadcast-discovery-server.service"
grep -q '^ExecStart=/usr/bin/fast-discovery-server .* -b -x ${ROADCAST_DISCOVERY_PROFILE}$' "$discovery_unit" &&
  grep -qx 'Environment=ROADCAST_DISCOVERY_PROFILE=/usr/share/roadcast/dds/roadcast-discovery-server-loopback.xml' "$discovery_unit" ||
  { echo "no discovery server unit that keeps its backup on the packaged loopback profile"; fail=1; }
[[ "$(dpkg-deb -f "$deb" Suggests)" == *fastdds-tools* ]] || { echo "the package does not suggest fastdds-tools"; fail=1; }
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for d in adduser libfastrtps2.9 libprotobuf32 libc6; do
  [[ "$depends" == *"$d"* ]] || { echo "Depends lacks $d"; fail=1; }
done

echo "== a clean Debian 12 root"
root_tar="$build/package-test-root.tar"
if [ ! -f "$root_tar" ]; then
  echo "debootstrap (once; kept as $root_tar)"
  debootstrap --variant=minbase --include=systemd,systemd-sysv,dbus,adduser bookworm "$work/seed" http://deb.debian.org/debian \
    >"$work/debootstrap.log" 2>&1 || { tail -20 "$work/debootstrap.log"; exit 1; }
  tar -C "$work/seed" -cf "$root_tar.part" . && mv "$root_tar.part" "$root_tar"
  rm -rf "$work/seed"
fi
root="$work/root"
mkdir "$root" && tar -C "$root" -xf "$root_tar"
# The package's dependencies fetched into the root's apt cache while the host's network is there,
# so that apt installs it inside the booted root, offline, as on a vehicle with a local mirror.
cp "$deb" "$root/roadcast.deb"
chroot "$root" apt-get update -qq >"$work/apt.log" 2>&1 || { cat "$work/apt.log"; exit 1; }
chroot "$root" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --download-only --no-install-recommends /roadcast.deb fastdds-tools \
  >>"$work/apt.log" 2>&1 || { cat "$work/apt.log"; exit 1; }

# What the booted root runs: every step's outcome as a line of /result, then power off.
cat >"$root/package-steps.sh" <<'STEPS'
#!/bin/sh
exec >/result 2>&1
set -x
snapshot() {  # every file and link of the root but the volatile and bookkeeping ones
  find / -xdev \( -path /proc -o -path /sys -o -path /dev -o -path /run -o -path /tmp -o -path /var/tmp \
    -o -path /var/log -o -path /var/cache -o -path /var/lib/apt -o -path /var/lib/dpkg -o -path /var/lib/systemd \
    -o -path /var/backups -o -path /result -o -path /roadcast.deb -o -path /package-steps.sh -o -path /etc/ld.so.cache \) -prune \
    -o \( -type f -o -type l -o -type d \) -print | sort
}
step() { if "$@"; then echo "STEP ok: $*"; else echo "STEP FAILED: $*"; fi; }
# Whether a process whose command line matches the pattern runs (from /proc: the root has no ps).
# (The loop in a shell of its own, which set -x does not trace.)
running() { sh -c 'for c in /proc/[0-9]*/cmdline; do tr "\\0" " " <"$c" 2>/dev/null; echo; done' | grep -q -- "$1"; }
not_running() { ! running "$1"; }
snapshot >/tmp/before
# dpkg first, then apt for its dependencies (from the cache, offline), installed as automatic ones
# that the purge's --autoremove takes away again.
dpkg -i /roadcast.deb
step env DEBIAN_FRONTEND=noninteractive apt-get install -f -y -q --no-install-recommends --no-download
step sh -c "dpkg-query -W -f='\${Status}' roadcast | grep -qx 'install ok installed'"
step getent passwd roadcast
# The snapshot sees what an install adds (the comparison after the purge is not blind).
snapshot >/tmp/installed
echo "INSTALLED $(comm -13 /tmp/before /tmp/installed | grep -c '^/usr/bin/roadcast-')"
step systemctl start roadcast.target
for s in graph trajectory spectral behavior; do step systemctl is-active --quiet "roadcast-service@$s.service"; done
/usr/bin/roadcast-echo rc/trajectory_forecast --timeout 60 --count 5 >/tmp/echo.txt &
echo_pid=$!
/usr/bin/roadcast-replay --synthetic --agents 20 --loop --rate 10 --wait-subscribers 3 --log-level warn &
replay_pid=$!
step wait $echo_pid
kill $replay_pid; wait $replay_pid
echo "FORECASTS $(grep -v liveliness /tmp/echo.txt | grep -c rc/trajectory_forecast)"
# The sandbox as systemd scores it on the running unit.
echo "SECURITY $(systemd-analyze security roadcast-service@graph.service 2>&1 | sed -n 's/.*Overall exposure level for [^:]*: //p')"
# Ten failures in a row (SIGKILL as soon as each start runs): never given up on, running after.
main_pid() { systemctl show -p MainPID --value roadcast-service@graph.service; }
kill_ten() {
  for n in 1 2 3 4 5 6 7 8 9 10; do
    pid=$(main_pid)
    [ "$pid" -gt 0 ] || return 1
    kill -KILL "$pid"
    for _ in $(seq 100); do p=$(main_pid); [ "$p" -gt 0 ] && [ "$p" != "$pid" ] && break; sleep 0.1; done
  done
  for _ in $(seq 100); do systemctl is-active --quiet roadcast-service@graph.service && return 0; sleep 0.1; done
  return 1
}
step kill_ten
# The memory bound the unit sets reaches systemd (1 GiB: the kernel kills the service past it).
step sh -c "[ \$(systemctl show -p MemoryMax --value roadcast-service@graph.service) = 1073741824 ]"
echo "RESTARTS $(systemctl show -p NRestarts --value roadcast-service@graph.service)"
# Over shared memory (the packaged profile, by a drop-in): /dev/shm works in the sandbox. The echo
# runs as the services' user (a reader writes into the writers' segments). Fast DDS gives its
# segments mode 0644 whatever the umask: the modes are printed.
mkdir -p /run/systemd/system/roadcast-service@.service.d
printf '[Service]\nEnvironment=ROADCAST_DDS_PROFILE=/usr/share/roadcast/dds/roadcast-shm.xml\n' \
  >/run/systemd/system/roadcast-service@.service.d/shm.conf
systemctl daemon-reload
step systemctl restart roadcast.target
shm=/usr/share/roadcast/dds/roadcast-shm.xml
runuser -u roadcast -- /usr/bin/roadcast-echo rc/trajectory_forecast --dds-profile $shm --timeout 60 --count 5 >/tmp/echo-shm.txt &
echo_pid=$!
runuser -u roadcast -- /usr/bin/roadcast-replay --dds-profile $shm --synthetic --agents 20 --loop --rate 10 --wait-subscribers 3 --log-level warn &
replay_pid=$!
step wait $echo_pid
kill $replay_pid; wait $replay_pid
echo "SHM_FORECASTS $(grep -v liveliness /tmp/echo-shm.txt | grep -c rc/trajectory_forecast)"
step sh -c "find /dev/shm -user roadcast | grep -q ."
echo "SHM_MODES $(find /dev/shm -user roadcast -printf '%m\n' | sort | uniq -c | tr -s ' ' | paste -sd, -)"
rm -r /run/systemd/system/roadcast-service@.service.d
systemctl daemon-reload
step systemctl restart roadcast.target
# An upgrade (the same package again: configure with a version replaced) restarts what runs.
before_upgrade=$(main_pid)
step dpkg -i /roadcast.deb
step sh -c "systemctl is-active --quiet roadcast-service@graph.service && [ \$(systemctl show -p MainPID --value roadcast-service@graph.service) != $before_upgrade ]"
step systemctl stop roadcast.target
for s in graph trajectory spectral behavior; do step sh -c "! systemctl is-active --quiet roadcast-service@$s.service"; done
journalctl -u 'roadcast-service@*' --no-pager | tail -20
# The discovery server's unit, with the program it suggests: it runs as roadcast, listens on
# loopback alone (127.0.0.1:11811 is 0100007F:2E23 in /proc/net/udp; without the packaged
# profile's whitelist it would be 00000000:2E23, every address) and keeps its backup in its state
# directory; the purge stops it (prerm) and takes the directory away (postrm).
step env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends --no-download fastdds-tools
step systemctl start roadcast-discovery-server
sleep 2
step systemctl is-active --quiet roadcast-discovery-server
echo "DISCOVERY_SECURITY $(systemd-analyze security roadcast-discovery-server.service 2>&1 | sed -n 's/.*Overall exposure level for [^:]*: //p')"
step grep -q ' 0100007F:2E23 ' /proc/net/udp
step sh -c "! grep -q ' 00000000:2E23 ' /proc/net/udp"
step sh -c "stat -c %U /var/lib/roadcast-discovery/server-*.json | grep -qx roadcast"
step sh -c "stat -c %U /proc/\$(systemctl show -p MainPID --value roadcast-discovery-server) | grep -qx roadcast"
step running '^/usr/bin/fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 -b -x /usr/share/roadcast/dds/roadcast-discovery-server-loopback.xml'
roadcast_uid=$(id -u roadcast)
step env DEBIAN_FRONTEND=noninteractive apt-get purge -y -q --autoremove roadcast fastdds-tools
# Nothing the removed user owned is left for the next user given its uid.
step sh -c "! find / /dev/shm -xdev -uid $roadcast_uid | grep ."
step not_running '^/usr/bin/fast-discovery-server'
step sh -c "! getent passwd roadcast"
step not_running '^/usr/bin/roadcast-'
snapshot >/tmp/after
set +x
echo "LEFT BEHIND:"; comm -13 /tmp/before /tmp/after
echo "GONE:"; comm -23 /tmp/before /tmp/after
echo "END"
systemctl poweroff
STEPS
chmod +x "$root/package-steps.sh"
cat >"$root/etc/systemd/system/package-steps.service" <<'UNIT'
[Unit]
Description=RoadCast's package test steps
After=multi-user.target
[Service]
Type=oneshot
ExecStart=/package-steps.sh
[Install]
WantedBy=multi-user.target
UNIT
ln -s /etc/systemd/system/package-steps.service "$root/etc/systemd/system/multi-user.target.wants/package-steps.service"

echo "== booted (systemd-nspawn)"
timeout 300 systemd-nspawn --quiet --boot --register=no --keep-unit --private-network --directory "$root" --machine "roadcast-package-$$" \
  >"$work/boot.log" 2>&1 </dev/null || { echo "the root did not boot and power off in 300 s:"; tail -30 "$work/boot.log"; fail=1; }
[ -f "$root/result" ] || { echo "no result from the booted root:"; tail -30 "$work/boot.log"; exit 1; }
grep -E '^(STEP|FORECASTS|SHM_FORECASTS|SHM_MODES|INSTALLED|SECURITY|DISCOVERY_SECURITY|RESTARTS)' "$root/result"
installed=$(sed -n 's/^INSTALLED //p' "$root/result")
# Every program deploy/CMakeLists.txt installs (its `programs` list).
programs=$(sed -n '/^set(programs/,/)$/p' "$(dirname "$0")/../../deploy/CMakeLists.txt" | grep -c '"roadcast-')
[ "${installed:-0}" -eq "$programs" ] || { echo "the root's snapshot saw ${installed:-no} of the $programs programs the install added"; fail=1; }
if grep -q '^STEP FAILED' "$root/result" || ! grep -q '^END' "$root/result"; then cat "$root/result"; fail=1; fi
forecasts=$(sed -n 's/^FORECASTS //p' "$root/result")
echo "[ measured ] $forecasts forecasts from the packaged services in the booted root"
[ "${forecasts:-0}" -ge 5 ] || fail=1
shm_forecasts=$(sed -n 's/^SHM_FORECASTS //p' "$root/result")
[ "${shm_forecasts:-0}" -ge 5 ] || { echo "no forecasts over shared memory in the sandbox"; fail=1; }
for unit in SECURITY:roadcast-service@graph DISCOVERY_SECURITY:roadcast-discovery-server; do
  security=$(sed -n "s/^${unit%%:*} //p" "$root/result")
  echo "[ measured ] systemd-analyze security ${unit#*:}.service: $security"
  awk -v s="${security%% *}" 'BEGIN { exit !(s != "" && s + 0 <= 3.0) }' || { echo "${unit#*:}'s exposure is above 3.0"; fail=1; }
done
restarts=$(sed -n 's/^RESTARTS //p' "$root/result")
[ "${restarts:-0}" -ge 10 ] || { echo "the unit restarted ${restarts:-0} times of the 10 failures"; fail=1; }
left=$(sed -n '/^LEFT BEHIND:/,/^GONE:/p' "$root/result" | sed '1d;$d')
gone=$(sed -n '/^GONE:/,/^END/p' "$root/result" | sed '1d;$d')
[ -z "$left" ] || { echo "left behind after the purge:"; echo "$left"; fail=1; }
[ -z "$gone" ] || { echo "gone from the root after the purge (it was there before the install):"; echo "$gone"; fail=1; }
exit $fail
