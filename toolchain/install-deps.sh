#!/usr/bin/env bash
# Installs the Debian packages a twip build needs, skipping what is present.
# Usage: toolchain/install-deps.sh host|cross|all
# Idempotent and non-interactive; runs apt-get update only when something is missing.
set -euo pipefail

host_pkgs=(cmake g++ make pkg-config libeigen3-dev doctest-dev libtomlplusplus-dev
           libbenchmark-dev python3-matplotlib python3-numpy python3-pil
           libmujoco-dev)
cross_pkgs=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
            qemu-system-arm binutils-arm-none-eabi)

case "${1:-host}" in
  host) want=("${host_pkgs[@]}") ;;
  cross) want=("${cross_pkgs[@]}") ;;
  all) want=("${host_pkgs[@]}" "${cross_pkgs[@]}") ;;
  *) echo "install-deps.sh: unknown set '$1' (expected host, cross or all)" >&2; exit 2 ;;
esac

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: missing Debian packages (${missing[*]}); run as root or install them" >&2
  exit 1
fi
echo "install-deps.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
