// The checks of a config's string fields that its schema's bounds (proto/field_bounds.proto)
// cannot state: run with check_config at start, before a program joins the domain, and throwing
// ConfigError naming the origin (the file, or "defaults"), the field and what is allowed.
#pragma once

#include <cstddef>
#include <string>

namespace roadcast::runtime {

// `topic` names a DDS topic outside RoadCast's own (rc/, rt/roadcast/): another system's, as
// Autoware's.
void check_foreign_topic(const std::string& topic, const std::string& field, const std::string& origin);

// `source_id` is a source id the services take: 1 to max_length bytes.
void check_source_id(const std::string& source_id, std::size_t max_length, const std::string& field, const std::string& origin);

}  // namespace roadcast::runtime
