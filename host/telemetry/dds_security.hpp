#pragma once
// DDS Security for a participant (remote teaching, docs/telemetry.md): the files of the authentication and
// access-control plugins, made by host/telemetry/security/make-credentials.sh, and the dds.sec.* QoS properties
// that load Cyclone's three plugins (Debian's libddsc0debian ships them) with those files.

#include <string>

#include <dds/dds.h>

namespace leash::telemetry {

/// Paths of one participant's credentials (PEM certificates and key, S/MIME-signed governance and permissions).
struct SecurityFiles {
  std::string identity_ca;
  std::string identity_certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

/// The files make-credentials.sh wrote into `directory` for `identity` ("robot" or "teacher").
SecurityFiles credentials_in(const std::string& directory, const std::string& identity);

/// Throws std::runtime_error naming the first of `files` that cannot be read, as set_security_properties does:
/// to refuse bad credentials before a participant is made elsewhere (in the DDS process).
void require_readable(const SecurityFiles& files);

/// Sets the dds.sec.auth.*, dds.sec.access.* and dds.sec.crypto.* properties on `qos` (a participant's).
/// Throws std::runtime_error naming the first file that cannot be read: Cyclone would only say "Error".
void set_security_properties(dds_qos_t* qos, const SecurityFiles& files);

}  // namespace leash::telemetry
