#!/usr/bin/env bash
# Installs the given Debian packages that are not installed yet, for the tests that need
# system packages (tests/slurm/setup.sh, tests/sros2/setup-cyclone.sh). Needs root (CI
# containers) or sudo; idempotent: nothing to do when every package is there. Waits for a
# held dpkg lock (another test installing at the same time) rather than failing.
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: apt-install.sh PACKAGE..." >&2; exit 2; }
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo -n"
lock=(-o DPkg::Lock::Timeout=300)
$sudo apt-get "${lock[@]}" update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get "${lock[@]}" install -y -qq \
  --no-install-recommends "${missing[@]}"
