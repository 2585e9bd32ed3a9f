#!/usr/bin/env bash
# Installs Debian's Eclipse Cyclone DDS 0.10 with its DDS Security plugins
# (libdds_security_auth/_ac/_crypto in libddsc0debian) and tools (ddsperf), for the SROS2
# interop test (tests/sros2.rs). Needs root (CI containers) or sudo; idempotent.
set -euo pipefail
pkgs=(libddsc0debian cyclonedds-dev cyclonedds-tools)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo -n"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
