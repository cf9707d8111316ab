#include "behavior/behavior_features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace roadcast::behavior {
namespace {

constexpr double kSameDirectionCos = 0.8660254037844386;  // cos 30 degrees
constexpr double kMinHeadingDisplacementM = 0.2;          // below this a stretch of track shows no heading
constexpr double kReferenceSpeedFloorMps = 1.0;
constexpr double kRelativeSpeedClip = 2.0;
constexpr double kHeadwayCapS = 10.0;  // also the headway of an agent without a leader

struct Motion {
  double mean_speed_mps = 0.0;
  Eigen::VectorXd step_speed_mps;
  std::optional<Eigen::Vector2d> heading_start;  // unit, over the first quarter of the window
  std::optional<Eigen::Vector2d> heading_now;    // unit, over the last quarter of the window
  std::optional<Eigen::Vector2d> heading_mean;   // unit, mean of the first and last quarter's
  double curvature_per_m = 0.0;                  // heading change per metre travelled, left positive
  double heading_lag_m = 0.0;                    // how far the end's heading lies behind the last position (the start's ahead of the first)
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::optional<Eigen::Vector2d> unit(const Eigen::Vector2d& v) {
  const double n = v.norm();
  if (n < kMinHeadingDisplacementM) return std::nullopt;
  return Eigen::Vector2d(v / n);
}

Motion motion_of(const ObservedTrack& t, double step_s) {
  const Eigen::Matrix2Xd& p = t.positions_m;
  const Eigen::Index steps = p.cols();
  Motion m;
  m.step_speed_mps = (p.rightCols(steps - 1) - p.leftCols(steps - 1)).colwise().norm().transpose() / step_s;
  m.mean_speed_mps = m.step_speed_mps.mean();
  const Eigen::Index quarter = std::max<Eigen::Index>(1, (steps - 1) / 4);
  const Eigen::Vector2d overall = p.col(steps - 1) - p.col(0);
  const auto start = unit(p.col(quarter) - p.col(0));
  const auto end = unit(p.col(steps - 1) - p.col(steps - 1 - quarter));
  m.heading_start = start;
  m.heading_now = end ? end : unit(overall);
  if (start && end) {
    m.heading_mean = unit(*start + *end);
    const double travelled_m = m.mean_speed_mps * step_s * static_cast<double>(steps - 1 - quarter);
    m.curvature_per_m = std::atan2(cross(*start, *end), start->dot(*end)) / travelled_m;
    m.heading_lag_m = 0.5 * m.mean_speed_mps * step_s * static_cast<double>(quarter);
  }
  if (!m.heading_mean) m.heading_mean = unit(overall);
  return m;
}

// My lateral offset from a reference agent at one column of the window, across the chord between
// us on the reference's arc: the direction its curvature gives halfway from it to me. heading was
// measured lag_m along the arc behind the reference's position (ahead of it when negative). An
// agent keeping its lane keeps this offset, on a curve too.
double lateral_offset_m(const Eigen::Vector2d& me, const Eigen::Vector2d& reference, const Eigen::Vector2d& heading, double curvature_per_m,
                        double lag_m) {
  const Eigen::Vector2d offset = me - reference;
  const double turn = curvature_per_m * (lag_m + 0.5 * heading.dot(offset));
  const Eigen::Vector2d along(std::cos(turn) * heading.x() - std::sin(turn) * heading.y(),
                              std::sin(turn) * heading.x() + std::cos(turn) * heading.y());
  return cross(along, offset);
}

double relative_speed(double own_mps, double reference_mps) {
  const double r = (own_mps - reference_mps) / std::max(reference_mps, kReferenceSpeedFloorMps);
  return std::clamp(r, -kRelativeSpeedClip, kRelativeSpeedClip);
}

struct MeanSpeed {
  double sum = 0.0;
  int count = 0;
  void add(double v) { sum += v, ++count; }
};

// The features of tracks[self], the motion of every track given.
Eigen::VectorXd features_of(const std::vector<ObservedTrack>& tracks, const std::vector<Motion>& motion, std::size_t self,
                            const FeatureGeometry& geometry) {
  const ObservedTrack& me = tracks[self];
  const Eigen::Index steps = me.positions_m.cols();
  const Motion& mine = motion[self];
  const Eigen::Vector2d here = me.positions_m.col(steps - 1);

  MeanSpeed neighbours, flow, lane;
  std::vector<double> lateral_moves_m;  // my change of lateral offset over the window, per flow agent
  double leader_ahead_m = std::numeric_limits<double>::infinity();
  std::size_t leader = tracks.size();
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    if (j == self) continue;
    const Eigen::Vector2d offset = tracks[j].positions_m.col(steps - 1) - here;
    const double distance = offset.norm();
    if (distance <= geometry.neighbourhood_m) neighbours.add(motion[j].mean_speed_mps);
    if (distance > geometry.flow_range_m || !mine.heading_now || !motion[j].heading_now) continue;
    if (mine.heading_now->dot(*motion[j].heading_now) < kSameDirectionCos) continue;
    flow.add(motion[j].mean_speed_mps);
    if (motion[j].heading_start) {
      const Eigen::Matrix2Xd& p = tracks[j].positions_m;
      const Motion& m = motion[j];
      lateral_moves_m.push_back(lateral_offset_m(here, p.col(steps - 1), *m.heading_now, m.curvature_per_m, m.heading_lag_m) -
                                lateral_offset_m(me.positions_m.col(0), p.col(0), *m.heading_start, m.curvature_per_m, -m.heading_lag_m));
    }
    const Eigen::Vector2d along = (*mine.heading_now + *motion[j].heading_now).normalized();
    if (std::abs(cross(along, offset)) >= geometry.lane_half_width_m) continue;
    lane.add(motion[j].mean_speed_mps);
    const double ahead = along.dot(offset);
    if (ahead > 0 && ahead < leader_ahead_m) leader_ahead_m = ahead, leader = j;
  }

