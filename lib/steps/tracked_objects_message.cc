#include "steps/tracked_objects_message.h"

#include "steps/autoware_message_fields.h"

namespace roadcast::steps {

namespace {

autoware::TrackedObject to_tracked_object(const ::autoware_perception_msgs::msg::TrackedObject& m) {
  autoware::TrackedObject o;
  o.uuid = m.object_id().uuid();
  o.existence_probability = m.existence_probability();
  o.classification.reserve(m.classification().size());
  for (const auto& c : m.classification()) o.classification.push_back({c.label(), c.probability()});
  const auto& k = m.kinematics();
  const auto& pose = k.pose_with_covariance().pose();
  o.x_m = pose.position().x();
  o.y_m = pose.position().y();
  o.orientation_xyzw = {pose.orientation().x(), pose.orientation().y(), pose.orientation().z(), pose.orientation().w()};
  o.pose_covariance = k.pose_with_covariance().covariance();
  o.longitudinal_mps = k.twist_with_covariance().twist().linear().x();
  o.lateral_mps = k.twist_with_covariance().twist().linear().y();
  o.twist_covariance = k.twist_with_covariance().covariance();
  o.orientation_availability = k.orientation_availability();
  o.is_stationary = k.is_stationary();
  const auto& shape = m.shape();
  o.shape.type = shape.type();
  o.shape.footprint_m.reserve(shape.footprint().points().size());
  for (const auto& p : shape.footprint().points()) o.shape.footprint_m.push_back({p.x(), p.y()});
  o.shape.x_m = shape.dimensions().x();
  o.shape.y_m = shape.dimensions().y();
  o.shape.z_m = shape.dimensions().z();
  return o;
}

void set_object(const autoware::TrackedObject& o, ::autoware_perception_msgs::msg::TrackedObject& m) {
  m.object_id().uuid(o.uuid);
  m.existence_probability(o.existence_probability);
  set_classification(o.classification, m.classification());
  auto& k = m.kinematics();
  auto& pose = k.pose_with_covariance().pose();
  pose.position().x(o.x_m);
  pose.position().y(o.y_m);
  pose.position().z(0.0);
  pose.orientation().x(o.orientation_xyzw[0]);
  pose.orientation().y(o.orientation_xyzw[1]);
  pose.orientation().z(o.orientation_xyzw[2]);
  pose.orientation().w(o.orientation_xyzw[3]);
  k.pose_with_covariance().covariance(o.pose_covariance);
  auto& twist = k.twist_with_covariance();
  twist.twist() = ::geometry_msgs::msg::Twist();
  twist.twist().linear().x(o.longitudinal_mps);
  twist.twist().linear().y(o.lateral_mps);
  twist.covariance(o.twist_covariance);
  k.acceleration_with_covariance(::geometry_msgs::msg::AccelWithCovariance());
  k.orientation_availability(o.orientation_availability);
  k.is_stationary(o.is_stationary);
  set_shape(o.shape, m.shape());
}

}  // namespace

void to_tracked_objects_message(const autoware::TrackedObjects& objects, ::autoware_perception_msgs::msg::TrackedObjects& m) {
  set_stamp(objects.stamp_ns, m.header().stamp());
  m.header().frame_id(objects.frame_id);
  m.objects().resize(objects.objects.size());
  for (std::size_t i = 0; i < objects.objects.size(); ++i) set_object(objects.objects[i], m.objects()[i]);
}

autoware::TrackedObjects to_tracked_objects(const ::autoware_perception_msgs::msg::TrackedObjects& m) {
  autoware::TrackedObjects out;
  out.stamp_ns = std::int64_t{m.header().stamp().sec()} * 1'000'000'000 + m.header().stamp().nanosec();
  out.frame_id = m.header().frame_id();
  out.objects.reserve(m.objects().size());
  for (const auto& o : m.objects()) out.objects.push_back(to_tracked_object(o));
  return out;
}

}  // namespace roadcast::steps
