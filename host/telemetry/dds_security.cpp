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

/// A plugin's library and its entry points init_<name> and finalize_<name>. The library is a full path (CMake's
/// CycloneDDS::dds_security_* targets): Debian keeps the plugins out of the loader's search path, in
/// /usr/lib/<triplet>/libddsc0debian/.
void set_plugin(dds_qos_t* qos, const std::string& prefix, const char* library_path, const std::string& name) {
  dds_qset_prop(qos, (prefix + "library.path").c_str(), library_path);
  dds_qset_prop(qos, (prefix + "library.init").c_str(), ("init_" + name).c_str());
  dds_qset_prop(qos, (prefix + "library.finalize").c_str(), ("finalize_" + name).c_str());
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
  // Every file is checked before the QoS is touched, so a missing one leaves it as it was.
  const std::string identity_ca = file_uri(files.identity_ca, "identity CA");
  const std::string certificate = file_uri(files.identity_certificate, "identity certificate");
  const std::string key = file_uri(files.private_key, "private key");
  const std::string permissions_ca = file_uri(files.permissions_ca, "permissions CA");
  const std::string governance = file_uri(files.governance, "governance");
  const std::string permissions = file_uri(files.permissions, "permissions");
  set_plugin(qos, "dds.sec.auth.", LEASH_DDS_SECURITY_AUTH_LIBRARY, "authentication");
  dds_qset_prop(qos, "dds.sec.auth.identity_ca", identity_ca.c_str());
  dds_qset_prop(qos, "dds.sec.auth.identity_certificate", certificate.c_str());
  dds_qset_prop(qos, "dds.sec.auth.private_key", key.c_str());
  set_plugin(qos, "dds.sec.access.", LEASH_DDS_SECURITY_AC_LIBRARY, "access_control");
  dds_qset_prop(qos, "dds.sec.access.permissions_ca", permissions_ca.c_str());
  dds_qset_prop(qos, "dds.sec.access.governance", governance.c_str());
  dds_qset_prop(qos, "dds.sec.access.permissions", permissions.c_str());
  set_plugin(qos, "dds.sec.crypto.", LEASH_DDS_SECURITY_CRYPTO_LIBRARY, "crypto");
}

}  // namespace leash::telemetry
