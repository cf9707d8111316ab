// The PyTorch yardstick trains RoadCast's own stream 1 network: a model it writes forecasts in
// RoadCast what it forecast in PyTorch. Without that the yardstick's figures would say nothing of
// RoadCast's trainer. Runs tools/train/stream1_yardstick.py (Debian's python3-torch) for seconds.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "inference/stream1_model.h"
#include "nn/model_file.h"
#include "train/stream1_sample.h"
#include "train/stream1_sample_export.h"
#include "util/child_process.h"

namespace roadcast {
namespace {

std::vector<double> numbers(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

// Map-free, and with lanes whose first slot's path is a mode's reference (modes on paths).
class Stream1Yardstick : public ::testing::TestWithParam<bool> {};

TEST_P(Stream1Yardstick, ItsModelForecastsInRoadCastWhatItForecastInPyTorch) {
  const bool lanes = GetParam();
  config::SyntheticConfig c;
  c.set_agents(30);
  c.set_duration_s(8);
  c.set_warmup_s(10);
  const auto windows = data::make_windows(data::generate_synthetic_scene(c).scene, {8, 6, 3});
  inference::Stream1Geometry g{8, 6, 0.1, 3, 2, true};
  if (lanes) {
    g.lane_paths = 2;
    g.lane_points = 3;
    g.lane_modes = true;
  }
  auto samples = train::make_stream1_samples(windows, g);
  ASSERT_GE(samples.size(), 20u);
  // Lanes as a map would give them: a path ahead bending by the sample's own amount, and in
  // every other sample a second one; their content is the test's, their arithmetic the point.
  for (std::size_t k = 0; lanes && k < samples.size(); ++k) {
    Eigen::VectorXd& l = samples[k].observation.lanes;
    const double bend = 0.1 * static_cast<double>(k % 5), speed = samples[k].observation.velocity_mps.x();
    for (int p = 0; p < (k % 2 == 0 ? 2 : 1); ++p) {
      l(p * 8) = 1.0;
      l(p * 8 + 1) = p == 0 ? 0.8 : 0.2;
      for (int q = 0; q < 3; ++q) {
        const double t_s = 0.1 * (inference::lane_point_step(g, q) + 1);
        l(p * 8 + 2 + 2 * q) = speed * t_s;
        l(p * 8 + 3 + 2 * q) = (p == 0 ? bend : -bend) * t_s * t_s;
      }
    }
  }
  const std::vector<train::Stream1Sample> train(samples.begin() + 10, samples.end()), validation(samples.begin(), samples.begin() + 10);
  inference::Stream1Model untrained(g, {12, 3, nn::DecoderKind::kDirect, 5}, 1);
  untrained.set_normalization(train::fit_normalization(train, untrained.geometry()));
  const std::string work = ::testing::TempDir() + "/yardstick_test" + (lanes ? "_lanes" : "");
  std::filesystem::remove_all(work);
  train::export_stream1_samples(train, validation, g, untrained.to_file(), work + "/samples");

  util::ChildProcess yardstick("/usr/bin/python3",
                               {ROADCAST_SOURCE_DIR "/tools/train/stream1_yardstick.py", "--samples", work + "/samples", "--out",
                                work + "/pytorch.rcmodel", "--seconds", "3", "--validate-every", "1", "--golden", work + "/golden.txt"},
                               work + "/yardstick.log", true);
  const auto code = yardstick.wait(std::chrono::minutes(2));
  std::ifstream log_file(work + "/yardstick.log");
  const std::string log((std::istreambuf_iterator<char>(log_file)), std::istreambuf_iterator<char>());
  ASSERT_EQ(code, 0) << log;

  inference::Stream1Model trained = inference::Stream1Model::from_file(nn::read_model_file(work + "/pytorch.rcmodel"));
  std::vector<const inference::Stream1Observation*> batch;
  for (const auto& s : validation) batch.push_back(&s.observation);
  const std::vector<Eigen::MatrixXd> out = trained.forward(batch);
  // Trained: not the untrained model's forecast.
  EXPECT_NE(out[0], untrained.forward(batch)[0]);

  std::ifstream golden(work + "/golden.txt");
  std::string line;
  std::getline(golden, line);  // its comment
  int compared = 0;
  for (Eigen::Index j = 0; j < 8; ++j) {
    ASSERT_TRUE(std::getline(golden, line)) << "sample " << j;
    const std::vector<double> logits = numbers(line);
    ASSERT_TRUE(std::getline(golden, line)) << "sample " << j;
    const std::vector<double> means = numbers(line);
    ASSERT_EQ(logits.size(), 3u);
    ASSERT_EQ(means.size(), 3u * 6 * 2);
    // PyTorch ran in float32, RoadCast in double: equal to float precision.
    for (int m = 0; m < 3; ++m) EXPECT_NEAR(trained.mode_logits()(m, j), logits[static_cast<std::size_t>(m)], 1e-4) << "sample " << j;
    for (int m = 0; m < 3; ++m) {
      for (int s = 0; s < 6; ++s) {
        for (int k = 0; k < 2; ++k) {
          const double mine = out[static_cast<std::size_t>(s)](inference::kGaussianOutputs * m + k, j);
          EXPECT_NEAR(mine, means[static_cast<std::size_t>((m * 6 + s) * 2 + k)], 1e-4 * (1 + std::abs(mine)))
              << "sample " << j << " mode " << m << " step " << s;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 8 * 3 * 6 * 2);
}

INSTANTIATE_TEST_SUITE_P(Lanes, Stream1Yardstick, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "WithLanesAndModesOnPaths" : "MapFree"; });

}  // namespace
}  // namespace roadcast
