#!/usr/bin/env bash
# Installs Debian's Slurm (slurmctld, slurmd, slurm-client), MUNGE and GNU parallel for the
# scale-out test (tests/slurm.rs). Needs root (CI containers) or sudo; idempotent. The
# packages' own services are not used: the test starts its own daemons with its own files.
set -euo pipefail
exec "$(dirname "$0")/../common/apt-install.sh" slurmctld slurmd slurm-client munge parallel
