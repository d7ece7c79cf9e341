#include "host/telemetry/dds_security.hpp"

#include <array>
#include <cstddef>
#include <filesystem>
#include <iterator>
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
  // Each plugin: its library's full path (CMake's CycloneDDS::dds_security_* targets: Debian keeps them out of the
  // loader's search path, in /usr/lib/<triplet>/libddsc0debian/), and its entry points. Then each file's property.
  struct Plugin {
    const char* prefix;
    const char* library_path;
    const char* init;
    const char* finalize;
  };
  static constexpr Plugin kPlugins[] = {
      {"dds.sec.auth.", LEASH_DDS_SECURITY_AUTH_LIBRARY, "init_authentication", "finalize_authentication"},
      {"dds.sec.access.", LEASH_DDS_SECURITY_AC_LIBRARY, "init_access_control", "finalize_access_control"},
      {"dds.sec.crypto.", LEASH_DDS_SECURITY_CRYPTO_LIBRARY, "init_crypto", "finalize_crypto"},
  };
  struct FileProperty {
    const char* name;
    const std::string* path;
    const char* what;
  };
  const FileProperty file_properties[] = {
      {"dds.sec.auth.identity_ca", &files.identity_ca, "identity CA"},
      {"dds.sec.auth.identity_certificate", &files.identity_certificate, "identity certificate"},
      {"dds.sec.auth.private_key", &files.private_key, "private key"},
      {"dds.sec.access.permissions_ca", &files.permissions_ca, "permissions CA"},
      {"dds.sec.access.governance", &files.governance, "governance"},
      {"dds.sec.access.permissions", &files.permissions, "permissions"},
  };
  // Every file is checked before the QoS is touched, so a missing one leaves it as it was.
  std::array<std::string, std::size(file_properties)> uris;
  for (std::size_t i = 0; i < std::size(file_properties); ++i) {
    uris[i] = file_uri(*file_properties[i].path, file_properties[i].what);
  }
  for (const Plugin& plugin : kPlugins) {
    const std::string prefix = plugin.prefix;
    dds_qset_prop(qos, (prefix + "library.path").c_str(), plugin.library_path);
    dds_qset_prop(qos, (prefix + "library.init").c_str(), plugin.init);
    dds_qset_prop(qos, (prefix + "library.finalize").c_str(), plugin.finalize);
  }
  for (std::size_t i = 0; i < std::size(file_properties); ++i) {
    dds_qset_prop(qos, file_properties[i].name, uris[i].c_str());
  }
}

}  // namespace leash::telemetry
