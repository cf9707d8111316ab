#!/usr/bin/env bash
# Installs RoadCast's build and test dependencies from Debian's packages, if any is missing, and
# the Debian packages named as arguments (the load test's OpenBLAS for PyTorch, say); then the npm
# packages the tests check RoadCast's outputs with (tests/node/package-lock.json) into
# tests/node/node_modules. Idempotent and non-interactive; needs root (or sudo) only when
# something must be installed. ROADCAST_NO_SETUP=1 installs nothing: what is missing is named and
# the caller goes on (a machine provisioned otherwise; the build then says what it lacks).
set -euo pipefail
node_dir="$(cd "$(dirname "$0")/../tests/node" && pwd)"

# The locked npm packages, unless node_modules already holds exactly them.
install_node_packages() {
  if [ -f "$node_dir/node_modules/.package-lock.json" ] && [ "$node_dir/node_modules/.package-lock.json" -nt "$node_dir/package-lock.json" ]; then
    return 0
  fi
  echo "setup-deps: npm packages for the tests into tests/node/node_modules"
  npm ci --prefix "$node_dir" --no-audit --no-fund --loglevel=error
}

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libspectra-dev
  libprotobuf-dev protobuf-compiler
  libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  libsystemd-dev zlib1g-dev libzstd-dev
  libpugixml-dev libgeographiclib-dev libboost-dev libyaml-cpp-dev
  libwebsocketpp-dev libasio-dev chromium fonts-liberation
  clang-14 libclang-rt-14-dev clang-format-14
  tcpdump iproute2 procps python3 python3-pyproj python3-torch python3-protobuf
  openssl libxml2-utils
  lintian debootstrap systemd-container help2man
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm from Debian unless a node with npm is there already (another packaging of it).
command -v node >/dev/null && command -v npm >/dev/null || missing+=(nodejs npm)
if [ "${ROADCAST_NO_SETUP:-0}" = 1 ]; then
  [ ${#missing[@]} -eq 0 ] || echo "setup-deps: ROADCAST_NO_SETUP=1, so not installing the missing ${missing[*]}" >&2
  exit 0
fi
if [ ${#missing[@]} -eq 0 ]; then
  install_node_packages
  exit 0
fi

echo "setup-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_node_packages
