#include "data/driver_style.h"

#include <google/protobuf/text_format.h>

namespace roadcast::data {

config::DriverStyleParameters style_parameters(DriverStyle s, const config::SyntheticConfig& config) {
  // Built-in defaults in text format; the normal style is the schema's own defaults.
  static constexpr const char* kAggressive =
      "desired_speed_factor: 1.25 time_headway_s: 0.8 max_accel_mps2: 2.0 comfort_decel_mps2: 3.0 "
      "min_gap_m: 1.5 politeness: 0.1 change_threshold_mps2: 0.1";
  static constexpr const char* kConservative =
      "desired_speed_factor: 0.8 time_headway_s: 2.2 max_accel_mps2: 0.9 comfort_decel_mps2: 1.5 "
      "min_gap_m: 3.0 politeness: 0.5 change_threshold_mps2: 0.4";
  config::DriverStyleParameters p;
  switch (s) {
    case DriverStyle::kAggressive:
      google::protobuf::TextFormat::ParseFromString(kAggressive, &p);
      p.MergeFrom(config.aggressive());
      break;
    case DriverStyle::kNormal:
      p.MergeFrom(config.normal());
      break;
    case DriverStyle::kConservative:
      google::protobuf::TextFormat::ParseFromString(kConservative, &p);
      p.MergeFrom(config.conservative());
      break;
  }
  return p;
}

}  // namespace roadcast::data
