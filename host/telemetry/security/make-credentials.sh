#!/usr/bin/env bash
# Makes the DDS Security credentials of remote teaching (docs/telemetry.md, "Remote teaching") into OUT_DIR:
#
#   ca.pem, ca.key                      one CA, both the identity CA and the permissions CA
#   robot.pem, robot.key                the robot's identity (subject CN=leash robot)
#   teacher.pem, teacher.key            the teaching host's identity (subject CN=leash teacher)
#   governance.xml -> governance.p7s    what the domain protects, signed by the CA
#   permissions-robot.xml -> .p7s       the robot may subscribe to rt/leash/remote_joy, nothing else
#   permissions-teacher.xml -> .p7s     the teacher may publish rt/leash/remote_joy, nothing else
#
# Usage: make-credentials.sh OUT_DIR [DAYS]    (DAYS: validity of certificates and permissions, default 365)
#
# Every run makes a new CA: credentials from two runs do not trust each other (the tests rely on that). The
# private keys stay in OUT_DIR (mode 600); never commit them. Cyclone DDS reads the signed files (.p7s): S/MIME,
# as `openssl smime -sign -text` writes them.
set -euo pipefail

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: $0 OUT_DIR [DAYS]" >&2
  exit 2
fi
out=$1
days=${2:-365}
topic=rt/leash/remote_joy
command -v openssl >/dev/null || { echo "make-credentials: openssl not found (scripts/setup.sh installs it)" >&2; exit 1; }

mkdir -p "$out"
umask 077
cd "$out"

# ECDSA P-256: Cyclone's authentication plugin takes it (and RSA 2048); its handshake signatures are cheaper.
new_key() { openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$1"; }

new_key ca.key
openssl req -x509 -new -key ca.key -sha256 -days "$days" -subj "/O=leash/CN=leash CA $(date -u +%Y%m%dT%H%M%S)-$$" \
  -out ca.pem

# subject names, as the permissions files spell them (Cyclone compares the attributes, not the order)
declare -A subject=([robot]="O=leash,CN=leash robot" [teacher]="O=leash,CN=leash teacher")
for who in robot teacher; do
  new_key "$who.key"
  openssl req -new -key "$who.key" -sha256 -subj "/O=leash/CN=leash $who" -out "$who.csr"
  openssl x509 -req -in "$who.csr" -CA ca.pem -CAkey ca.key -CAcreateserial -sha256 -days "$days" \
    -extfile <(printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature\n') \
    -out "$who.pem"
  rm "$who.csr"
done
rm -f ca.srl

# Every domain id Cyclone's access control takes (0-230): the domain is a run-time option (--domain-id), the
# protection is the same in each.
domains='<domains><id_range><min>0</min><max>230</max></id_range></domains>'

# No unauthenticated participant may join; discovery and liveliness of protected topics are encrypted; the
# teaching topic needs read and write permission and its samples are encrypted (data and submessages).
cat > governance.xml <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      $domains
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>$topic</topic_expression>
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
EOF

# Permissions are valid from yesterday (clocks of robot and host may differ a little) for DAYS days.
not_before=$(date -u -d 'yesterday' +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)
permissions() {  # who, publish|subscribe
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="leash_$1">
      <subject_name>${subject[$1]}</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        $domains
        <$2><topics><topic>$topic</topic></topics></$2>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
EOF
}
permissions robot subscribe > permissions-robot.xml
permissions teacher publish > permissions-teacher.xml

for document in governance permissions-robot permissions-teacher; do
  openssl smime -sign -in "$document.xml" -text -out "$document.p7s" -signer ca.pem -inkey ca.key
done
chmod 644 ./*.pem ./*.xml ./*.p7s
echo "make-credentials: CA, robot and teacher credentials in $(pwd)"
