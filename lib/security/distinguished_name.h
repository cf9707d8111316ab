// A certificate subject as an ordered list of attributes, most general first (the order of the
// certificate's RDN sequence: O, then CN), and the two spellings RoadCast needs: openssl's -subj
// argument that makes it, and the RFC 2253 string the Access-Permissions plugin compares with
// the permissions document's subject_name, character for character. RFC 2253 lists the
// attributes in reverse ("CN=roadcast-graph,O=RoadCast"); with any other order or escaping the
// participant is refused with no word of why (measured with Fast DDS 2.9).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace roadcast::security {

class DistinguishedName {
 public:
  // attributes: {type, value}, most general first; types as openssl names them ("O", "CN").
  // Throws std::invalid_argument for none, an empty type or value, a type not of letters, or a
  // value not of printable ASCII.
  explicit DistinguishedName(std::vector<std::pair<std::string, std::string>> attributes);

  std::string rfc2253() const;          // CN=roadcast-graph,O=RoadCast\, Inc.
  std::string openssl_subject() const;  // /O=RoadCast, Inc./CN=roadcast-graph
  const std::vector<std::pair<std::string, std::string>>& attributes() const { return attributes_; }

 private:
  std::vector<std::pair<std::string, std::string>> attributes_;
};

}  // namespace roadcast::security
