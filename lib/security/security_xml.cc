#include "security/security_xml.h"

#include <stdexcept>

#include <fmt/format.h>

namespace roadcast::security {

std::string xml_text(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string dds_document_open(const std::string& schema_file) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\"\n"
         "     xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-Security/20170901/" +
         schema_file + "\">\n";
}

std::string domains_element(const DomainRange& domains, std::size_t indent) {
  if (domains.min > domains.max) throw std::invalid_argument(fmt::format("domains {} to {}: min over max", domains.min, domains.max));
  const std::string i(indent, ' ');
  return fmt::format("{0}<domains>\n{0}  <id_range>\n{0}    <min>{1}</min>\n{0}    <max>{2}</max>\n{0}  </id_range>\n{0}</domains>\n", i,
                     domains.min, domains.max);
}

}  // namespace roadcast::security
