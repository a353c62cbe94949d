#!/usr/bin/env bash
# Installs dampsel's build and test dependencies from Debian 12 packages.
# Idempotent: it calls apt-get only when something is missing. Run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev libnlopt-cxx-dev libsqlite3-dev sqlite3 libcli11-dev
  libslicot-dev liblapacke-dev liblapack-dev libblas-dev gfortran
  nlohmann-json3-dev libssl-dev libgtest-dev libgmock-dev libbenchmark-dev
  chromium  # the HTML report tests open the reports in headless Chromium
  clang libclang-rt-14-dev  # tools/fuzz.sh: libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: need root to install packages (run with sudo)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
