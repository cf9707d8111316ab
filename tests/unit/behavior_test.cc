#include <random>

#include <gtest/gtest.h>

#include "behavior/behavior_rule.h"
#include "behavior/confusion_matrix.h"
#include "behavior/threshold_calibration.h"

namespace roadcast::behavior {
namespace {

TEST(BehaviorRule, ThresholdsAsInThePaper) {
  const Thresholds t{0.5, -0.5};
  EXPECT_EQ(classify(0.51, t), BehaviorLabel::kOverspeeding);
  EXPECT_EQ(classify(0.5, t), BehaviorLabel::kNeutral) << "lambda2 <= theta' <= lambda1 is neutral";
  EXPECT_EQ(classify(-0.5, t), BehaviorLabel::kNeutral);
  EXPECT_EQ(classify(-0.51, t), BehaviorLabel::kUnderspeeding);
  EXPECT_EQ(classify(std::nullopt, t), BehaviorLabel::kUnknown);
  EXPECT_EQ(behavior_label_name(BehaviorLabel::kOverspeeding), "OVERSPEEDING");
}

TEST(ConfusionMatrix, WeightedAccuracyIsMeanPerClassRecall) {
  ConfusionMatrix m;
  for (int i = 0; i < 8; ++i) m.add(BehaviorLabel::kNeutral, BehaviorLabel::kNeutral);
  for (int i = 0; i < 2; ++i) m.add(BehaviorLabel::kNeutral, BehaviorLabel::kOverspeeding);
  m.add(BehaviorLabel::kOverspeeding, BehaviorLabel::kOverspeeding);
  m.add(BehaviorLabel::kOverspeeding, BehaviorLabel::kUnknown);
  m.add(BehaviorLabel::kUnknown, BehaviorLabel::kNeutral);  // not counted
  EXPECT_EQ(m.total(), 12);
  EXPECT_DOUBLE_EQ(m.weighted_accuracy(), (0.8 + 0.5) / 2);
  EXPECT_EQ(m.count(BehaviorLabel::kNeutral, BehaviorLabel::kOverspeeding), 2);
}

TEST(ThresholdCalibration, SeparatesSeparableClassesExactly) {
  std::vector<LabelledRate> s;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 300; ++i) {
    s.push_back({-2 + u(rng), BehaviorLabel::kUnderspeeding});
    s.push_back({0.5 * u(rng), BehaviorLabel::kNeutral});
    s.push_back({3 + u(rng), BehaviorLabel::kOverspeeding});
  }
  const Calibration c = calibrate_thresholds(s);
  EXPECT_DOUBLE_EQ(c.weighted_accuracy, 1.0);
  EXPECT_GT(c.thresholds.lambda2, -1.0);
  EXPECT_LT(c.thresholds.lambda2, 0.0);
  EXPECT_GT(c.thresholds.lambda1, 0.5);
  EXPECT_LT(c.thresholds.lambda1, 3.0);
}

TEST(ThresholdCalibration, HandlesHeavilyTiedDiscreteRates) {
  // Most rates are exactly 0; the classes differ only in how often they are not.
  std::vector<LabelledRate> s;
  for (int i = 0; i < 100; ++i) {
    s.push_back({i % 10 == 0 ? 0.2 : 0.0, BehaviorLabel::kUnderspeeding});
    s.push_back({i % 2 == 0 ? 0.2 : 0.0, BehaviorLabel::kNeutral});
    s.push_back({i % 10 != 0 ? 0.4 : 0.0, BehaviorLabel::kOverspeeding});
  }
  const Calibration c = calibrate_thresholds(s, 4);
  EXPECT_GT(c.weighted_accuracy, 0.6);
  EXPECT_LE(c.thresholds.lambda2, c.thresholds.lambda1);
}

TEST(ThresholdCalibration, EmptyInputIsAnError) { EXPECT_THROW(calibrate_thresholds({}), std::invalid_argument); }

}  // namespace
}  // namespace roadcast::behavior
