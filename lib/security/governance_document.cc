#include "security/governance_document.h"

#include <algorithm>
#include <optional>

#include <stdexcept>

#include <fmt/format.h>

#include "core/topic_names.h"
#include "security/security_xml.h"

namespace roadcast::security {

const char* protection_name(Protection p) {
  switch (p) {
    case Protection::kNone:
      return "NONE";
    case Protection::kSign:
      return "SIGN";
    case Protection::kEncrypt:
      return "ENCRYPT";
  }
  return "NONE";
}

Governance roadcast_governance(const DomainRange& domains, Protection data_topics) {
  Governance g;
  g.domains = domains;
  const Protection status = std::min(Protection::kSign, data_topics);
  g.topics = {{core::kStatusTopic, status, status},
              {core::wire_topic_name(core::kStatusTopic, core::TopicNaming::kRos2), status, status},
              {"*", data_topics, data_topics}};
  return g;
}

std::optional<Protection> protection_from_name(const std::string& name) {
  for (const Protection p : {Protection::kNone, Protection::kSign, Protection::kEncrypt}) {
    if (name == protection_name(p)) return p;
  }
  return std::nullopt;
}

std::string governance_xml(const Governance& g) {
  if (g.topics.empty()) throw std::invalid_argument("governance: no topic rules (every topic would be refused)");
  std::string rules;
  for (const TopicProtection& t : g.topics) {
    if (t.expression.empty()) throw std::invalid_argument("governance: a topic rule with an empty expression");
    rules += fmt::format(
        "          <topic_rule>\n"
        "            <topic_expression>{}</topic_expression>\n"
        "            <enable_discovery_protection>true</enable_discovery_protection>\n"
        "            <enable_liveliness_protection>true</enable_liveliness_protection>\n"
        "            <enable_read_access_control>true</enable_read_access_control>\n"
        "            <enable_write_access_control>true</enable_write_access_control>\n"
        "            <metadata_protection_kind>{}</metadata_protection_kind>\n"
        "            <data_protection_kind>{}</data_protection_kind>\n"
        "          </topic_rule>\n",
        xml_text(t.expression), protection_name(t.metadata), protection_name(t.data));
  }
  return dds_document_open("omg_shared_ca_governance.xsd") +
         fmt::format(
             "  <domain_access_rules>\n"
             "    <domain_rule>\n"
             "{}"
             "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
             "      <enable_join_access_control>true</enable_join_access_control>\n"
             "      <discovery_protection_kind>{}</discovery_protection_kind>\n"
             "      <liveliness_protection_kind>{}</liveliness_protection_kind>\n"
             "      <rtps_protection_kind>{}</rtps_protection_kind>\n"
             "      <topic_access_rules>\n"
             "{}"
             "      </topic_access_rules>\n"
             "    </domain_rule>\n"
             "  </domain_access_rules>\n"
             "</dds>\n",
             domains_element(g.domains, 6), protection_name(g.discovery), protection_name(g.liveliness), protection_name(g.rtps), rules);
}

}  // namespace roadcast::security
