#!/usr/bin/env bash
# Installs Debian's Slurm (slurmctld, slurmd, slurm-client), MUNGE and GNU parallel for the
# scale-out test (tests/slurm.rs). Needs root (CI containers) or sudo; idempotent. The
# packages' own services are not used: the test starts its own daemons with its own files.
set -euo pipefail
pkgs=(slurmctld slurmd slurm-client munge parallel)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo -n"
$sudo apt-get -o DPkg::Lock::Timeout=300 update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get -o DPkg::Lock::Timeout=300 install -y -qq \
  --no-install-recommends "${missing[@]}"
