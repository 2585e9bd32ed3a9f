#!/usr/bin/env bash
# A secured Eclipse Cyclone DDS 0.10 participant (Debian's `ddsperf sub`, with the DDS
# Security plugins of libddsc0debian: tests/sros2/setup-cyclone.sh) in the enclave ENCLAVE
# of KEYSTORE (made here by keystore.sh), on domain DOMAIN for SECONDS s, Cyclone's trace at
# `finest` in TRACE (docs/security.md, "Cyclone DDS 0.10 and RustDDS"):
#
#   tests/sros2/cyclone-peer.sh KEYSTORE ENCLAVE DOMAIN SECONDS TRACE [true|false]
#
# The last argument is Cyclone's Authentication/IncludeOptionalFields (default false, as
# Cyclone): with true its HandshakeReply also carries hash_c1 and dh1.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
ks=$1 enclave=$2 domain=$3 secs=$4 trace=$5 optional=${6:-false}
bash "$here/keystore.sh" "$ks" "$enclave" >/dev/null 2>&1
ks=$(cd "$ks" && pwd)
d="$ks/enclaves/${enclave#/}"
# ddsperf's topics are in partitions, which SROS2's permissions do not name: grant them.
sed -i -e 's#<topic>\*</topic></topics></publish>#<topic>*</topic></topics><partitions><partition>*</partition></partitions></publish>#' \
  -e 's#<topic>\*</topic></topics></subscribe>#<topic>*</topic></topics><partitions><partition>*</partition></partitions></subscribe>#' \
  "$d/permissions.xml"
openssl smime -sign -text -in "$d/permissions.xml" -out "$d/permissions.p7s" \
  -signer "$ks/public/ca.cert.pem" -inkey "$ks/private/ca.key.pem"
sed -e "s#@ENCLAVE@#$d#g" -e "s#@TRACE@#$trace#" -e "s#@OPTIONAL@#$optional#" \
  "$here/cyclone-secure.xml.in" > "$d/cyclone.xml"
CYCLONEDDS_URI="file://$d/cyclone.xml" timeout "$((secs + 5))" ddsperf -i "$domain" -D "$secs" sub >/dev/null 2>&1 || true
