#include "fuzz_pipeline.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "data/synthetic_scene.h"
#include "dds/cdr_bytes.h"
#include "fuzz_check.h"
#include "inference/spectrum_predictor_factory.h"
#include "inference/trajectory_predictor_factory.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "steps/agent_frame_conversion.h"

namespace roadcast::fuzz {
namespace {

template <typename T, typename PubSubType>
void check_reads_back(const T& message) {
  const std::string bytes = dds::to_cdr<T, PubSubType>(message);
  ROADCAST_FUZZ_CHECK(!bytes.empty(), "a published message does not serialize");
  const auto back = dds::from_cdr<T, PubSubType>(bytes);
  // Bytes, not operator==: NaN (theta' while undefined) is never equal to itself.
  ROADCAST_FUZZ_CHECK((back && dds::to_cdr<T, PubSubType>(*back) == bytes), "a published message does not read back as itself");
}

// published_modes: the config's; with fewer modes than the method has, the published ones' probabilities
// sum to less than 1 (the rest is on the modes left out).
void check_finite(const ::roadcast_msgs::msg::TrajectoryForecast& f, std::uint32_t published_modes) {
  for (const auto& agent : f.agents()) {
    ROADCAST_FUZZ_CHECK(!agent.modes().empty(), "an agent forecast without a mode");
    double total = 0, previous = 1;
    for (const auto& mode : agent.modes()) {
      ROADCAST_FUZZ_CHECK(std::isfinite(mode.probability()) && mode.probability() >= 0 && mode.probability() <= 1,
                          "a mode probability outside [0, 1]");
      ROADCAST_FUZZ_CHECK(mode.probability() <= previous, "modes not sorted most likely first");
      previous = mode.probability();
      total += mode.probability();
      const std::size_t steps = mode.mean_x_m().size();
      ROADCAST_FUZZ_CHECK(mode.mean_y_m().size() == steps && mode.sigma_x_m().size() == steps && mode.sigma_y_m().size() == steps &&
                              mode.rho().size() == steps,
                          "a mode's step sequences of different lengths");
      ROADCAST_FUZZ_CHECK(mode.steps_past_lanes() <= steps, "a mode's steps_past_lanes beyond its steps");
      for (std::size_t s = 0; s < steps; ++s) {
        ROADCAST_FUZZ_CHECK(std::isfinite(mode.mean_x_m()[s]) && std::isfinite(mode.mean_y_m()[s]), "a forecast mean not finite");
        ROADCAST_FUZZ_CHECK(
            std::isfinite(mode.sigma_x_m()[s]) && mode.sigma_x_m()[s] > 0 && std::isfinite(mode.sigma_y_m()[s]) && mode.sigma_y_m()[s] > 0,
            "a forecast sigma not finite and positive");
        ROADCAST_FUZZ_CHECK(std::isfinite(mode.rho()[s]) && std::abs(mode.rho()[s]) < 1, "a forecast rho outside (-1, 1)");
      }
    }
    const bool every_mode = published_modes == 0 || agent.modes().size() < published_modes;
    ROADCAST_FUZZ_CHECK(every_mode ? std::abs(total - 1.0) < 1e-6 : total > 0 && total < 1.0 + 1e-6,
                        every_mode ? "mode probabilities that do not sum to 1" : "published modes' probabilities above 1 or none");
  }
}

void check_finite(const ::autoware_perception_msgs::msg::PredictedObjects& m) {
  auto finite_pose = [](const ::geometry_msgs::msg::Pose& p) {
    const auto& q = p.orientation();
    return std::isfinite(p.position().x()) && std::isfinite(p.position().y()) &&
           std::abs(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w() - 1.0) < 1e-9;
  };
  for (const auto& o : m.objects()) {
    const auto& k = o.kinematics();
    ROADCAST_FUZZ_CHECK(finite_pose(k.initial_pose_with_covariance().pose()), "an object pose not finite or not a unit quaternion");
    ROADCAST_FUZZ_CHECK(std::isfinite(k.initial_twist_with_covariance().twist().linear().x()) &&
                            std::isfinite(k.initial_twist_with_covariance().twist().linear().y()),
                        "an object twist not finite");
    ROADCAST_FUZZ_CHECK(k.predicted_paths().size() <= 10, "more predicted paths than Autoware's bound");
    for (const auto& path : k.predicted_paths()) {
      ROADCAST_FUZZ_CHECK(!path.path().empty() && path.path().size() <= 100, "a predicted path empty or beyond Autoware's bound");
      for (const auto& pose : path.path()) ROADCAST_FUZZ_CHECK(finite_pose(pose), "a path pose not finite or not a unit quaternion");
    }
  }
}

void check_finite(const ::roadcast_msgs::msg::SpectrumForecast& f) {
  for (double v : f.embedding()) ROADCAST_FUZZ_CHECK(std::isfinite(v), "a spectrum forecast embedding not finite");
  for (double v : f.theta_rate()) ROADCAST_FUZZ_CHECK(!std::isinf(v), "a spectrum forecast theta' infinite");
}

// A predictor made once, lent to many stages.
class SharedTrajectoryPredictor : public forecast::TrajectoryPredictor {
 public:
  explicit SharedTrajectoryPredictor(std::shared_ptr<forecast::TrajectoryPredictor> p) : p_(std::move(p)) {}
  std::string method() const override { return p_->method(); }
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(const std::vector<const forecast::Track*>& tracks,
                                                                     const forecast::TrajectoryRequest& request,
                                                                     const forecast::NeighbourTracks& neighbours) override {
    return p_->predict(tracks, request, neighbours);
  }
  forecast::NeighbourReach neighbour_reach() const override { return p_->neighbour_reach(); }

