#include "steps/autoware_message_fields.h"

namespace roadcast::steps {

void set_classification(const std::vector<autoware::Classification>& from,
                        std::vector<::autoware_perception_msgs::msg::ObjectClassification>& to) {
  to.resize(from.size());
  for (std::size_t c = 0; c < from.size(); ++c) {
    to[c].label(from[c].label);
    to[c].probability(from[c].probability);
  }
}

void set_shape(const autoware::ObjectShape& from, ::autoware_perception_msgs::msg::Shape& to) {
  to.type(from.type);
  to.footprint().points().resize(from.footprint_m.size());
  for (std::size_t i = 0; i < from.footprint_m.size(); ++i) {
    to.footprint().points()[i].x(static_cast<float>(from.footprint_m[i][0]));
    to.footprint().points()[i].y(static_cast<float>(from.footprint_m[i][1]));
    to.footprint().points()[i].z(0.0F);
  }
  to.dimensions().x(from.x_m);
  to.dimensions().y(from.y_m);
  to.dimensions().z(from.z_m);
}

}  // namespace roadcast::steps
