#!/usr/bin/env bash
# Installs Debian's Eclipse Cyclone DDS 0.10 with its DDS Security plugins
# (libdds_security_auth/_ac/_crypto in libddsc0debian) and tools (ddsperf), for the SROS2
# interop test (tests/sros2.rs). Needs root (CI containers) or sudo; idempotent.
set -euo pipefail
exec "$(dirname "$0")/../common/apt-install.sh" libddsc0debian cyclonedds-dev cyclonedds-tools
