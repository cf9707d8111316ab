// Reports as JSON: every field printed, defaults included, indented. Throws std::runtime_error
// when the message cannot be rendered.
#pragma once

#include <string>

#include <google/protobuf/message.h>

namespace roadcast::util {

std::string to_json(const google::protobuf::Message& message);

}  // namespace roadcast::util
