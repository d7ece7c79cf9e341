#pragma once
// A Cyclone DDS domain and participant, configured from a file, owned for the object's lifetime.

#include <cstdint>
#include <optional>
#include <string>

#include <dds/dds.h>

#include "host/telemetry/dds_security.hpp"

namespace leash::telemetry {

struct ParticipantParameters {
  /// DDS domain id (0-232); give each test its own.
  std::uint32_t domain_id = 0;
  /// Cyclone config file (e.g. host/telemetry/cyclonedds-loopback.xml); empty: Cyclone's default, or
  /// $CYCLONEDDS_URI when set.
  std::string config_file;
  /// DDS Security credentials; none: a plain participant (all telemetry). Remote teaching always has them.
  std::optional<SecurityFiles> security;
};

class Participant {
 public:
  /// Throws std::runtime_error with Cyclone's reason when the config or a credential cannot be read, or the domain
  /// or participant not made (with security: a certificate not signed by the CA, a bad signature, permissions
  /// out of their validity).
  explicit Participant(const ParticipantParameters& parameters);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_; }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

/// "what: reason" from a negative Cyclone return code.
std::string dds_error(const char* what, dds_return_t code);

}  // namespace leash::telemetry
