// The fields Autoware's PredictedObjects and TrackedObjects share, written from lib/'s types:
// one writer each for the stamp, the classification and the shape.
#pragma once

#include <cstdint>
#include <vector>

#include "autoware/predicted_objects.h"
#include "roadcast_dds/autoware_perception.h"

namespace roadcast::steps {

// builtin_interfaces/Time or Duration: seconds and nanoseconds in [0, 1e9) of a count of ns.
template <typename Stamp>
void set_stamp(std::int64_t ns, Stamp& s) {
  std::int64_t sec = ns / 1'000'000'000;
  std::int64_t rem = ns % 1'000'000'000;
  if (rem < 0) {
    rem += 1'000'000'000;
    sec -= 1;
  }
  s.sec(static_cast<std::int32_t>(sec));
  s.nanosec(static_cast<std::uint32_t>(rem));
}
void set_classification(const std::vector<autoware::Classification>& from,
                        std::vector<::autoware_perception_msgs::msg::ObjectClassification>& to);
void set_shape(const autoware::ObjectShape& from, ::autoware_perception_msgs::msg::Shape& to);

}  // namespace roadcast::steps
