// Loading protobuf text-format configs with errors that name the file and line.
#pragma once

#include <string>

#include <google/protobuf/message.h>

namespace roadcast::runtime {

// Parses `path` into `message`; throws std::runtime_error naming the file, line and column of
// the first error. Fields absent from the file keep their documented defaults.
void load_text_proto(const std::string& path, google::protobuf::Message& message);
// The same from text in memory; `origin` names it in the error.
void parse_text_proto(const std::string& text, const std::string& origin, google::protobuf::Message& message);

}  // namespace roadcast::runtime
