#include "host/telemetry/dds_participant.hpp"

#include <stdexcept>

#include "host/memory_file/read_file.hpp"

namespace leash::telemetry {

std::string dds_error(const char* what, dds_return_t code) {
  return std::string(what) + ": " + dds_strretcode(code);
}

namespace {

/// A Cyclone config is a few kilobytes; anything past this is not one.
constexpr std::size_t kMaxConfigBytes = 1U << 20U;

std::string read_config(const std::string& path) {
  const FileBytes file = read_file(path, kMaxConfigBytes);
  if (!file.status.ok()) throw std::runtime_error("cannot read the Cyclone DDS config: " + file.status.message);
  return as_text(file);
}

}  // namespace

Participant::Participant(const ParticipantParameters& parameters) {
  if (parameters.domain_id > 232) {
    throw std::runtime_error("domain id " + std::to_string(parameters.domain_id) + " is out of range 0-232");
  }
  const auto domain_id = static_cast<dds_domainid_t>(parameters.domain_id);
  if (!parameters.config_file.empty()) {
    // The file's text, not a file:// URI: a missing file is then our clear error rather than Cyclone's.
    const std::string config = read_config(parameters.config_file);
    domain_ = dds_create_domain(domain_id, config.c_str());
    if (domain_ == DDS_RETCODE_PRECONDITION_NOT_MET) {
      // Cyclone has one domain instance per id and process. Sharing it would not do either: a plain participant
      // beside a DDS Security one in one domain instance delivered nothing to a remote plain reader (0.10.2).
      throw std::runtime_error("DDS domain " + std::to_string(parameters.domain_id) +
                               " is already open in this process: give each participant its own domain id (remote "
                               "teaching and telemetry too, docs/telemetry.md)");
    }
    if (domain_ < 0) {
      throw std::runtime_error(dds_error(("cannot create DDS domain from " + parameters.config_file).c_str(), domain_));
    }
  }
  dds_qos_t* qos = nullptr;
  try {
    if (parameters.security) {
      qos = dds_create_qos();
      set_security_properties(qos, *parameters.security);
    }
  } catch (...) {
    dds_delete_qos(qos);
    if (domain_ > 0) dds_delete(domain_);
    throw;
  }
  participant_ = dds_create_participant(domain_id, qos, nullptr);
  dds_delete_qos(qos);
  if (participant_ < 0) {
    const dds_return_t code = participant_;
    if (domain_ > 0) dds_delete(domain_);
    throw std::runtime_error(dds_error(parameters.security ? "cannot create the secure DDS participant (Cyclone's log "
                                                             "on stderr says why)"
                                                           : "cannot create DDS participant",
                                       code));
  }
}

Participant::~Participant() {
  dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

}  // namespace leash::telemetry
