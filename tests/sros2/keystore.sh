#!/usr/bin/env bash
# Creates an SROS2 keystore with openssl, in the layout of `ros2 security create_keystore`
# and `ros2 security create_enclave` (docs/security.md), for machines without ROS 2:
#
#   tests/sros2/keystore.sh KEYSTORE ENCLAVE [ENCLAVE ...]     e.g. /reflex_nav /reflex_sim
#
# One CA (ECDSA P-256) is both the identity and the permissions CA, as SROS2 makes it.
# Governance is SROS2's default, strict: no unauthenticated participants, join access
# control, discovery and liveliness encrypted, RTPS signed, and for every topic read/write
# access control with metadata and data encrypted. Each enclave may publish and subscribe
# to every topic on every domain (SROS2's permissions without a policy file).
set -euo pipefail
ks=$1; shift
[ $# -ge 1 ] || { echo "usage: $0 KEYSTORE ENCLAVE..." >&2; exit 2; }
mkdir -p "$ks/public" "$ks/private" "$ks/enclaves"
ks=$(cd "$ks" && pwd)
if [ ! -f "$ks/private/ca.key.pem" ]; then
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$ks/private/ca.key.pem"
  openssl req -x509 -new -key "$ks/private/ca.key.pem" -sha256 -days 3650 \
    -subj "/CN=sros2testCA" -out "$ks/public/ca.cert.pem" 2>/dev/null
  for r in identity permissions; do
    ln -sf ca.cert.pem "$ks/public/${r}_ca.cert.pem"
    ln -sf ca.key.pem "$ks/private/${r}_ca.key.pem"
  done
  cat > "$ks/enclaves/governance.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
  openssl smime -sign -text -in "$ks/enclaves/governance.xml" -out "$ks/enclaves/governance.p7s" \
    -signer "$ks/public/ca.cert.pem" -inkey "$ks/private/ca.key.pem"
fi
for enclave in "$@"; do
  case $enclave in /*) ;; *) echo "enclave $enclave: must start with /" >&2; exit 2 ;; esac
  d="$ks/enclaves/${enclave#/}"
  mkdir -p "$d"
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$d/key.pem"
  # `/` inside a -subj value is escaped.
  openssl req -new -key "$d/key.pem" -subj "/CN=${enclave//\//\\/}" -out "$d/req.pem"
  openssl x509 -req -in "$d/req.pem" -CA "$ks/public/ca.cert.pem" -CAkey "$ks/private/ca.key.pem" \
    -sha256 -days 3650 -set_serial "0x$(openssl rand -hex 8)" -out "$d/cert.pem"
  rm -f "$d/req.pem"
  cp "$ks/public/ca.cert.pem" "$d/identity_ca.cert.pem"
  cp "$ks/public/ca.cert.pem" "$d/permissions_ca.cert.pem"
  cp "$ks/enclaves/governance.p7s" "$d/governance.p7s"
  cat > "$d/permissions.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$enclave">
      <subject_name>CN=$enclave</subject_name>
      <validity><not_before>2020-01-01T00:00:00</not_before><not_after>2099-01-01T00:00:00</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish><topics><topic>*</topic></topics></publish>
        <subscribe><topics><topic>*</topic></topics></subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  openssl smime -sign -text -in "$d/permissions.xml" -out "$d/permissions.p7s" \
    -signer "$ks/public/ca.cert.pem" -inkey "$ks/private/ca.key.pem"
done