 private:
  std::shared_ptr<forecast::TrajectoryPredictor> p_;
};

class SharedSpectrumPredictor : public forecast::SpectrumPredictor {
 public:
  explicit SharedSpectrumPredictor(std::shared_ptr<forecast::SpectrumPredictor> p) : p_(std::move(p)) {}
  std::string method() const override { return p_->method(); }
  forecast::SpectrumForecast predict(const std::deque<forecast::SpectrumObservation>& history, int steps, std::int64_t step_ns) override {
    return p_->predict(history, steps, step_ns);
  }

 private:
  std::shared_ptr<forecast::SpectrumPredictor> p_;
};

// A SceneUpdate's JSON, read without building it (a frame of many agents is megabytes): valid
// JSON whose top level is an object, and without a null anywhere (a number that was not finite).
struct SceneCheck : nlohmann::json_sax<nlohmann::json> {
  bool nulls = false, top_object = false;
  int depth = 0;
  bool null() override { return !(nulls = true); }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    if (depth++ == 0) top_object = true;
    return true;
  }
  bool key(string_t&) override { return true; }
  bool end_object() override { return --depth >= 0; }
  bool start_array(std::size_t) override { return ++depth > 0; }
  bool end_array() override { return --depth >= 0; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
};

void check_scenes(const std::vector<std::string>& scenes) {
  for (const std::string& text : scenes) {
    SceneCheck check;
    const bool valid = nlohmann::json::sax_parse(text, &check);
    ROADCAST_FUZZ_CHECK(valid || check.nulls, "a scene that is not JSON");
    ROADCAST_FUZZ_CHECK(!check.nulls, "a scene with a null (a number that was not finite)");
    ROADCAST_FUZZ_CHECK(check.top_object && text.front() == '{', "a scene that is not a JSON object");
  }
}

}  // namespace

Pipeline::Pipeline(const PipelineConfigs& c)
    : Pipeline(c, inference::make_trajectory_predictor(c.trajectory), inference::make_spectrum_predictor(c.spectral),
               inference::load_behavior_model(c.behavior)) {}

std::unique_ptr<Pipeline> Pipeline::with_shared_models() {
  static const PipelineConfigs defaults;
  static const std::shared_ptr<forecast::TrajectoryPredictor> trajectory = inference::make_trajectory_predictor(defaults.trajectory);
  static const std::shared_ptr<forecast::SpectrumPredictor> spectral = inference::make_spectrum_predictor(defaults.spectral);
  static const inference::LoadedBehaviorModel behavior = inference::load_behavior_model(defaults.behavior);
  return std::unique_ptr<Pipeline>(new Pipeline(defaults, std::make_unique<SharedTrajectoryPredictor>(trajectory),
                                                std::make_unique<SharedSpectrumPredictor>(spectral), behavior));
}

Pipeline::Pipeline(const PipelineConfigs& c, std::unique_ptr<forecast::TrajectoryPredictor> trajectory,
                   std::unique_ptr<forecast::SpectrumPredictor> spectral, inference::LoadedBehaviorModel behavior)
    : published_modes_(c.trajectory.published_modes()),
      graph_(c.graph, counters_, [this] { return now_ns_; }),
      trajectory_(c.trajectory, std::move(trajectory), counters_, [this] { return now_ns_; }),
      spectral_(c.spectral, std::move(spectral), counters_, [this] { return now_ns_; }),
      behavior_(c.behavior, counters_, [this] { return now_ns_; }),
      learned_behavior_(c.behavior, std::move(behavior.model), behavior.model_id, counters_, [this] { return now_ns_; }),
      autoware_(c.autoware, counters_, [this] { return now_ns_; }),
      tracker_input_(c.tracker_input, counters_),
      view_(view::AssemblyLimits{}, config::SourceLimits().max_source_id_length(), [this] { return now_ns_; }) {}

template <typename Sample>
void Pipeline::to_view(const Sample& sample) {
  check_scenes(view_.process(sample));
}

template <typename Sample>
void Pipeline::to_autoware(const Sample& sample) {
  ::autoware_perception_msgs::msg::PredictedObjects out;
  if (!autoware_.process(sample, out)) return;
  check_reads_back<::autoware_perception_msgs::msg::PredictedObjects, ::autoware_perception_msgs::msg::PredictedObjectsPubSubType>(out);
  check_finite(out);
}

void Pipeline::trajectory_forecast(const ::roadcast_msgs::msg::TrajectoryForecast& sample) {
  ::roadcast_msgs::msg::AgentFrame frame;
  frame.source_id(sample.source_id());
  frame.stamp_ns(sample.stamp_ns());
  frame.sequence_number(sample.sequence_number());
  for (const auto& a : sample.agents()) {
    ::roadcast_msgs::msg::Agent agent;
    agent.id(a.agent_id());
    agent.length_m(4.0);
    agent.width_m(2.0);
    frame.agents().push_back(agent);
  }
  to_autoware(frame);
  to_autoware(sample);
  to_view(frame);
  to_view(sample);
}

void Pipeline::agents(const ::roadcast_msgs::msg::AgentFrame& sample) {
  to_autoware(sample);
  to_view(sample);
  ::roadcast_msgs::msg::BehaviorForecast labels;
  if (learned_behavior_.process(sample, labels))
    check_reads_back<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType>(labels);
  ::roadcast_msgs::msg::TrajectoryForecast forecast;
  if (trajectory_.process(sample, forecast)) {
    check_reads_back<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>(forecast);
    check_finite(forecast, published_modes_);
    to_autoware(forecast);
  }
  ::roadcast_msgs::msg::TrafficGraph out;
  if (!graph_.process(sample, out)) return;
  check_reads_back<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType>(out);
  graph(out);
}

void Pipeline::tracked(const ::autoware_perception_msgs::msg::TrackedObjects& sample) {
  ::autoware_perception_msgs::msg::PredictedObjects none;
  autoware_.process(sample, none);
  ::roadcast_msgs::msg::AgentFrame frame;
  if (!tracker_input_.process(sample, frame)) return;
  check_reads_back<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>(frame);
  agents(frame);
}

void Pipeline::graph(const ::roadcast_msgs::msg::TrafficGraph& sample) {
  to_view(sample);
  ::roadcast_msgs::msg::SpectrumForecast out;
  if (!spectral_.process(sample, out)) return;
  check_reads_back<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType>(out);
  check_finite(out);
  spectrum(out);
}

void Pipeline::spectrum(const ::roadcast_msgs::msg::SpectrumForecast& sample) {
  ::roadcast_msgs::msg::BehaviorForecast out;
  if (!behavior_.process(sample, out)) return;
  check_reads_back<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType>(out);
}

const core::Scene& small_synthetic_scene() {
  static const core::Scene scene = [] {
    config::SyntheticConfig c;
    c.set_agents(20);
    c.set_duration_s(2.5);
    c.set_warmup_s(2);
    return data::generate_synthetic_scene(c).scene;
  }();
  return scene;
}

void Pipeline::replay(const core::Scene& scene) {
  for (const core::Frame& f : scene.frames) {
    advance(scene.step_ns);
    agents(steps::to_agent_frame(scene.name, f));
  }
}

void Pipeline::advance(std::int64_t ns) {
  now_ns_ += ns;
  graph_.housekeeping();
  trajectory_.housekeeping();
  spectral_.housekeeping();
  behavior_.housekeeping();
  learned_behavior_.housekeeping();
  autoware_.housekeeping();
  check_scenes(view_.expire());
}

}  // namespace roadcast::fuzz
