// The DDS Security permissions document (OMG DDS Security 1.1, 9.4.1.3) of one identity, as the
// builtin Access-Permissions plugin reads it once signed by the permissions CA: its certificate's
// subject, a validity window, the domains, the topics it may publish and subscribe, and DENY for
// everything else.
#pragma once

#include <cstdint>
#include <optional>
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
// Its inverse; nullopt for anything but that form of a real date.
std::optional<std::int64_t> parse_utc_date_time(const std::string& text);

// Fast DDS 2.9 reads a permissions' not_before and not_after as the local time of the machine that
// checks them (measured: a keystore made at once refuses to start 10 h west of UTC). Local time is
// at most 14 h from UTC, so the documents' windows are that much wider on each side than the
// certificate's: a reading in any time zone accepts them while the certificate holds, and the
// certificate (checked in UTC by the plugin and by the start-up check) sets the exact validity.
inline constexpr std::int64_t kLocalTimeMargin_s = 14 * 3600;
ValidityWindow widened_for_local_time(const ValidityWindow& certificate);

// subject_name: the certificate's subject as the plugin compares it (RFC 2253, see
// distinguished_name.h). Throws std::invalid_argument for a grant check_grant refuses, an empty
// subject, a window that ends before it starts or a range whose min exceeds its max.
std::string permissions_xml(const TopicGrant& grant, const std::string& subject_name, const ValidityWindow& validity,
                            const DomainRange& domains = {});

}  // namespace roadcast::security
