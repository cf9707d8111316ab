#include "lanes/map_based_predictor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/stamp.h"
#include "lanes/acceleration_fit.h"
#include "lanes/lane_sequences.h"
#include "lanes/lateral_quintic.h"

namespace roadcast::lanes {

namespace {

// How far before its start or past its end a lanelet still counts as under the agent.
constexpr double kLaneletEndSlackM = 1.0;
// The sequences kept per reference path's start: enough for every exit of a roundabout.
constexpr std::size_t kMaxSequencesPerStart = 16;

double wrapped(double a) { return std::remainder(a, 2.0 * M_PI); }

struct Motion {
  double x_m, y_m, vx_mps, vy_mps, speed_mps, heading_rad;
};

// A path a mode follows, before its steps are laid out.
struct Candidate {
  std::vector<std::size_t> lanelets;
  ArcPath::Frenet at;  // the agent on the first lanelet's centerline
  double target_d_m;   // the offset from that centerline the path settles on
  double join_s;       // the time the quintic takes there
  double weight;
};

struct Match {
  std::size_t lanelet;
  ArcPath::Frenet at;
  double likelihood;
  double distance_m;  // to the lanelet's outline, 0 inside
};

}  // namespace

MapBasedPredictor::MapBasedPredictor(std::shared_ptr<const MapLanes> lanes, MapBasedParameters p)
    : lanes_(std::move(lanes)), p_(p), off_map_({p.velocity_steps, p.sigma0_m, p.sigma_growth_mps}) {}

std::vector<std::optional<forecast::TrajectoryPrediction>> MapBasedPredictor::predict(const std::vector<const forecast::Track*>& tracks,
                                                                                      const forecast::TrajectoryRequest& request,
                                                                                      const forecast::NeighbourTracks& /*unread*/) {
  std::vector<std::optional<forecast::TrajectoryPrediction>> out;
  out.reserve(tracks.size());
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const bool vehicle = request.classes.empty() || follows_lanes(request.classes[k]);
    out.push_back(predict_one(*tracks[k], request, vehicle));
  }
  return out;
}

bool MapBasedPredictor::follows_lanes(core::AgentClass cls) { return cls == core::AgentClass::kCar || cls == core::AgentClass::kTruck; }

