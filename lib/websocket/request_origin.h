// Which browsers' requests the server answers. A web page the operator has open elsewhere can open
// a WebSocket to ws://127.0.0.1:8765 and read the scene (cross-site WebSocket hijacking), and a
// name an attacker controls can be pointed at 127.0.0.1 after the page loads (DNS rebinding):
// browsers send the page's Origin and the name they resolved as Host, which this checks. Host
// must be an IP address, "localhost" or a name allowed (a rebound name is none of these); Origin,
// when there is one (programs other than browsers send none), must be the server's own page
// (http://HOST), an origin allowed (Foxglove's web app by default) or "*" allowed.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace roadcast::websocket {

inline constexpr const char* kFoxgloveWebOrigin = "https://app.foxglove.dev";

struct OriginPolicy {
  std::vector<std::string> allowed_origins = {kFoxgloveWebOrigin};  // "*": any
  std::vector<std::string> allowed_hosts;                           // names, without a port
};

// Why a request with these Host and Origin headers ("" when absent) is refused, if it is.
std::optional<std::string> request_refusal(const OriginPolicy& policy, std::string_view host, std::string_view origin);

}  // namespace roadcast::websocket
