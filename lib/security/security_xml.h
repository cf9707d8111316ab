// What the governance and permissions documents share: escaped text, the <dds> root naming its
// OMG schema, and the <domains> element of a domain id range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace roadcast::security {

struct DomainRange {
  std::uint32_t min = 0;
  std::uint32_t max = 232;  // the highest domain id the RTPS port mapping allows
};

// Text as XML character data or an attribute value: &, <, >, " and ' escaped.
std::string xml_text(const std::string& text);

// The XML declaration and the opening <dds> tag with the schema file of DDS Security 1.1
// ("omg_shared_ca_permissions.xsd").
std::string dds_document_open(const std::string& schema_file);

// <domains><id_range>..</id_range></domains>, each line indented by `indent` spaces and more.
// Throws std::invalid_argument when min exceeds max.
std::string domains_element(const DomainRange& domains, std::size_t indent);

}  // namespace roadcast::security
