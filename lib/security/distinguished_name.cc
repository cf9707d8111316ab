#include "security/distinguished_name.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string_view>

namespace roadcast::security {
namespace {

// RFC 2253 section 2.4: these anywhere, '#' or a space first, a space last, behind a backslash.
std::string rfc2253_value(const std::string& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    const bool special = std::string_view(",+\"\\<>;").find(c) != std::string_view::npos;
    const bool edge = (i == 0 && (c == '#' || c == ' ')) || (i + 1 == v.size() && c == ' ');
    if (special || edge) out += '\\';
    out += c;
  }
  return out;
}

// openssl's -subj splits at '/' and at the first '=' of each part; a backslash keeps either.
std::string openssl_value(const std::string& v) {
  std::string out;
  for (const char c : v) {
    if (c == '/' || c == '\\' || c == '=' || c == '+') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

DistinguishedName::DistinguishedName(std::vector<std::pair<std::string, std::string>> attributes) : attributes_(std::move(attributes)) {
  if (attributes_.empty()) throw std::invalid_argument("a subject with no attributes");
  for (const auto& [type, value] : attributes_) {
    if (type.empty() || !std::all_of(type.begin(), type.end(), [](unsigned char c) { return std::isalpha(c); })) {
      throw std::invalid_argument("subject attribute type \"" + type + "\": letters only, as openssl names them (O, CN)");
    }
    if (value.empty()) throw std::invalid_argument("subject attribute " + type + " is empty");
    // openssl prints other bytes escaped in forms of its own, which the subject would have to match.
    if (std::any_of(value.begin(), value.end(), [](unsigned char c) { return c < 0x20 || c > 0x7e; })) {
      throw std::invalid_argument("subject attribute " + type + ": printable ASCII only");
    }
  }
}

std::string DistinguishedName::rfc2253() const {
  std::string out;
  for (auto it = attributes_.rbegin(); it != attributes_.rend(); ++it) {
    if (!out.empty()) out += ',';
    out += it->first + "=" + rfc2253_value(it->second);
  }
  return out;
}

std::string DistinguishedName::openssl_subject() const {
  std::string out;
  for (const auto& [type, value] : attributes_) out += "/" + type + "=" + openssl_value(value);
  return out;
}

}  // namespace roadcast::security
