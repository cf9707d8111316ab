#include "steps/predicted_objects_message.h"

#include <cmath>

#include "steps/autoware_message_fields.h"

namespace roadcast::steps {
namespace {

namespace gm = ::geometry_msgs::msg;

// A turn by the heading about z, (0, 0, sin(yaw/2), cos(yaw/2)), from its cosine and sine by the
// half-angle formulas, each branch where its square root is away from 0.
void set_pose(const autoware::PlanarPose& p, gm::Pose& pose) {
  gm::Point& position = pose.position();
  position.x(p.x_m);
  position.y(p.y_m);
  position.z(0.0);
  double z = 0.0, w = 1.0;
  if (p.cos_yaw >= 0.0) {
    w = std::sqrt((1.0 + p.cos_yaw) / 2.0);
    z = p.sin_yaw / (2.0 * w);
  } else {
    z = std::copysign(std::sqrt((1.0 - p.cos_yaw) / 2.0), p.sin_yaw);
    w = p.sin_yaw / (2.0 * z);
  }
  gm::Quaternion& q = pose.orientation();
  q.x(0.0);
  q.y(0.0);
  q.z(z);
  q.w(w);
}

void set_object(const autoware::PredictedObject& o, ::autoware_perception_msgs::msg::PredictedObject& m) {
  m.object_id().uuid(o.uuid);
  m.existence_probability(o.existence_probability);
  set_classification(o.classification, m.classification());
  auto& k = m.kinematics();
  set_pose(o.pose, k.initial_pose_with_covariance().pose());
  k.initial_pose_with_covariance().covariance(o.pose_covariance);
  auto& twist = k.initial_twist_with_covariance();
  twist.twist().linear().x(o.longitudinal_mps);
  twist.twist().linear().y(o.lateral_mps);
  twist.twist().linear().z(0.0);
  twist.twist().angular().x(0.0);
  twist.twist().angular().y(0.0);
  twist.twist().angular().z(0.0);
  twist.covariance(o.twist_covariance);
  // rc/agents carries no acceleration: zero, and its covariance zero as Autoware's trackers leave it.
  k.initial_acceleration_with_covariance(gm::AccelWithCovariance());
  k.predicted_paths().resize(o.paths.size());
  for (std::size_t p = 0; p < o.paths.size(); ++p) {
    const autoware::PredictedPath& from = o.paths[p];
    auto& path = k.predicted_paths()[p];
    path.path().resize(from.poses.size());
    for (std::size_t i = 0; i < from.poses.size(); ++i) set_pose(from.poses[i], path.path()[i]);
    set_stamp(from.time_step_ns, path.time_step());
    path.confidence(from.confidence);
  }
  set_shape(o.shape, m.shape());
}

}  // namespace

void to_predicted_objects_message(const autoware::PredictedObjects& objects, const std::string& frame_id,
                                  ::autoware_perception_msgs::msg::PredictedObjects& m) {
  set_stamp(objects.stamp_ns, m.header().stamp());
  m.header().frame_id(frame_id);
  m.objects().resize(objects.objects.size());
  for (std::size_t i = 0; i < objects.objects.size(); ++i) set_object(objects.objects[i], m.objects()[i]);
}

}  // namespace roadcast::steps
