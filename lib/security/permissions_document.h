// The DDS Security permissions document (OMG DDS Security 1.1, 9.4.1.3) of one identity, as the
// builtin Access-Permissions plugin reads it once signed by the permissions CA: its certificate's
// subject, a validity window, the domains, the topics it may publish and subscribe, and DENY for
// everything else.
#pragma once

#include <cstdint>
#include <string>

#include "security/security_xml.h"
#include "security/topic_grants.h"

namespace roadcast::security {

struct ValidityWindow {
  std::int64_t not_before_unix_s = 0;
  std::int64_t not_after_unix_s = 0;
};

// "2026-12-18T03:04:05": a dateTime in UTC, the form the documents' validity takes.
std::string utc_date_time(std::int64_t unix_s);

// subject_name: the certificate's subject as the plugin compares it (RFC 2253, see
// distinguished_name.h). Throws std::invalid_argument for a grant check_grant refuses, an empty
// subject, a window that ends before it starts or a range whose min exceeds its max.
std::string permissions_xml(const TopicGrant& grant, const std::string& subject_name, const ValidityWindow& validity,
                            const DomainRange& domains = {});

}  // namespace roadcast::security
