// What roadcast-view sends as JSON: compact, and whole even when a string in it is not UTF-8 (a
// hostile source's ids need not be): such bytes are sent as U+FFFD rather than failing the message.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace roadcast::view {

inline std::string wire_json(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

}  // namespace roadcast::view
