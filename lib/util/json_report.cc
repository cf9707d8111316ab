#include "util/json_report.h"

#include <stdexcept>

#include <google/protobuf/util/json_util.h>

namespace roadcast::util {

std::string to_json(const google::protobuf::Message& message) {
  std::string out;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.always_print_primitive_fields = true;
  if (!google::protobuf::util::MessageToJsonString(message, &out, options).ok()) {
    throw std::runtime_error("could not render the " + message.GetTypeName() + " as JSON");
  }
  return out;
}

}  // namespace roadcast::util
