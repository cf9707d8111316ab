// What stream 1 sees of an agent and what it predicts, in the agent's own frame (origin at its last
// observed position, x along its recent heading). Training, evaluation and the service all observe
// through this one function, so the model never sees inputs made another way.
//
// Features, per observed step after the first: the position (x, y) and the displacement from the
// step before (dx, dy), in the agent frame, metres. The encoder reads them steps_per_input steps
// at a time: each of its inputs holds that many consecutive steps' features, oldest first, so it
// runs (observed_steps - 1) / steps_per_input steps over the whole history (fewer, wider steps
// cost less: its recurrence is most of stream 1's arithmetic); the oldest steps that do not fill
// an input are left out. The residual option predicts the offset from constant velocity (velocity
// averaged over velocity_steps, itself in the agent frame).
//
// Graph context (with neighbours > 0): the agent's neighbours in the DGG at its last observation
// (the other agents closer than neighbour_radius_m), the nearest `neighbours` of them, each in a
// slot of its own over the whole history. Every encoder input then also holds, per slot and at
// the input's last step, the neighbour's position relative to the agent and its displacement
// over that step relative to the agent's (agent frame axes, metres) and 1, or five zeros where
// the slot is empty or the neighbour was not seen at that step and the one before. A neighbour
// counts from the most recent of its sightings that run unbroken to the last step, as a live
// track does.
//
// Lanes (with lane_paths > 0): what the map says of where the agent can go, outside the encoder's
// sequence (inference/stream1_lanes.h makes them); without a map they are zeros.
#pragma once

#include <Eigen/Core>

#include "forecast/agent_frame.h"

namespace roadcast::inference {

inline constexpr int kStream1StepFeatures = 4;       // x, y, dx, dy
inline constexpr int kStream1NeighbourFeatures = 5;  // relative x, y, dx, dy; seen

struct Stream1Geometry {
  int observed_steps = 20;
  int predicted_steps = 30;
  double step_s = 0.1;
  int heading_steps = 5;
  int velocity_steps = 5;
  bool residual = true;
  int steps_per_input = 1;
  int neighbours = 0;  // context slots; 0: no graph context
  double neighbour_radius_m = 10.0;
  int lane_paths = 0;    // the map's candidate paths read as lanes; 0: no lanes
  int lane_points = 10;  // points of each path, spread over the horizon
  // Modes 0 to lane_paths - 1 measured from the lanes' paths (lane_reference_m) rather than from
  // the constant-velocity reference, where the slot holds a path: a mode per path, the rest free.
  bool lane_modes = false;
};

// Returns geometry; throws std::invalid_argument unless it observes at least 2 steps, reads
// 1 to observed_steps - 1 of them per input, and has 0 to kMaxStream1Neighbours slots (with a positive
// radius when any).
inline constexpr int kMaxStream1Neighbours = 64;
const Stream1Geometry& checked_geometry(const Stream1Geometry& geometry);
// The encoder's steps and the width of its inputs.
int encoder_steps(const Stream1Geometry& geometry);
int stream1_input_size(const Stream1Geometry& geometry);
// Whether an input row is lateral (an agent-frame y), which mirroring across the heading negates.
bool lateral_input(const Stream1Geometry& geometry, int row);
// Lanes: per path slot, whether it holds a path (1 or 0), its probability, then x, y of each of
// its lane_points points (agent frame, metres); lane_input_size rows in all, 0 without lanes.
inline constexpr int kMaxStream1LanePaths = 16;
inline constexpr int kStream1LanePathHeader = 2;  // present, probability
int lane_input_size(const Stream1Geometry& geometry);
// Where path slot p lies in the lanes: its first row (presence, then probability), and the row
// of its point q's x (y the row after).
int lane_slot_row(const Stream1Geometry& geometry, int path);
int lane_point_row(const Stream1Geometry& geometry, int path, int q);
bool lateral_lane_input(const Stream1Geometry& geometry, int row);
// The future step (0-based) of a path's point q.
int lane_point_step(const Stream1Geometry& geometry, int q);

struct Stream1Observation {
  forecast::AgentFrameTransform frame;
  Eigen::MatrixXd inputs;        // stream1_input_size x encoder_steps, not normalized
  Eigen::Vector2d velocity_mps;  // agent frame, averaged over velocity_steps
  Eigen::VectorXd lanes{};       // lane_input_size, not normalized; zeros without a map
};

// observed_m: 2 x observed_steps world positions, oldest first. neighbours_m: the candidate
// neighbours' world positions at the same steps, two rows each (x, y), NaN where unseen; those
// not closer than the radius at the last step are passed over, so any superset will do. Throws
// std::invalid_argument on other widths or a geometry checked_geometry refuses.
Stream1Observation observe(const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& geometry, const Eigen::MatrixXd& neighbours_m = {});

// Where the model's output for future step s (0-based) is measured from, agent frame: the
// constant-velocity position with the residual option, the origin without; that is, the
// observation's velocity times reference_time_s.
double reference_time_s(const Stream1Geometry& geometry, int step);
Eigen::Vector2d reference_m(const Stream1Observation& observation, const Stream1Geometry& geometry, int step);
// With lane_modes, where lane slot `mode` holds a path: that path at every future step (2 x
// predicted_steps, agent frame), its points joined by straight lines from the agent's position,
// into `path_m`, and true. False (path_m untouched) for any other mode, or an empty slot.
bool lane_reference_m(const Stream1Observation& observation, const Stream1Geometry& geometry, int mode, Eigen::Matrix2Xd& path_m);

}  // namespace roadcast::inference
