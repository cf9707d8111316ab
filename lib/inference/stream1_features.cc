#include "inference/stream1_features.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace roadcast::inference {

const Stream1Geometry& checked_geometry(const Stream1Geometry& g) {
  if (g.observed_steps < 2) throw std::invalid_argument("stream 1 needs at least 2 observed steps");
  if (g.steps_per_input < 1 || g.steps_per_input > g.observed_steps - 1) {
    throw std::invalid_argument("stream 1: steps_per_input " + std::to_string(g.steps_per_input) + " is not 1 to observed_steps - 1 (" +
                                std::to_string(g.observed_steps - 1) + ")");
  }
  if (g.neighbours < 0 || g.neighbours > kMaxStream1Neighbours || (g.neighbours > 0 && !(g.neighbour_radius_m > 0.0))) {
    throw std::invalid_argument("stream 1: " + std::to_string(g.neighbours) + " neighbour slots within " +
                                std::to_string(g.neighbour_radius_m) + " m: wants 0 to " + std::to_string(kMaxStream1Neighbours) +
                                " slots and a positive radius");
  }
  if (g.lane_paths < 0 || g.lane_paths > kMaxStream1LanePaths ||
      (g.lane_paths > 0 && (g.lane_points < 1 || g.lane_points > g.predicted_steps))) {
    throw std::invalid_argument("stream 1: " + std::to_string(g.lane_paths) + " lane paths of " + std::to_string(g.lane_points) +
                                " points: wants 0 to " + std::to_string(kMaxStream1LanePaths) + " paths of 1 to predicted_steps points");
  }
  return g;
}

namespace {

int lane_slot_size(const Stream1Geometry& g) { return kStream1LanePathHeader + 2 * g.lane_points; }

}  // namespace

int lane_input_size(const Stream1Geometry& g) { return g.lane_paths * lane_slot_size(g); }
int lane_slot_row(const Stream1Geometry& g, int path) { return path * lane_slot_size(g); }
int lane_point_row(const Stream1Geometry& g, int path, int q) { return lane_slot_row(g, path) + kStream1LanePathHeader + 2 * q; }

bool lateral_lane_input(const Stream1Geometry& g, int row) {
  const int within = row % lane_slot_size(g) - kStream1LanePathHeader;
  return within >= 0 && within % 2 == 1;
}

int lane_point_step(const Stream1Geometry& g, int q) {
  // Evenly over the horizon, the last point at its last step (30 steps, 10 points: 2, 5, ..., 29).
  return ((q + 1) * g.predicted_steps + g.lane_points - 1) / g.lane_points - 1;
}

int encoder_steps(const Stream1Geometry& g) { return (g.observed_steps - 1) / std::max(g.steps_per_input, 1); }

int stream1_input_size(const Stream1Geometry& g) {
  return kStream1StepFeatures * g.steps_per_input + kStream1NeighbourFeatures * g.neighbours;
}

bool lateral_input(const Stream1Geometry& g, int row) {
  const int track_rows = kStream1StepFeatures * g.steps_per_input;
  const int within = row < track_rows ? row % kStream1StepFeatures : (row - track_rows) % kStream1NeighbourFeatures;
  return within == 1 || within == 3;  // y, dy
}

