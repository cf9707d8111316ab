// The DDS Security governance document (OMG DDS Security 1.1, 9.4.1.2) of a RoadCast domain, as
// the builtin Access-Permissions plugin reads it once signed by the permissions CA: who may join
// and how discovery, liveliness and each topic class are protected.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "security/security_xml.h"

namespace roadcast::security {

enum class Protection { kNone, kSign, kEncrypt };  // in order of strength
const char* protection_name(Protection p);         // "NONE", "SIGN", "ENCRYPT"
std::optional<Protection> protection_from_name(const std::string& name);

// One topic class: the topics matching expression (fnmatch, as the plugin matches it), the first
// matching rule applying.
struct TopicProtection {
  std::string expression;
  Protection data = Protection::kEncrypt;      // the payload
  Protection metadata = Protection::kEncrypt;  // the submessages around it
};

struct Governance {
  DomainRange domains;
  // Participants without credentials are not matched, and every one must hold permissions for the
  // domain (join access control): RoadCast turns neither off.
  Protection discovery = Protection::kEncrypt;
  Protection liveliness = Protection::kEncrypt;
  Protection rtps = Protection::kNone;  // whole messages; the topic rules protect their parts already
  std::vector<TopicProtection> topics;
};

// RoadCast's: the data topics encrypted (agents' positions and forecasts are what an outsider must
// not read), rc/status signed (a health report: readers must trust it, nothing in it is secret,
// and signing costs less than encrypting), and every other topic encrypted. `data_topics` SIGN
// leaves the data readable on the wire but unforgeable (and rc/status signed), NONE leaves
// authentication and access control alone (and rc/status unprotected too): choices for a closed
// network where the encryption's cost matters, measured in the load test.
Governance roadcast_governance(const DomainRange& domains = {}, Protection data_topics = Protection::kEncrypt);

// Throws std::invalid_argument for no topic rules, an empty expression or a range whose min
// exceeds its max.
std::string governance_xml(const Governance& governance);

}  // namespace roadcast::security
