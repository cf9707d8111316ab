#include <cmath>

#include <gtest/gtest.h>

#include "forecast/agent_frame.h"
#include "forecast/constant_velocity_predictor.h"

namespace roadcast::forecast {
namespace {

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
  // is equal in x and y and fully positively correlated in the limit of a thin ellipse.
  const AgentFrameTransform t({0, 0}, M_PI / 4);
  const GaussianStep w = t.to_world(GaussianStep{1.0, 0.0, 2.0, 0.5, 0.0});
  EXPECT_NEAR(w.mean_x_m, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(w.mean_y_m, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(w.sigma_x_m, w.sigma_y_m, 1e-12);
  const double var = 0.5 * (4.0 + 0.25), cov = 0.5 * (4.0 - 0.25);
  EXPECT_NEAR(w.sigma_x_m * w.sigma_x_m, var, 1e-12);
  EXPECT_NEAR(w.rho, cov / var, 1e-12);
  // Rotating back and forth keeps the ellipse.
  const AgentFrameTransform none({0, 0}, 0.0);
  const GaussianStep same = none.to_world(GaussianStep{0, 0, 2.0, 0.5, 0.3});
  EXPECT_NEAR(same.sigma_x_m, 2.0, 1e-12);
  EXPECT_NEAR(same.rho, 0.3, 1e-12);
}

TEST(AgentFrame, FromTrackUsesTheRecentDisplacement) {
  std::deque<TrackSample> track = {{0, 0, 0}, {100, 1, 1}, {200, 2, 2}};
  const AgentFrameTransform t = AgentFrameTransform::from_track(track, 2);
  EXPECT_NEAR(t.heading_rad(), M_PI / 4, 1e-12);
  EXPECT_LT(t.to_agent({2, 2}).norm(), 1e-12);
  std::deque<TrackSample> parked = {{0, 5, 5}, {100, 5.01, 5}};
  EXPECT_EQ(AgentFrameTransform::from_track(parked, 1).heading_rad(), 0.0) << "no motion: world x";
  EXPECT_THROW(AgentFrameTransform::from_track({}, 1), std::invalid_argument);
}

TEST(ConstantVelocity, ExtrapolatesWithGrowingUncertainty) {
  const ConstantVelocityPredictor cv({2, 0.3, 0.5});
  std::deque<TrackSample> track = {{0, 0, 0}, {100'000'000, 1, 0}, {200'000'000, 2, 0}};
  const auto steps = cv.predict(track, {100'000'000, 3});
  ASSERT_TRUE(steps);
  ASSERT_EQ(steps->size(), 3u);
  EXPECT_NEAR((*steps)[2].mean_x_m, 5.0, 1e-9) << "10 m/s for 0.3 s from x = 2";
  EXPECT_NEAR((*steps)[0].sigma_x_m, 0.35, 1e-12);
  EXPECT_NEAR((*steps)[2].sigma_y_m, 0.45, 1e-12);
  EXPECT_FALSE(cv.predict({{0, 0, 0}, {1, 1, 1}}, {100, 3})) << "two samples are too few for k = 2";
  EXPECT_EQ(cv.method(), "constant-velocity-k2");
}

}  // namespace
}  // namespace roadcast::forecast
