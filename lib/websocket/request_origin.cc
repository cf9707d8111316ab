#include "websocket/request_origin.h"

#include <algorithm>
#include <cctype>

#include "util/printable.h"

namespace roadcast::websocket {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// The name of a Host header without its port: "[::1]:80" -> "::1", "a.b:80" -> "a.b".
std::string host_name(std::string_view host) {
  if (!host.empty() && host.front() == '[') {
    const auto end = host.find(']');
    return end == std::string_view::npos ? std::string() : lower(host.substr(1, end - 1));
  }
  return lower(host.substr(0, host.find(':')));
}

bool is_ipv4(const std::string& name) {
  int parts = 0, digits = 0;
  for (const char c : name + ".") {
    if (c == '.') {
      if (digits == 0 || digits > 3) return false;
      ++parts;
      digits = 0;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      ++digits;
    } else {
      return false;
    }
  }
  return parts == 4;
}

bool is_ipv6(const std::string& name) {
  return name.find(':') != std::string::npos &&
         std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isxdigit(c) || c == ':' || c == '.'; });
}

}  // namespace

std::optional<std::string> request_refusal(const OriginPolicy& policy, std::string_view host, std::string_view origin) {
  const std::string name = host_name(host);
  if (name.empty()) return "a request without a Host";
  const bool host_ok =
      name == "localhost" || is_ipv4(name) || (host.front() == '[' && is_ipv6(name)) ||
      std::any_of(policy.allowed_hosts.begin(), policy.allowed_hosts.end(), [&](const std::string& h) { return lower(h) == name; });
  if (!host_ok) return "Host " + util::printable(host) + " is not an address of this server nor an allowed name";
  if (origin.empty()) return std::nullopt;
  const std::string o = lower(origin);
  if (o == "http://" + lower(host)) return std::nullopt;
  for (const std::string& allowed : policy.allowed_origins) {
    if (allowed == "*" || lower(allowed) == o) return std::nullopt;
  }
  return "Origin " + util::printable(origin) + " is not this server's page nor an allowed origin";
}

}  // namespace roadcast::websocket