namespace {

// The neighbours' slots: the nearest neighbours_m row pairs seen at the last step within the
// radius, and for each the first column of its unbroken run of sightings up to the last step.
struct NeighbourSlot {
  Eigen::Index rows;
  Eigen::Index first;
};

std::vector<NeighbourSlot> neighbour_slots(const Eigen::Matrix2Xd& observed_m, const Eigen::MatrixXd& neighbours_m,
                                           const Stream1Geometry& g) {
  const Eigen::Index last = observed_m.cols() - 1;
  std::vector<std::pair<double, NeighbourSlot>> near;
  for (Eigen::Index r = 0; r + 1 < neighbours_m.rows(); r += 2) {
    const double d = (neighbours_m.block<2, 1>(r, last) - observed_m.col(last)).norm();
    if (!(d < g.neighbour_radius_m)) continue;  // NaN (unseen) too
    Eigen::Index first = last;
    while (first > 0 && neighbours_m.block<2, 1>(r, first - 1).allFinite()) --first;
    near.push_back({d, {r, first}});
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<NeighbourSlot> slots;
  for (std::size_t k = 0; k < near.size() && static_cast<int>(k) < g.neighbours; ++k) slots.push_back(near[k].second);
  return slots;
}

}  // namespace

Stream1Observation observe(const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& g, const Eigen::MatrixXd& neighbours_m) {
  if (observed_m.cols() != checked_geometry(g).observed_steps) {
    throw std::invalid_argument("stream 1 observes " + std::to_string(g.observed_steps) + " positions, got " +
                                std::to_string(observed_m.cols()));
  }
  if (neighbours_m.size() > 0 && (neighbours_m.cols() != observed_m.cols() || neighbours_m.rows() % 2 != 0)) {
    throw std::invalid_argument("stream 1: neighbours of " + std::to_string(neighbours_m.rows()) + " rows and " +
                                std::to_string(neighbours_m.cols()) + " steps, not two rows each over the observed steps");
  }
  Stream1Observation o{forecast::AgentFrameTransform::from_positions(observed_m, g.heading_steps), {}, {}};
  const Eigen::Index n = observed_m.cols();
  Eigen::Matrix2Xd local(2, n);
  for (Eigen::Index t = 0; t < n; ++t) local.col(t) = o.frame.to_agent(observed_m.col(t));
  // Column-major, the features of consecutive steps stacked are the encoder's wider inputs: they
  // are written one step a column into the inputs' storage.
  const Eigen::Index steps = encoder_steps(g), first = n - steps * g.steps_per_input;
  o.inputs.resize(stream1_input_size(g), steps);
  const Eigen::Index track_rows = kStream1StepFeatures * g.steps_per_input;
  for (Eigen::Index i = 0; i < steps; ++i) {
    Eigen::Map<Eigen::MatrixXd> features(o.inputs.col(i).data(), kStream1StepFeatures, g.steps_per_input);
    for (Eigen::Index k = 0; k < g.steps_per_input; ++k) {
      const Eigen::Index t = first + i * g.steps_per_input + k;
      features.col(k) << local.col(t), local.col(t) - local.col(t - 1);
    }
  }
  o.inputs.bottomRows(o.inputs.rows() - track_rows).setZero();
  const auto slots = g.neighbours > 0 ? neighbour_slots(observed_m, neighbours_m, g) : std::vector<NeighbourSlot>{};
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const Eigen::Index row = track_rows + kStream1NeighbourFeatures * static_cast<Eigen::Index>(k);
    for (Eigen::Index i = 0; i < steps; ++i) {
      const Eigen::Index t = first + (i + 1) * g.steps_per_input - 1;  // the input's last step
      if (t - 1 < slots[k].first) continue;
      const Eigen::Vector2d now = o.frame.to_agent(neighbours_m.block<2, 1>(slots[k].rows, t));
      const Eigen::Vector2d before = o.frame.to_agent(neighbours_m.block<2, 1>(slots[k].rows, t - 1));
      o.inputs.block<kStream1NeighbourFeatures, 1>(row, i) << now - local.col(t), (now - before) - (local.col(t) - local.col(t - 1)), 1.0;
    }
  }
  const Eigen::Index k = std::min<Eigen::Index>(std::max(g.velocity_steps, 1), n - 1);
  o.velocity_mps = (local.col(n - 1) - local.col(n - 1 - k)) / (static_cast<double>(k) * g.step_s);
  o.lanes = Eigen::VectorXd::Zero(lane_input_size(g));  // stream1_lanes.h fills them from a map
  return o;
}

double reference_time_s(const Stream1Geometry& g, int step) { return g.residual ? static_cast<double>(step + 1) * g.step_s : 0.0; }

Eigen::Vector2d reference_m(const Stream1Observation& o, const Stream1Geometry& g, int step) {
  return o.velocity_mps * reference_time_s(g, step);
}

bool lane_reference_m(const Stream1Observation& o, const Stream1Geometry& g, int mode, Eigen::Matrix2Xd& path_m) {
  if (!g.lane_modes || mode < 0 || mode >= g.lane_paths || o.lanes.size() != lane_input_size(g) ||
      !(o.lanes(lane_slot_row(g, mode)) > 0.5)) {
    return false;
  }
  path_m.resize(2, g.predicted_steps);
  // From the agent (step -1, the origin) to each point in turn, linear in the steps between.
  int from_step = -1, q = 0;
  Eigen::Vector2d from_m = Eigen::Vector2d::Zero();
  for (int s = 0; s < g.predicted_steps; ++s) {
    while (lane_point_step(g, q) < s) {
      from_step = lane_point_step(g, q);
      from_m = o.lanes.segment<2>(lane_point_row(g, mode, q));
      ++q;
    }
    const int to_step = lane_point_step(g, q);
    const Eigen::Vector2d to_m = o.lanes.segment<2>(lane_point_row(g, mode, q));
    const double f = static_cast<double>(s - from_step) / static_cast<double>(to_step - from_step);
    path_m.col(s) = from_m + f * (to_m - from_m);
  }
  return true;
}

}  // namespace roadcast::inference
