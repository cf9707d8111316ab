#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "data/dataset_selection.h"
#include "eval/trajectory_evaluation.h"
#include "inference/behavior_classifier_model.h"
#include "inference/stream1_features.h"
#include "inference/stream1_model.h"
#include "nn/model_file.h"
#include "train/out_of_fold_calibration.h"
#include "train/scene_lanes.h"
#include "train/sigma_calibration.h"
#include "train/training_curves.h"
#include "train/training_setup.h"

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
  std::vector<train::CurvePoint> curve;
  for (int step : {30, 60, 90}) {
    train::ValidationScore v{3.0 - step / 60.0, {{"ade_m", 1.0 / step}, {"fde_m", 2.0 / step}, {"min_fde_m", 1.5 / step}}};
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

std::vector<core::Scene> scenes_named(const std::vector<std::string>& names) {
  std::vector<core::Scene> out(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) out[k].name = names[k];
  return out;
}

TEST(CalibrationFolds, EveryScenesInOneFoldDealtByNameEvenly) {
  const auto scenes = scenes_named({"e", "b", "g", "a", "d", "c", "f"});
  const auto folds = calibration_folds(scenes, 3);
  ASSERT_EQ(folds.size(), 3u);
  std::multiset<std::size_t> seen;
  for (const auto& f : folds) {
    EXPECT_GE(f.size(), 2u);
    EXPECT_LE(f.size(), 3u);
    seen.insert(f.begin(), f.end());
  }
  EXPECT_EQ(seen, (std::multiset<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(folds[0], (std::vector<std::size_t>{3, 4, 2})) << "a, d, g: dealt in the order of the names, not of the input";
  const auto reordered = calibration_folds(scenes_named({"a", "b", "c", "d", "e", "f", "g"}), 3);
  EXPECT_EQ(reordered[0], (std::vector<std::size_t>{0, 3, 6}));
  EXPECT_THROW(calibration_folds(scenes, 1), std::invalid_argument);
  EXPECT_THROW(calibration_folds(scenes, 8), std::invalid_argument);
}

config::TrainConfig small_synthetic_recipe() {
  config::TrainConfig c;
  config::DatasetSelection& d = *c.mutable_data();
  d.mutable_synthetic()->set_agents(12);
  d.mutable_synthetic()->set_duration_s(4);
  d.mutable_synthetic()->set_warmup_s(1);
  d.set_observed_steps(6);
  d.set_predicted_steps(4);
  d.set_window_stride(3);
  c.mutable_stream1()->set_hidden_size(6);
  c.mutable_stream1()->set_modes(2);
  c.mutable_schedule()->set_steps(30);
  c.mutable_schedule()->set_time_budget_s(0);
  return c;
}

// On synthetic data, stream 1's lanes can come from the synthetic road's own map, made in memory:
// every vehicle moving along the ring reads a path, every other agent none.
TEST(SceneLanes, TheSyntheticRoadsOwnMapGivesEveryMovingVehicleAPath) {
  config::TrainConfig config = small_synthetic_recipe();
  config::Stream1LanesConfig& lanes = *config.mutable_stream1()->mutable_lanes();
  lanes.set_paths(2);
  lanes.set_points(2);
  lanes.set_synthetic_road_map(true);
  const data::SelectedScenes scenes = data::select_scenes(config.data());
  const SceneLanes scene_lanes(config, {&scenes.train});
  EXPECT_NE(scene_lanes.summary().find("maps of 1 places (one map); 0 scenes without one"), std::string::npos) << scene_lanes.summary();
  inference::Stream1Geometry g;
  g.observed_steps = 6;
  g.predicted_steps = 4;
  g.lane_paths = 2;
  g.lane_points = 2;
  std::size_t vehicles = 0, with_a_path = 0, others_with_one = 0;
  for (const data::TrajectoryWindow& w : eval::windows_of(scenes.train, {6, 4, 3})) {
    const inference::Stream1Lanes* at = scene_lanes.of(w);
    ASSERT_NE(at, nullptr) << w.scene;
    inference::Stream1Observation o = inference::observe(w.observed_m, g);
    const bool vehicle = lanes::MapBasedPredictor::follows_lanes(w.cls);
    at->add_to(o, w.observed_m, g, vehicle);
    const bool present = o.lanes(inference::lane_slot_row(g, 0)) == 1.0;
    const double moved_m = (w.observed_m.col(w.observed_m.cols() - 1) - w.observed_m.col(0)).norm();
    if (vehicle && moved_m > 1.0) {
      ++vehicles;
      with_a_path += present;
    }
    if (!vehicle) others_with_one += present;
  }
  ASSERT_GT(vehicles, 100u);
  EXPECT_EQ(with_a_path, vehicles);
  EXPECT_EQ(others_with_one, 0u);
}

// Out of fold: one model per fold, each trained by the recipe on the other folds' scenes, so
// every training window is scored once; the factor lands in the file as the new sigma scale.
TEST(OutOfFoldCalibration, ScoresEveryTrainingWindowOnceWithAModelPerFold) {
  config::TrainConfig config = small_synthetic_recipe();
  config.mutable_stream1()->set_calibration_folds(2);
  const data::SelectedScenes scenes = data::select_scenes(config.data());
  ASSERT_EQ(scenes.train.size(), 4u);
  PreparedTraining prepared = prepare_training(config, scenes);
  train::Trainer trainer(config.schedule(), *prepared.task);
  const train::TrainingResult result = trainer.train([](const train::TrainingProgress&) {}, [](const model::ModelFile&) {});

  std::set<int> folds_seen;
  int last_step = 0;
  const FoldProgress progress = [&](int fold, int folds, const train::TrainingProgress& p) {
    EXPECT_EQ(folds, 2);
    folds_seen.insert(fold);
    last_step = p.step;
  };
  const inference::Stream1Geometry geometry = inference::Stream1Model::from_file(result.best).geometry();
  const OutOfFoldCorrection c = out_of_fold_sigma_correction(config, scenes, geometry, progress);
  EXPECT_EQ(folds_seen, (std::set<int>{0, 1}));
  EXPECT_EQ(last_step, 30) << "each fold model trains the recipe's steps";
  const data::WindowOptions options{6, 4, 3};
  EXPECT_EQ(c.windows, eval::windows_of(scenes.train, options).size());
  ASSERT_EQ(c.factor.size(), 4);
  EXPECT_TRUE((c.factor.array() > 0).all() && c.factor.allFinite());

  model::ModelFile validation_calibrated = result.best, out_of_fold = result.best;
  config::TrainConfig on_validation = config;
  on_validation.mutable_stream1()->set_calibration_folds(0);
  calibrate(on_validation, scenes, *prepared.task, validation_calibrated, progress);
  calibrate(config, scenes, *prepared.task, out_of_fold, progress);
  const Eigen::VectorXd scale = inference::Stream1Model::from_file(out_of_fold).sigma_scale();
  EXPECT_LT((scale - c.factor).cwiseAbs().maxCoeff(), 1e-12) << "the same folds, the same factor on an uncalibrated model";
  EXPECT_GT((scale - inference::Stream1Model::from_file(validation_calibrated).sigma_scale()).cwiseAbs().maxCoeff(), 1e-6)
      << "out of fold is not the validation windows' factor";

  config.mutable_stream1()->set_calibration_folds(1);
  EXPECT_THROW(prepare_training(config, scenes), std::runtime_error);
  config.mutable_stream1()->set_calibration_folds(5);
  EXPECT_THROW(prepare_training(config, scenes), std::runtime_error) << "more folds than training scenes";
}

// The behavior classifier trains on the selection's synthetic scenes and as many dense ones, each
// agent labelled by its style; recordings, which have no styles, are refused.
TEST(BehaviorTraining, FreeFlowAndDenseScenesOfKnownStylesLowerTheLoss) {
  config::TrainConfig config = small_synthetic_recipe();
  config.set_stream(config::TrainConfig::BEHAVIOR);
  config.mutable_behavior()->set_hidden_size(8);
  config.mutable_behavior()->set_sample_stride(5);
  config.mutable_schedule()->set_steps(300);
  config.mutable_schedule()->set_warm_up_steps(0);
  config.mutable_schedule()->set_checkpoint_every_steps(0);
  const data::SelectedScenes scenes = data::select_scenes(config.data());
  PreparedTraining prepared = prepare_training(config, scenes);
  EXPECT_EQ(prepared.label, "behavior");
  ASSERT_EQ(prepared.notes.size(), 2u);
  // 4 training scenes of 40 frames: windows of 6 end at frames 5, 10, ..., 35; 12 agents each.
  EXPECT_NE(prepared.notes[0].find("336 training samples"), std::string::npos) << prepared.notes[0];
  EXPECT_NE(prepared.notes[1].find("dense scenes (40 per km and lane): 336 training samples"), std::string::npos) << prepared.notes[1];
  EXPECT_EQ(prepared.task->train_size(), 672u);

  std::vector<std::size_t> all(prepared.task->train_size());
  std::iota(all.begin(), all.end(), 0);
  const double before = prepared.task->train_loss(all, false, false);
  train::Trainer trainer(config.schedule(), *prepared.task);
  const train::TrainingResult result = trainer.train([](const train::TrainingProgress&) {}, [](const model::ModelFile&) {});
  prepared.task->restore(result.best);
  EXPECT_LT(prepared.task->train_loss(all, false, false), 0.8 * before);
  EXPECT_EQ(prepared.task->selected_by(), "weighted_error");
  ASSERT_TRUE(result.best_validation.errors.count("weighted_error"));
  const inference::BehaviorClassifierModel model = inference::BehaviorClassifierModel::from_file(result.best);
  EXPECT_EQ(model.observed_steps(), 6);
  EXPECT_EQ(model.hidden_size(), 8);

  config.mutable_data()->add_path("recording.csv");
  try {
    prepare_training(config, scenes);
    ADD_FAILURE() << "recordings accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace roadcast::train
