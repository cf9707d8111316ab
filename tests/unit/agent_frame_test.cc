#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "forecast/agent_frame.h"
#include "forecast/constant_velocity_predictor.h"
#include "forecast/track_sampling.h"

namespace roadcast::forecast {
namespace {

constexpr float kRhoLimit = 1.0F - 1e-6F;  // the limit asked for (stream 1 passes nn::kRhoLimit)

TEST(AgentFrame, RoundTripsAndPutsTheHeadingOnX) {
  const AgentFrameTransform t({10, 5}, M_PI / 2);  // heading north
  const Eigen::Vector2d ahead = t.to_agent({10, 8});
  EXPECT_NEAR(ahead.x(), 3.0, 1e-12) << "3 m north is 3 m ahead";
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
  const Eigen::Vector2d left = t.to_agent({8, 5});
  EXPECT_NEAR(left.y(), 2.0, 1e-12) << "west of a north-bound agent is its left";
  const Eigen::Vector2d p(-3.3, 7.1);
  EXPECT_LT((t.to_world(t.to_agent(p)) - p).norm(), 1e-12);
}

TEST(AgentFrame, CovarianceRotatesWithTheFrame) {
  // Long along the heading (x in the agent frame), heading at 45 degrees: in the world the spread
  // is equal in x and y and fully positively correlated in the limit of a thin ellipse. Beside it,
  // an agent heading along world x keeps its ellipse.
  Eigen::Array<float, 1, 5> g;
  g << 1.0F, 0.0F, 2.0F, 0.5F, 0.0F;
  AgentFrameTransform({0, 0}, M_PI / 4).rotate_to_world(g, kRhoLimit);
  EXPECT_NEAR(g(0), std::sqrt(0.5), 1e-6) << "rotated";
  EXPECT_NEAR(g(1), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(g(2), g(3), 1e-6);
  const double var = 0.5 * (4.0 + 0.25), cov = 0.5 * (4.0 - 0.25);
  EXPECT_NEAR(g(2) * g(2), var, 1e-5);
  EXPECT_NEAR(g(4), cov / var, 1e-6);
  Eigen::Array<float, 1, 5> along_x;
  along_x << 0.0F, 0.0F, 2.0F, 0.5F, 0.3F;
  const AgentFrameTransform at({3, 4}, 0.0);
  at.rotate_to_world(along_x, kRhoLimit);
  EXPECT_EQ(along_x(0), 0.0F) << "rotated, not moved: the origin is added by the caller";
  EXPECT_EQ(at.origin_m(), Eigen::Vector2d(3, 4));
  EXPECT_NEAR(along_x(2), 2.0, 1e-6);
  EXPECT_NEAR(along_x(4), 0.3, 1e-6);
  Eigen::Array<float, 1, 5> degenerate;
  degenerate << 0.0F, 0.0F, 1.0F, 1e-3F, 0.999999F;
  AgentFrameTransform({0, 0}, 0.7).rotate_to_world(degenerate, kRhoLimit);
  EXPECT_LT(std::abs(degenerate(4)), 1.0F) << "a thin ellipse stays a Gaussian after float rounding";
}

TEST(AgentFrame, ManyModesRotateAsTheirMatrixProducts) {
  // Every Gaussian against R S R^T and R mu computed with 2x2 matrices in double, one at a time.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int j = 0; j < 37; ++j) {
    const AgentFrameTransform f(Eigen::Vector2d(1000 * u(rng), 1000 * u(rng)), M_PI * u(rng));
    Eigen::Array<float, Eigen::Dynamic, 5> agent_frame(19, 5);
    for (Eigen::Index i = 0; i < agent_frame.rows(); ++i) {
      agent_frame.row(i) << 50 * u(rng), 5 * u(rng), 0.1 + std::abs(u(rng)), 0.1 + std::abs(u(rng)), 0.99 * u(rng);
    }
    Eigen::Array<float, Eigen::Dynamic, 5> world = agent_frame;
    f.rotate_to_world(world, kRhoLimit);
    const Eigen::Matrix2d& r = f.rotation();
    for (Eigen::Index i = 0; i < agent_frame.rows(); ++i) {
      const Eigen::Array<double, 1, 5> a = agent_frame.row(i).cast<double>(), w = world.row(i).cast<double>();
      const Eigen::Vector2d mean = r * Eigen::Vector2d(a(0), a(1));
      Eigen::Matrix2d s;
      s << a(2) * a(2), a(4) * a(2) * a(3), a(4) * a(2) * a(3), a(3) * a(3);
      const Eigen::Matrix2d expected = r * s * r.transpose();
      EXPECT_NEAR(w(0), mean.x(), 1e-4);
      EXPECT_NEAR(w(1), mean.y(), 1e-4);
      EXPECT_NEAR(w(2) * w(2), expected(0, 0), 1e-5);
      EXPECT_NEAR(w(3) * w(3), expected(1, 1), 1e-5);
      EXPECT_NEAR(w(4) * w(2) * w(3), expected(0, 1), 1e-5) << "agent " << j << " row " << i;
    }
  }
}

TEST(AgentFrame, FromPositionsUsesTheRecentDisplacement) {
  Eigen::Matrix2Xd track(2, 3);
  track << 5, 1, 2, 0, 1, 2;
  const AgentFrameTransform t = AgentFrameTransform::from_positions(track, 1);
  EXPECT_NEAR(t.heading_rad(), M_PI / 4, 1e-12);
  EXPECT_LT(t.to_agent({2, 2}).norm(), 1e-12);
  EXPECT_NEAR(AgentFrameTransform::from_positions(track, 5).heading_rad(), std::atan2(2.0, -3.0), 1e-12)
      << "more steps than observed: from the first position";
  Eigen::Matrix2Xd parked(2, 2);
  parked << 5, 5.01, 5, 5;
  EXPECT_EQ(AgentFrameTransform::from_positions(parked, 1).heading_rad(), 0.0) << "no motion: world x";
  EXPECT_THROW(AgentFrameTransform::from_positions(Eigen::Matrix2Xd(2, 0), 1), std::invalid_argument);
}

TEST(TrackSampling, PositionsOnTheModelStepFromAnyRate) {
  Track track;
  for (int k = 0; k <= 20; ++k) track.push_back({k * 50'000'000LL + (k % 2) * 3'000'000LL, 1.0 * k, 0.0});  // 20 Hz, jittered
  const auto p = positions_on_step(track, 5, 100'000'000);
  ASSERT_TRUE(p);
  for (int j = 0; j < 5; ++j) EXPECT_DOUBLE_EQ((*p)(0, j), 12.0 + 2.0 * j) << "every second sample, newest last";
  EXPECT_FALSE(positions_on_step(track, 12, 100'000'000)) << "reaches back before the track";
  // Two lost frames: the times without a sample within a quarter step are interpolated.
  Track gap = {{0, 0, 0}, {100'000'000, 1, 0}, {400'000'000, 4, 0}, {500'000'000, 5, 0}};
  const auto bridged = positions_on_step(gap, 4, 100'000'000);
  ASSERT_TRUE(bridged);
  EXPECT_DOUBLE_EQ((*bridged)(0, 0), 2.0);
  EXPECT_DOUBLE_EQ((*bridged)(0, 1), 3.0);
  EXPECT_DOUBLE_EQ((*bridged)(0, 3), 5.0);
  // 5 Hz: every other time lies between two samples.
  Track slow;
  for (int k = 0; k <= 10; ++k) slow.push_back({k * 200'000'000LL, 3.0 * k, -1.0 * k});
  const auto p5 = positions_on_step(slow, 20, 100'000'000);
  ASSERT_TRUE(p5);
  for (int j = 0; j < 20; ++j) {
    EXPECT_NEAR((*p5)(0, j), 1.5 * (j + 1), 1e-12);
    EXPECT_NEAR((*p5)(1, j), -0.5 * (j + 1), 1e-12);
  }
  // Stamps at the int64 extremes: no overflow, and a track that cannot reach back says so.
  Track extreme = {{std::numeric_limits<std::int64_t>::min(), 0, 0}, {std::numeric_limits<std::int64_t>::min() + 1, 1, 0}};
  EXPECT_FALSE(positions_on_step(extreme, 3, 100'000'000));
}

TEST(AgentHistory, SizedInTimeAtAnyRateAndALostFrameKeepsTheTrack) {
  const AgentHistoryLimits limits{3'000'000'000, 50'000'000, 500'000'000, 5'000'000'000, 100};
  for (const std::int64_t period_ns : {200'000'000LL, 100'000'000LL, 50'000'000LL, 5'000'000LL}) {  // 5, 10, 20, 200 Hz
    AgentHistory h(limits);
    for (std::int64_t t = 0; t <= 10'000'000'000; t += period_ns) {
      core::Frame f;
      f.stamp_ns = t;
      f.agents.push_back(core::Agent{});
      h.update(f);
    }
    const auto* track = h.track(0);
    ASSERT_NE(track, nullptr);
    EXPECT_EQ(track->back().stamp_ns, 10'000'000'000) << "the newest sample is always kept";
    EXPECT_LE(track->front().stamp_ns, 7'000'000'000) << "the whole 3 s are covered";
    EXPECT_GE(track->front().stamp_ns, 7'000'000'000 - std::max<std::int64_t>(period_ns, 100'000'000));
    EXPECT_LE(track->size(), 3'000'000'000 / 50'000'000 + 3u) << "bounded at " << period_ns << " ns";
  }
  AgentHistory h(limits);
  auto see = [&](std::int64_t t) {
    core::Frame f;
    f.stamp_ns = t;
    f.agents.push_back(core::Agent{});
    h.update(f);
    return h.track(0)->size();
  };
  see(0);
  see(100'000'000);
  EXPECT_EQ(see(300'000'000), 3u) << "one lost frame: the track goes on";
  EXPECT_EQ(see(900'000'000), 1u) << "0.6 s unseen, over max_gap: it starts afresh";
}

TEST(ConstantVelocity, ExtrapolatesWithGrowingUncertainty) {
  const ConstantVelocityPredictor cv({2, 0.3, 0.5});
  Track track = {{0, 0, 0}, {100'000'000, 1, 0}, {200'000'000, 2, 0}};
  const auto steps = cv.predict_one(track, {100'000'000, 3});
  ASSERT_TRUE(steps);
  ASSERT_EQ(steps->size(), 3u);
  EXPECT_NEAR((*steps)[2].mean_x_m, 5.0, 1e-9) << "10 m/s for 0.3 s from x = 2";
  EXPECT_NEAR((*steps)[0].sigma_x_m, 0.35, 1e-12);
  EXPECT_NEAR((*steps)[2].sigma_y_m, 0.45, 1e-12);
  EXPECT_FALSE(cv.predict_one({{0, 0, 0}, {1, 1, 1}}, {100, 3})) << "two samples are too few for k = 2";
  EXPECT_EQ(cv.method(), "constant-velocity-k2");
}

}  // namespace
}  // namespace roadcast::forecast
