#include "inference/trajectory_predictor_factory.h"

#include "forecast/constant_velocity_predictor.h"
#include "inference/fallback_predictor.h"
#include "inference/model_path.h"
#include "inference/stream1_predictor.h"
#include "map/map_error.h"
#include "nn/model_file.h"
#include "runtime/config_check.h"
#include "runtime/installed_paths.h"

namespace roadcast::inference {

std::string default_stream1_model_path() { return runtime::data_file("models/stream1-synthetic.rcmodel"); }

lanes::MapBasedParameters map_based_parameters(const config::MapBasedConfig& c) {
  return {.velocity_steps = c.velocity_steps(),
          .min_moving_speed_mps = c.min_moving_speed_mps(),
          .search_radius_m = c.search_radius_m(),
          .max_heading_difference_rad = c.max_heading_difference_rad(),
          .lateral_sigma_m = c.lateral_sigma_m(),
          .heading_sigma_rad = c.heading_sigma_rad(),
          .reach_margin_m = c.reach_margin_m(),
          .lane_follow_join_s = c.lane_follow_join_s(),
          .lane_change_s = c.lane_change_s(),
          .lane_change_detection_s = c.lane_change_detection_s(),
          .min_lateral_speed_mps = c.min_lateral_speed_mps(),
          .detected_lane_change_weight = c.detected_lane_change_weight(),
          .undetected_lane_change_weight = c.undetected_lane_change_weight(),
          .max_modes = c.max_modes(),
          .motion_consistency_s = c.motion_consistency_s(),
          .motion_consistency_sigma_m = c.motion_consistency_sigma_m(),
          .merge_distance_m = c.merge_distance_m(),
          .lane_half_width_m = c.lane_half_width_m(),
          .bound_margin_m = c.bound_margin_m(),
          .min_mode_probability = c.min_mode_probability(),
          .acceleration_steps = c.acceleration_steps(),
          .acceleration_s = c.acceleration_s(),
          .max_acceleration_mps2 = c.max_acceleration_mps2(),
          .acceleration_sigma_mps2 = c.acceleration_sigma_mps2(),
          .sigma0_m = c.sigma0_m(),
          .sigma_growth_mps = c.sigma_growth_mps()};
}

std::shared_ptr<const lanes::MapLanes> load_map_lanes(const config::MapConfig& map, const std::string& config_dir) {
  if (map.path().empty()) throw runtime::ConfigError("map.path: empty, and the map-based method needs a map");
  try {
    return std::make_shared<const lanes::MapLanes>(map::load_lanelet_map(map, config_dir));
  } catch (const map::MapError& e) {
    throw runtime::ConfigError(std::string("map: ") + e.what());
  }
}

std::unique_ptr<forecast::TrajectoryPredictor> make_trajectory_predictor(const config::TrajectoryServiceConfig& config,
                                                                         const std::string& config_dir) {
  const auto& cv = config.constant_velocity();
  auto baseline = std::make_unique<forecast::ConstantVelocityPredictor>(
      forecast::ConstantVelocityParameters{cv.velocity_steps(), cv.sigma0_m(), cv.sigma_growth_mps()});
  if (config.predictor() == config::TrajectoryServiceConfig::CONSTANT_VELOCITY) return baseline;
  if (config.predictor() == config::TrajectoryServiceConfig::MAP_BASED) {
    return std::make_unique<lanes::MapBasedPredictor>(load_map_lanes(config.map(), config_dir), map_based_parameters(config.map_based()));
  }

  const bool with_map = !config.map().path().empty();
  const bool lanes_model = with_map && !config.lanes_model_path().empty();
  const std::string path = lanes_model ? resolve_model_path(config.lanes_model_path(), "", config_dir)
                                       : resolve_model_path(config.model_path(), default_stream1_model_path(), config_dir);
  const model::ModelFile file = nn::read_model_file(path);
  Stream1Model model = Stream1Model::from_file(file);
  if (lanes_model && !model.reads_lanes()) {
    throw runtime::ConfigError("lanes_model_path: " + path + " (" + file.model_id() + ") reads no lanes: give it as model_path");
  }
  if (model.reads_lanes() && !with_map) {
    throw runtime::ConfigError("model_path: " + path + " (" + file.model_id() +
                               ") reads lanes and the config has no map.path: give a map, or a map-free model_path");
  }
  const Stream1Geometry& g = model.geometry();
  check_model_fits(path + " (" + file.model_id() + ")", {g.step_s, g.predicted_steps, g.observed_steps},
                   {config.step_s(), config.horizon_steps(), config.history_s(), "history_s"});
  // A model that reads lanes reads them from the service's map (refused above without one).
  std::shared_ptr<const lanes::MapLanes> map;
  if (model.reads_lanes()) map = load_map_lanes(config.map(), config_dir);
  auto stream1 = std::make_unique<Stream1Predictor>(std::move(model), file.model_id(), std::move(map));
  if (!config.short_track_fallback()) return stream1;
  return std::make_unique<FallbackPredictor>(std::move(stream1), std::move(baseline));
}

}  // namespace roadcast::inference
