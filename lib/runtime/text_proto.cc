#include "runtime/text_proto.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

namespace roadcast::runtime {
namespace {

class CollectingErrors : public google::protobuf::io::ErrorCollector {
 public:
  explicit CollectingErrors(std::string path) : path_(std::move(path)) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    if (first_.empty()) {
      first_ = path_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
    }
  }
  const std::string& first() const { return first_; }

 private:
  std::string path_;
  std::string first_;
};

}  // namespace

void load_text_proto(const std::string& path, google::protobuf::Message& message) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open config file");
  std::stringstream text;
  text << in.rdbuf();
  parse_text_proto(text.str(), path, message);
}

void parse_text_proto(const std::string& text, const std::string& origin, google::protobuf::Message& message) {
  google::protobuf::TextFormat::Parser parser;
  CollectingErrors errors(origin);
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &message)) {
    throw std::runtime_error(errors.first().empty() ? origin + ": invalid " + message.GetTypeName() : errors.first());
  }
}

}  // namespace roadcast::runtime
