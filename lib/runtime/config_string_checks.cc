#include "runtime/config_string_checks.h"

#include "core/topic_names.h"
#include "runtime/config_check.h"

namespace roadcast::runtime {

namespace {

bool starts_with(const std::string& s, std::string_view prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

}  // namespace

void check_foreign_topic(const std::string& topic, const std::string& field, const std::string& origin) {
  if (topic.empty() || starts_with(topic, core::kNativeTopicPrefix) || starts_with(topic, core::kRos2TopicPrefix)) {
    throw ConfigError(origin + ": " + field + " = \"" + topic + "\": allowed a DDS topic name outside RoadCast's own (" +
                      std::string(core::kNativeTopicPrefix) + ", " + std::string(core::kRos2TopicPrefix) + ")");
  }
}

void check_source_id(const std::string& source_id, std::size_t max_length, const std::string& field, const std::string& origin) {
  if (source_id.empty() || source_id.size() > max_length) {
    throw ConfigError(origin + ": " + field + " = \"" + source_id + "\": allowed 1 to " + std::to_string(max_length) + " bytes");
  }
}

}  // namespace roadcast::runtime
