#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "train/training_curves.h"

namespace roadcast::train {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The points of the polyline drawn for the legend entry `name`'s series (the k-th polyline).
std::size_t polyline_points(const std::string& svg, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= k; ++i) at = svg.find("<polyline", at + 1);
  const std::size_t from = svg.find("points=\"", at) + 8, to = svg.find('"', from);
  return count(svg.substr(from, to - from), ",");
}

TEST(TrainingCurves, LossAndErrorsAgainstTheStepWithTheKeptModelMarked) {
  std::vector<learned::CurvePoint> curve;
  for (int step : {30, 60, 90}) {
    learned::ValidationScore v{3.0 - step / 60.0, {{"ade_m", 1.0 / step}, {"fde_m", 2.0 / step}, {"min_fde_m", 1.5 / step}}};
    curve.push_back({step, step == 30 ? std::numeric_limits<double>::quiet_NaN() : 2.0, v});
  }
  const std::string loss = loss_curve_plot(curve, "nll", 60);
  EXPECT_NE(loss.find("training nll"), std::string::npos);
  EXPECT_NE(loss.find("validation nll"), std::string::npos);
  EXPECT_NE(loss.find("kept (step 60)"), std::string::npos);
  EXPECT_EQ(polyline_points(loss, 0), 2u) << "a validation before any training loss (the warm-up's) has no training point";
  EXPECT_EQ(polyline_points(loss, 1), 3u);
  const std::string errors = error_curve_plot(curve, 60);
  for (const char* name : {"validation ade_m", "validation fde_m", "validation min_fde_m", "kept (step 60)", "metres"}) {
    EXPECT_NE(errors.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(count(errors, "<polyline"), 4u) << "three errors and the marker";
  for (auto& p : curve) p.validation.errors.clear();
  EXPECT_TRUE(error_curve_plot(curve, 60).empty()) << "a stream without errors in metres draws none";
}

}  // namespace
}  // namespace roadcast::train
