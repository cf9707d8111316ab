#include "security/permissions_document.h"

#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "core/topic_names.h"
#include "security/security_xml.h"

namespace roadcast::security {
namespace {

// Each topic under both namings (core/topic_names.h): a grant of rc/behavior is one of
// rt/roadcast/behavior too, so that one keystore serves a pipeline of either.
std::string topics_rule(const char* element, const std::vector<std::string>& topics) {
  if (topics.empty()) return "";
  std::string out = fmt::format("        <{}>\n          <topics>\n", element);
  for (const std::string& t : topics) {
    out += fmt::format("            <topic>{}</topic>\n", xml_text(t));
    if (const std::string ros = core::wire_topic_name(t, core::TopicNaming::kRos2); ros != t) {
      out += fmt::format("            <topic>{}</topic>\n", xml_text(ros));
    }
  }
  return out + fmt::format("          </topics>\n        </{}>\n", element);
}

}  // namespace

std::string utc_date_time(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm utc{};
  if (gmtime_r(&t, &utc) == nullptr) throw std::invalid_argument(fmt::format("{} s is not a calendar time", unix_s));
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min,
                     utc.tm_sec);
}

std::optional<std::int64_t> parse_utc_date_time(const std::string& text) {
  std::tm utc{};
  char rest = 0;
  if (text.size() != 19 || std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &utc.tm_year, &utc.tm_mon, &utc.tm_mday, &utc.tm_hour,
                                       &utc.tm_min, &utc.tm_sec, &rest) != 6) {
    return std::nullopt;
  }
  utc.tm_year -= 1900;
  utc.tm_mon -= 1;
  const std::tm asked = utc;
  const std::int64_t s = static_cast<std::int64_t>(timegm(&utc));
  // timegm normalises 2026-02-30 to March: a date that moved was no date.
  if (utc.tm_mday != asked.tm_mday || utc.tm_mon != asked.tm_mon || utc.tm_hour != asked.tm_hour || utc.tm_min != asked.tm_min ||
      utc.tm_sec != asked.tm_sec) {
    return std::nullopt;
  }
  return s;
}

ValidityWindow widened_for_local_time(const ValidityWindow& c) {
  return {c.not_before_unix_s - kLocalTimeMargin_s, c.not_after_unix_s + kLocalTimeMargin_s};
}

std::string permissions_xml(const TopicGrant& grant, const std::string& subject_name, const ValidityWindow& validity,
                            const DomainRange& domains) {
  check_grant(grant);
  if (subject_name.empty()) throw std::invalid_argument("identity \"" + grant.identity + "\": an empty subject name");
  if (validity.not_after_unix_s <= validity.not_before_unix_s) {
    throw std::invalid_argument("identity \"" + grant.identity + "\": a validity window that ends before it starts");
  }
  return dds_document_open("omg_shared_ca_permissions.xsd") +
         fmt::format(
             "  <permissions>\n"
             "    <grant name=\"{}\">\n"
             "      <subject_name>{}</subject_name>\n"
             "      <validity>\n"
             "        <not_before>{}</not_before>\n"
             "        <not_after>{}</not_after>\n"
             "      </validity>\n"
             "      <allow_rule>\n"
             "{}{}{}"
             "      </allow_rule>\n"
             "      <default>DENY</default>\n"
             "    </grant>\n"
             "  </permissions>\n"
             "</dds>\n",
             xml_text(grant.identity), xml_text(subject_name), utc_date_time(validity.not_before_unix_s),
             utc_date_time(validity.not_after_unix_s), domains_element(domains, 8), topics_rule("publish", grant.publish),
             topics_rule("subscribe", grant.subscribe));
}

}  // namespace roadcast::security
