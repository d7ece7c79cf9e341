#include "host/telemetry/dds_security.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace leash::telemetry {

namespace {

/// A Cyclone security property value: "file:" and an absolute path (Cyclone resolves relative ones against its
/// own working directory, which need not be ours).
std::string file_uri(const std::string& path, const char* what) {
  if (!std::ifstream(path)) throw std::runtime_error("cannot read the DDS Security " + std::string(what) + " " + path);
  return "file:" + std::filesystem::absolute(path).string();
}

}  // namespace

SecurityFiles credentials_in(const std::string& directory, const std::string& identity) {
  const std::filesystem::path dir(directory);
  return {(dir / "ca.pem").string(),          (dir / (identity + ".pem")).string(),
          (dir / (identity + ".key")).string(), (dir / "ca.pem").string(),
          (dir / "governance.p7s").string(),  (dir / ("permissions-" + identity + ".p7s")).string()};
}

void require_readable(const SecurityFiles& files) {
  dds_qos_t* qos = dds_create_qos();
  try {
    set_security_properties(qos, files);
  } catch (...) {
    dds_delete_qos(qos);
    throw;
  }
  dds_delete_qos(qos);
}

void set_security_properties(dds_qos_t* qos, const SecurityFiles& files) {
  const std::string identity_ca = file_uri(files.identity_ca, "identity CA");
  const std::string certificate = file_uri(files.identity_certificate, "identity certificate");
  const std::string key = file_uri(files.private_key, "private key");
  const std::string permissions_ca = file_uri(files.permissions_ca, "permissions CA");
  const std::string governance = file_uri(files.governance, "governance");
  const std::string permissions = file_uri(files.permissions, "permissions");
  // Full paths of the plugins (CMake's CycloneDDS::dds_security_* targets): Debian keeps them out of the
  // loader's search path, in /usr/lib/<triplet>/libddsc0debian/.
  dds_qset_prop(qos, "dds.sec.auth.library.path", LEASH_DDS_SECURITY_AUTH_LIBRARY);
  dds_qset_prop(qos, "dds.sec.auth.library.init", "init_authentication");
  dds_qset_prop(qos, "dds.sec.auth.library.finalize", "finalize_authentication");
  dds_qset_prop(qos, "dds.sec.auth.identity_ca", identity_ca.c_str());
  dds_qset_prop(qos, "dds.sec.auth.identity_certificate", certificate.c_str());
  dds_qset_prop(qos, "dds.sec.auth.private_key", key.c_str());
  dds_qset_prop(qos, "dds.sec.access.library.path", LEASH_DDS_SECURITY_AC_LIBRARY);
  dds_qset_prop(qos, "dds.sec.access.library.init", "init_access_control");
  dds_qset_prop(qos, "dds.sec.access.library.finalize", "finalize_access_control");
  dds_qset_prop(qos, "dds.sec.access.permissions_ca", permissions_ca.c_str());
  dds_qset_prop(qos, "dds.sec.access.governance", governance.c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions", permissions.c_str());
  dds_qset_prop(qos, "dds.sec.crypto.library.path", LEASH_DDS_SECURITY_CRYPTO_LIBRARY);
  dds_qset_prop(qos, "dds.sec.crypto.library.init", "init_crypto");
  dds_qset_prop(qos, "dds.sec.crypto.library.finalize", "finalize_crypto");
}

}  // namespace leash::telemetry
