#include "offline/style_accuracy.h"

#include <vector>

#include "behavior/behavior_rule.h"
#include "behavior/confusion_matrix.h"
#include "behavior/threshold_calibration.h"

namespace roadcast::offline {
behavior::BehaviorLabel label_of_style(data::DriverStyle style) {
  switch (style) {
    case data::DriverStyle::kAggressive:
      return behavior::BehaviorLabel::kOverspeeding;
    case data::DriverStyle::kNormal:
      return behavior::BehaviorLabel::kNeutral;
    case data::DriverStyle::kConservative:
      return behavior::BehaviorLabel::kUnderspeeding;
  }
  return behavior::BehaviorLabel::kUnknown;
}

report::ThresholdAccuracy style_accuracy(const GraphStageRun& calibration,
                                         const std::map<core::AgentId, data::DriverStyle>& calibration_styles,
                                         const GraphStageRun& evaluation,
                                         const std::map<core::AgentId, data::DriverStyle>& evaluation_styles,
                                         config::BehaviorConfig::ThetaVariant variant) {
  std::vector<behavior::LabelledRate> train;
  for (const ThetaRateSample& s : calibration.rates) {
    train.push_back({s.rate(variant), label_of_style(calibration_styles.at(s.agent))});
  }
  const behavior::Calibration cal = behavior::calibrate_thresholds(train);
  behavior::ConfusionMatrix confusion;
  for (const ThetaRateSample& s : evaluation.rates) {
    confusion.add(label_of_style(evaluation_styles.at(s.agent)), behavior::classify(s.rate(variant), cal.thresholds));
  }
  report::ThresholdAccuracy out;
  out.set_variant(config::BehaviorConfig::ThetaVariant_Name(variant));
  out.set_lambda1(cal.thresholds.lambda1);
  out.set_lambda2(cal.thresholds.lambda2);
  out.set_calibration_weighted_accuracy(cal.weighted_accuracy);
  out.set_weighted_accuracy(confusion.weighted_accuracy());
  out.set_samples(confusion.total());
  for (int t = 0; t < behavior::kBehaviorClassCount; ++t) {
    for (int p = 0; p < behavior::kBehaviorClassCount; ++p) {
      out.add_confusion(confusion.count(static_cast<behavior::BehaviorLabel>(t), static_cast<behavior::BehaviorLabel>(p)));
    }
  }
  return out;
}

}  // namespace roadcast::offline