std::optional<forecast::TrajectoryPrediction> MapBasedPredictor::predict_one(const forecast::Track& track,
                                                                             const forecast::TrajectoryRequest& request, bool vehicle,
                                                                             const std::vector<std::size_t>& only_steps) const {
  const std::size_t k = static_cast<std::size_t>(std::max(p_.velocity_steps, 1));
  if (track.size() < k + 1) return std::nullopt;
  const forecast::TrackSample& last = track.back();
  const forecast::TrackSample& first = track[track.size() - 1 - k];
  const double dt_s = static_cast<double>(core::stamp_diff_ns(last.stamp_ns, first.stamp_ns)) * 1e-9;
  if (!(dt_s > 0)) return std::nullopt;
  Motion m{last.x_m, last.y_m, (last.x_m - first.x_m) / dt_s, (last.y_m - first.y_m) / dt_s, 0.0, 0.0};
  m.speed_mps = std::hypot(m.vx_mps, m.vy_mps);
  m.heading_rad = std::atan2(m.vy_mps, m.vx_mps);
  const double step_s = static_cast<double>(request.step_ns) * 1e-9;
  const auto steps = static_cast<std::size_t>(std::max(request.steps, 0));
  const auto sigma_at = [&](std::size_t s) { return p_.sigma0_m + p_.sigma_growth_mps * static_cast<double>(s + 1) * step_s; };
  // The steps the modes hold: out[i] is step step_of(i).
  if (!only_steps.empty() && (!std::is_sorted(only_steps.begin(), only_steps.end()) || only_steps.back() >= steps)) {
    throw std::invalid_argument("MapBasedPredictor: only_steps not ascending, or beyond the request's steps");
  }
  const std::size_t out_steps = only_steps.empty() ? steps : only_steps.size();
  const auto step_of = [&](std::size_t i) { return only_steps.empty() ? i : only_steps[i]; };

  if (m.speed_mps < p_.min_moving_speed_mps) {
    forecast::GaussianSteps standing(out_steps);
    for (std::size_t i = 0; i < out_steps; ++i) standing.set(i, {m.x_m, m.y_m, sigma_at(step_of(i)), sigma_at(step_of(i)), 0.0});
    return forecast::TrajectoryPrediction{{forecast::TrajectoryMode{1.0, std::move(standing)}}, kMethod};
  }

  // The lanelets under the agent, going its way.
  // Scratch kept from agent to agent (the method runs for every agent of every frame).
  thread_local std::vector<Match> matches;
  matches.clear();
  // Measured against the outline last: most lanes near an intersection run another way.
  thread_local std::vector<std::size_t> near;
  near.clear();
  if (vehicle) lanes_->index.boxes_near({m.x_m, m.y_m}, p_.search_radius_m, near);
  for (const std::size_t i : near) {
    const map::Lanelet& l = lanes_->map.lanelets[i];
    const ArcPath& center = lanes_->centerlines[i];
    if (l.kind != map::LaneletKind::kRoad || center.empty()) continue;
    const ArcPath::Frenet at = center.project({m.x_m, m.y_m});
    if (at.s_m < -kLaneletEndSlackM || at.s_m > center.length_m() + kLaneletEndSlackM) continue;
    const double heading_difference = wrapped(m.heading_rad - center.heading_at(at.s_m));
    if (std::abs(heading_difference) > p_.max_heading_difference_rad) continue;
    const double distance_m = lanes_->index.distance_m(i, {m.x_m, m.y_m});
    if (distance_m > p_.search_radius_m) continue;
    const double zd = at.d_m / p_.lateral_sigma_m, zh = heading_difference / p_.heading_sigma_rad;
    matches.push_back({i, at, std::exp(-0.5 * (zd * zd + zh * zh)), distance_m});
  }
  // Inside a lanelet, the lanes beside it are not under the agent (Autoware's node likewise).
  if (std::any_of(matches.begin(), matches.end(), [](const Match& x) { return x.distance_m == 0.0; })) {
    matches.erase(std::remove_if(matches.begin(), matches.end(), [](const Match& x) { return x.distance_m > 0.0; }), matches.end());
  }
  // Off the map, or no vehicle: constant velocity, named as such.
  const auto off_map = [&]() -> std::optional<forecast::TrajectoryPrediction> {
    std::optional<forecast::GaussianSteps> cv = off_map_.predict_one(track, request);
    if (!cv) return std::nullopt;
    return forecast::TrajectoryPrediction{{forecast::TrajectoryMode{1.0, std::move(*cv)}}, off_map_.method()};
  };
  if (matches.empty()) return off_map();

  // Its acceleration along its heading, fitted only for an agent on the lanes (lanes/acceleration_fit.h), at most max_acceleration_mps2.
  const double accel_mps2 = p_.acceleration_s > 0
                                ? std::clamp(fitted_acceleration_mps2(track, static_cast<std::size_t>(std::max(p_.acceleration_steps, 0)),
                                                                      {m.vx_mps, m.vy_mps}, p_.acceleration_sigma_mps2),
                                             -p_.max_acceleration_mps2, p_.max_acceleration_mps2)
                                : 0.0;
  // How far along its paths the agent is at t: that acceleration for acceleration_s (never
  // backwards), then the speed it reached.
  const auto travelled_m = [&](double t_s) {
    const double ta = std::min(t_s, p_.acceleration_s), reached = m.speed_mps + accel_mps2 * ta;
    if (reached < 0) return m.speed_mps * m.speed_mps / (-2.0 * accel_mps2);
    return m.speed_mps * ta + 0.5 * accel_mps2 * ta * ta + reached * (t_s - ta);
  };

  // Where it is along every path at each step: the same for all of them.
  thread_local std::vector<double> along_at_m;
  along_at_m.resize(steps);
  for (std::size_t s = 0; s < steps; ++s) along_at_m[s] = travelled_m(static_cast<double>(s + 1) * step_s);
  const double reach_m = (steps > 0 ? along_at_m.back() : 0.0) + p_.reach_margin_m;
  std::vector<Candidate> candidates;
  candidates.reserve(4 * kMaxSequencesPerStart);
  // The offset a path settles on: the centerline of a lane, and in a lanelet wider than one lane
  // (some maps draw a two-lane road as one lanelet) the agent's own offset, kept a lane's half
  // width inside the bounds, here and in every lanelet the path goes on to (a roundabout's wide
  // entry narrows into the ring): an offset carried on unchanged leaves the road.
  const auto within_lane_m = [&](double d_m, std::size_t lanelet, std::size_t segment, double s_m) {
    const MapLanes::HalfWidths half = lanes_->half_widths_on_m(lanelet, segment, lanes_->centerlines[lanelet].fraction_on(segment, s_m));
    return std::clamp(d_m, -std::max(half.right_m - p_.lane_half_width_m, 0.0), std::max(half.left_m - p_.lane_half_width_m, 0.0));
  };
  const auto settled_offset_m = [&](std::size_t lanelet, const ArcPath::Frenet& at) {
    if (lanes_->max_half_width_m[lanelet] <= p_.lane_half_width_m) return 0.0;
    return within_lane_m(at.d_m, lanelet, lanes_->centerlines[lanelet].segment_at(at.s_m), at.s_m);
  };
  // Where along a sequence of lanelets a path is: which lanelet, its centerline's segment, and
  // where that lanelet starts along the path. walk_on moves it on to `along` (never back) and
  // returns how far into its lanelet that is.
  struct Cursor {
    std::size_t lane = 0, segment = 0;  // which lanelet of the sequence, its centerline's segment
    double start_s = 0.0;               // of that lanelet, along the path
  };
  const auto walk_on = [&](const std::vector<std::size_t>& lanelets, double along, Cursor& cursor) {
    while (cursor.lane + 1 < lanelets.size() && along - cursor.start_s > lanes_->centerlines[lanelets[cursor.lane]].length_m()) {
      cursor.start_s += lanes_->centerlines[lanelets[cursor.lane]].length_m();
      ++cursor.lane;
      cursor.segment = 0;
    }
    const double s_m = along - cursor.start_s;
    lanes_->centerlines[lanelets[cursor.lane]].walk_to(s_m, cursor.segment);
    return s_m;
  };
  const auto add_sequences = [&](std::size_t start, const ArcPath::Frenet& at, double join_s, double weight) {
    const double remaining = lanes_->centerlines[start].length_m() - at.s_m;
    const double target_d_m = settled_offset_m(start, at);
    for (LaneSequence& seq : lane_sequences(lanes_->map, start, remaining, reach_m, kMaxSequencesPerStart)) {
      // A degenerate lanelet (its centerline one point) ends the path before it.
      const auto degenerate =
          std::find_if(seq.lanelets.begin(), seq.lanelets.end(), [&](std::size_t i) { return lanes_->centerlines[i].empty(); });
      seq.lanelets.erase(degenerate, seq.lanelets.end());
      // Settled where the path is when the quintic has joined it: a road that narrows by then
      // is met by the quintic smoothly, not by a sideways step where it narrows.
      double settled_m = target_d_m;
      if (settled_m != 0.0 && !seq.lanelets.empty()) {
        Cursor joined;
        const double s_m = walk_on(seq.lanelets, at.s_m + travelled_m(join_s), joined);
        settled_m = within_lane_m(settled_m, seq.lanelets[joined.lane], joined.segment, s_m);
      }
      candidates.push_back({std::move(seq.lanelets), at, settled_m, join_s, weight * seq.share});
    }
  };
  for (const Match& match : matches) {
    const map::Lanelet& l = lanes_->map.lanelets[match.lanelet];
    // Where the lateral speed off this centerline takes the agent, and how soon.
    const ArcPath& center = lanes_->centerlines[match.lanelet];
    const map::Point2 lane_direction = center.direction_at(match.at.s_m);
    const double lateral_mps = lane_direction[0] * m.vy_mps - lane_direction[1] * m.vx_mps;
    // The bound's distance is looked up only for an agent moving sideways at all.
    const bool toward_left =
        lateral_mps > p_.min_lateral_speed_mps &&
        (lanes_->half_widths_m(match.lanelet, match.at.s_m).left_m - match.at.d_m) / lateral_mps < p_.lane_change_detection_s;
    const bool toward_right =
        lateral_mps < -p_.min_lateral_speed_mps &&
        (lanes_->half_widths_m(match.lanelet, match.at.s_m).right_m + match.at.d_m) / -lateral_mps < p_.lane_change_detection_s;

    add_sequences(match.lanelet, match.at, p_.lane_follow_join_s, match.likelihood);
    const auto change = [&](const std::optional<map::Neighbour>& n, bool detected) {
      if (!n || !n->lane_change_allowed) return;
      const ArcPath& target = lanes_->centerlines[n->lanelet];
      if (target.empty()) return;
      const double weight = detected ? p_.detected_lane_change_weight : p_.undetected_lane_change_weight;
      add_sequences(n->lanelet, target.project({m.x_m, m.y_m}), p_.lane_change_s, match.likelihood * weight);
    };
    change(l.left_neighbour, toward_left);
    change(l.right_neighbour, toward_right);
  }

  // A sequence that ends another (the agent matched a lanelet and its successor) is the same path.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.weight > b.weight; });
  std::vector<Candidate> kept;
  kept.reserve(std::min(candidates.size(), 2 * p_.max_modes));
  for (Candidate& c : candidates) {
    const auto same = std::find_if(kept.begin(), kept.end(), [&](const Candidate& k) {
      const auto& longer = k.lanelets.size() >= c.lanelets.size() ? k.lanelets : c.lanelets;
      const auto& shorter = k.lanelets.size() >= c.lanelets.size() ? c.lanelets : k.lanelets;
      return std::equal(shorter.rbegin(), shorter.rend(), longer.rbegin());
    });
    if (same == kept.end()) kept.push_back(std::move(c));
    // Enough to choose max_modes from once the agent's motion has weighed them.
    if (kept.size() == 2 * p_.max_modes) break;
  }

  // Where the agent's own motion takes it by motion_consistency_s: on at its speed, turning at the
  // rate its heading turned over the track (the earlier half of its last 2 x velocity_steps
  // steps against the later half).
  const std::size_t span = std::min(2 * k, track.size() - 1), half = span / 2;
  const forecast::TrackSample& from = track[track.size() - 1 - span];
  const forecast::TrackSample& middle = track[track.size() - 1 - span + half];
  const double half_s = static_cast<double>(core::stamp_diff_ns(middle.stamp_ns, from.stamp_ns)) * 1e-9;
  const double turn_rate =
      half > 0 && half_s > 0
          ? wrapped(std::atan2(last.y_m - middle.y_m, last.x_m - middle.x_m) - std::atan2(middle.y_m - from.y_m, middle.x_m - from.x_m)) /
                half_s
          : 0.0;
  const std::size_t check_step = std::min(steps, static_cast<std::size_t>(std::max(1.0, std::round(p_.motion_consistency_s / step_s)))) - 1;
  const double check_t = static_cast<double>(check_step + 1) * step_s;
  map::Point2 expected{m.x_m + m.vx_mps * check_t, m.y_m + m.vy_mps * check_t};
  if (std::abs(turn_rate) > 1e-3) {
    // The velocity's heading is the chord's over the last velocity_steps, half of them ago.
    const double h0 = m.heading_rad + turn_rate * dt_s / 2.0, h1 = h0 + turn_rate * check_t, r = m.speed_mps / turn_rate;
    expected = {m.x_m + r * (std::sin(h1) - std::sin(h0)), m.y_m - r * (std::cos(h1) - std::cos(h0))};
  }

  // Where a candidate's path puts the agent at step s: constant speed along its centerlines, one
  // after the other, from the agent's place on the first, its offset and lateral speed (taken on
  // the first) brought onto the settled offset by a quintic. `cursor` walks on with growing s.
  // What is left of the quintic's offset keeps the direction it had at the agent: turned with each
  // lanelet's centerline, a large one would jump where two of them meet at an angle (backwards on
  // the inside of the turn).
  struct Lateral {
    LateralQuintic quintic;
    map::Point2 normal;  // the first centerline's left normal at the agent
  };
  const auto lateral_of = [&](const Candidate& c) {
    const map::Point2 direction = lanes_->centerlines[c.lanelets.front()].direction_at(c.at.s_m);
    return Lateral{LateralQuintic(c.at.d_m - c.target_d_m, direction[0] * m.vy_mps - direction[1] * m.vx_mps, c.join_s),
                   {-direction[1], direction[0]}};
  };
  // The quintic carries an agent's lateral speed on before it turns back: near a bound, moving
  // toward it, that would leave the road. So the offset is held bound_margin_m inside the lanelet's
  // bounds, or no further out than the agent started (a lane change starts in the lanelet beside).
  const auto point_of = [&](const Candidate& c, const Lateral& lateral, std::size_t s, Cursor& cursor) {
    const double t = static_cast<double>(s + 1) * step_s;
    const double s_m = walk_on(c.lanelets, c.at.s_m + along_at_m[s], cursor);
    const std::size_t lanelet = c.lanelets[cursor.lane];
    const ArcPath& line = lanes_->centerlines[lanelet];
    // Clamped only where the lanelet is narrow enough for the offset to reach a bound.
    const double min_half_m = lanes_->min_half_width_m[lanelet];
    const bool may_bind = std::abs(c.target_d_m) > min_half_m - p_.lane_half_width_m;
    const double settled_m = c.target_d_m != 0.0 && may_bind ? within_lane_m(c.target_d_m, lanelet, cursor.segment, s_m) : c.target_d_m;
    const double residual_m = lateral.quintic.offset_m(t);
    double d_m = settled_m, along_m = s_m;
    if (residual_m != 0.0) {  // in this segment's frame (walk_on has walked the cursor to it)
      const map::Point2 u = line.segment_direction(cursor.segment);
      d_m += residual_m * (lateral.normal[1] * u[0] - lateral.normal[0] * u[1]);
      along_m += residual_m * (lateral.normal[0] * u[0] + lateral.normal[1] * u[1]);
    }
    if (std::abs(d_m) > min_half_m - p_.bound_margin_m) {
      const MapLanes::HalfWidths half = lanes_->half_widths_on_m(lanelet, cursor.segment, line.fraction_on(cursor.segment, s_m));
      d_m = std::clamp(d_m, std::min(-half.right_m + p_.bound_margin_m, c.at.d_m), std::max(half.left_m - p_.bound_margin_m, c.at.d_m));
    }
    return line.point_at(along_m, d_m, cursor.segment);
  };

  // Each candidate weighed by where it is at the motion check, and merged with a likelier one it
  // runs beside to the horizon, on three points each: only the modes kept are laid out whole.
  struct Weighed {
    const Candidate* candidate;
    map::Point2 middle, end;  // at steps / 2 and at the last step
    double weight;
  };
  std::vector<Weighed> weighed;
  weighed.reserve(kept.size());
  const std::size_t middle_step = steps / 2, last_step = steps - 1;
  for (const Candidate& c : kept) {
    const Lateral lateral = lateral_of(c);
    Cursor check_cursor, cursor;
    const map::Point2 at_check = point_of(c, lateral, check_step, check_cursor);
    const map::Point2 middle = point_of(c, lateral, middle_step, cursor), end = point_of(c, lateral, last_step, cursor);
    const double ex = at_check[0] - expected[0], ey = at_check[1] - expected[1];
    const double sigma2 = p_.motion_consistency_sigma_m * p_.motion_consistency_sigma_m;
    const double weight = c.weight * std::exp(-0.5 * (ex * ex + ey * ey) / sigma2);
    const auto near_to = [&](const Weighed& other) {
      const double limit2 = p_.merge_distance_m * p_.merge_distance_m;
      const auto apart2 = [](const map::Point2& a, const map::Point2& b) {
        return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
      };
      return apart2(middle, other.middle) <= limit2 && apart2(end, other.end) <= limit2;
    };
    const auto same = std::find_if(weighed.begin(), weighed.end(), near_to);
    if (same == weighed.end()) {
      weighed.push_back({&c, middle, end, weight});
    } else {
      if (weight > same->weight) *same = {&c, middle, end, same->weight};  // the likelier one's path
      same->weight += weight;
    }
  }
  std::sort(weighed.begin(), weighed.end(), [](const Weighed& a, const Weighed& b) { return a.weight > b.weight; });
  if (weighed.size() > p_.max_modes) weighed.resize(p_.max_modes);
  double total = 0.0;
  for (const Weighed& w : weighed) total += w.weight;
  const auto improbable = std::find_if(weighed.begin() + std::min<std::size_t>(1, weighed.size()), weighed.end(),
                                       [&](const Weighed& w) { return w.weight < p_.min_mode_probability * total; });
  for (auto w = improbable; w != weighed.end(); ++w) total -= w->weight;
  weighed.erase(improbable, weighed.end());

  // Only the modes asked for are laid out, their probabilities still shares of every mode kept.
  const std::size_t laid_out = request.modes > 0 ? std::min(weighed.size(), static_cast<std::size_t>(request.modes)) : weighed.size();
  forecast::TrajectoryPrediction prediction;
  prediction.modes.reserve(laid_out);
  prediction.method = kMethod;
  for (std::size_t i = 0; i < laid_out; ++i) {
    const Weighed& w = weighed[i];
    const Lateral lateral = lateral_of(*w.candidate);
    forecast::GaussianSteps mode(out_steps);  // its columns written in place: the loop runs 30 times a mode
    double *x = mode.column(forecast::GaussianSteps::kMeanX), *y = mode.column(forecast::GaussianSteps::kMeanY);
    double *sx = mode.column(forecast::GaussianSteps::kSigmaX), *sy = mode.column(forecast::GaussianSteps::kSigmaY);
    double* rho = mode.column(forecast::GaussianSteps::kRho);
    Cursor cursor;
    for (std::size_t i = 0; i < out_steps; ++i) {
      const std::size_t s = step_of(i);
      const map::Point2 p = point_of(*w.candidate, lateral, s, cursor);
      x[i] = p[0];
      y[i] = p[1];
      sx[i] = sy[i] = sigma_at(s);
      rho[i] = 0.0;
    }
    // Where the lane graph ends before the horizon (a map's exit), the path goes on straight.
    double lanes_m = -w.candidate->at.s_m;
    for (const std::size_t l : w.candidate->lanelets) lanes_m += lanes_->centerlines[l].length_m();
    const auto on_lanes = static_cast<std::size_t>(std::upper_bound(along_at_m.begin(), along_at_m.end(), lanes_m) - along_at_m.begin());
    prediction.modes.push_back(
        {total > 0 ? w.weight / total : 1.0 / static_cast<double>(weighed.size()), std::move(mode), steps - on_lanes});
  }
  if (prediction.modes.empty()) return off_map();
  return prediction;
}

}  // namespace roadcast::lanes