  Eigen::VectorXd f = Eigen::VectorXd::Zero(kBehaviorFeatureCount);
  const double own = mine.mean_speed_mps;
  if (neighbours.count > 0) f(0) = relative_speed(own, neighbours.sum / neighbours.count), f(1) = 1;
  if (flow.count > 0) f(2) = relative_speed(own, flow.sum / flow.count), f(3) = 1;
  if (lane.count > 0) f(4) = relative_speed(own, lane.sum / lane.count), f(5) = 1;
  const Eigen::Index half = mine.step_speed_mps.size() / 2;
  const Eigen::VectorXd& v = mine.step_speed_mps;
  f(6) = (v.tail(half).mean() - v.head(half).mean()) / (static_cast<double>(v.size() - half) * geometry.step_s);
  f(7) = std::sqrt((v.array() - own).square().mean());
  // Lane changes: against the traffic around (the median, so one other agent changing lanes does
  // not count as mine); alone, against my own track's mean heading, which a curve does not move
  // but a change under way at the window's ends does.
  if (!lateral_moves_m.empty()) {
    const auto middle = lateral_moves_m.begin() + static_cast<std::ptrdiff_t>(lateral_moves_m.size() / 2);
    std::nth_element(lateral_moves_m.begin(), middle, lateral_moves_m.end());
    f(8) = std::abs(*middle);
  } else if (mine.heading_mean) {
    f(8) = std::abs(cross(*mine.heading_mean, here - me.positions_m.col(0)));
  }
  f(9) = kHeadwayCapS;
  if (leader < tracks.size()) {
    const double gap_m = std::max(0.0, leader_ahead_m - 0.5 * (me.length_m + tracks[leader].length_m));
    f(9) = std::min(kHeadwayCapS, gap_m / std::max(own, kReferenceSpeedFloorMps));
    f(10) = 1;
    f(11) = own - motion[leader].mean_speed_mps;
  }
  f(12) = std::log1p(static_cast<double>(neighbours.count));
  const int cls = static_cast<int>(me.cls);
  if (cls >= 0 && cls < core::kAgentClassCount) f(13 + cls) = 1;
  return f;
}

}  // namespace

const std::array<std::string_view, kBehaviorFeatureCount>& behavior_feature_names() {
  static constexpr std::array<std::string_view, kBehaviorFeatureCount> kNames = {
      "speed_vs_neighbours", "has_neighbours", "speed_vs_flow",   "has_flow",       "speed_vs_lane",    "has_lane",
      "acceleration_mps2",   "speed_std_mps",  "lateral_shift_m", "time_headway_s", "has_leader",       "closing_speed_mps",
      "log1p_neighbours",    "class_car",      "class_truck",     "class_cyclist",  "class_pedestrian", "class_other"};
  return kNames;
}

Eigen::MatrixXd behavior_features(const std::vector<ObservedTrack>& tracks, const FeatureGeometry& geometry) {
  std::vector<Motion> motion;
  motion.reserve(tracks.size());
  for (const ObservedTrack& t : tracks) {
    if (t.positions_m.cols() < 4) throw std::invalid_argument("behavior features: a track needs 4 steps at least");
    if (t.positions_m.cols() != tracks.front().positions_m.cols())
      throw std::invalid_argument("behavior features: tracks of different lengths");
    motion.push_back(motion_of(t, geometry.step_s));
  }
  Eigen::MatrixXd out(static_cast<Eigen::Index>(kBehaviorFeatureCount), static_cast<Eigen::Index>(tracks.size()));
  for (std::size_t i = 0; i < tracks.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = features_of(tracks, motion, i, geometry);
  return out;
}

std::vector<ObservedTrack> observed_tracks(const core::Scene& scene, std::int64_t last_index, int steps) {
  const core::Frame* last = scene.frame_at(last_index);
  if (last == nullptr || steps < 1) return {};
  std::unordered_map<core::AgentId, std::size_t> row;
  std::vector<ObservedTrack> tracks;
  std::vector<int> seen;
  for (const core::Agent& a : last->agents) {
    row[a.id] = tracks.size();
    tracks.push_back({a.id, a.cls, a.length_m, Eigen::Matrix2Xd(2, steps)});
    seen.push_back(0);
  }
  for (int k = 0; k < steps; ++k) {
    const core::Frame* f = scene.frame_at(last_index - (steps - 1) + k);
    if (f == nullptr) return {};
    for (const core::Agent& a : f->agents) {
      const auto r = row.find(a.id);
      if (r == row.end()) continue;
      tracks[r->second].positions_m.col(k) << a.x_m, a.y_m;
      ++seen[r->second];
    }
  }
  std::vector<ObservedTrack> complete;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (seen[i] == steps) complete.push_back(std::move(tracks[i]));
  }
  return complete;
}

}  // namespace roadcast::behavior
