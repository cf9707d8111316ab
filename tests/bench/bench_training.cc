// Training cost: one step (forward, loss and its gradient, backward through time, Adam) of each
// stream's network as roadcast-train builds it, on batches of 64, 256 and 1,024 sequences.
// Stream 1: the served network, 19 input steps of 4 features, hidden 48, the direct head emitting
// 30 future steps of 6 modes' Gaussians at once and the modes' logits; its loss here is every
// mode's Gaussian NLL (averaged) plus the logits' cross-entropy against mode 0: the same products
// as roadcast-train's winner takes all, which picks one mode's gradient a sample, and a loss a
// yardstick can copy exactly. Stream 2: 20 steps of k = 4 spectral coordinates, hidden 32, the
// direct head, 30 future steps, MSE. items_per_second is sequences per second, the figure
// tools/train/pytorch_yardstick.py measures for PyTorch on the same networks and losses.
// Run: build/bin/bench_training
#include <random>

#include <benchmark/benchmark.h>

#include "nn/gaussian_head.h"
#include "nn/lstm_encoder_decoder.h"
#include "nn/optimizer.h"
#include "nn/softmax.h"

namespace {

using namespace roadcast;

constexpr int kFutureSteps = 30;
constexpr int kModes = 6;
constexpr int kGaussianOutputs = 5;

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::MatrixXd(rows, cols).unaryExpr([&](double) { return n(rng); });
}

std::vector<Eigen::MatrixXd> random_steps(int steps, Eigen::Index rows, Eigen::Index batch, std::mt19937_64& rng) {
  std::vector<Eigen::MatrixXd> out;
  for (int s = 0; s < steps; ++s) out.push_back(random_matrix(rows, batch, rng));
  return out;
}

void Stream1TrainStep(benchmark::State& state) {
  const Eigen::Index batch = state.range(0);
  std::mt19937_64 rng(1);
  nn::LstmEncoderDecoder network({4, 48, kFutureSteps, kGaussianOutputs * kModes, nn::DecoderKind::kDirect, kModes}, rng);
  nn::Adam adam(network.parameters(), 1e-3);
  const auto x = random_steps(19, 4, batch, rng);
  const auto y = random_steps(kFutureSteps, 2, batch, rng);
  const std::vector<int> labels(static_cast<std::size_t>(batch), 0);
  Eigen::MatrixXd d_mode, d_logits;
  for (auto _ : state) {
    const std::vector<Eigen::MatrixXd>& raw = network.forward(x);
    std::vector<Eigen::MatrixXd> draw(raw.size(), Eigen::MatrixXd(kGaussianOutputs * kModes, batch));
    double total = 0;
    for (std::size_t s = 0; s < raw.size(); ++s) {
      for (int m = 0; m < kModes; ++m) {
        total += nn::gaussian_nll(raw[s].middleRows(kGaussianOutputs * m, kGaussianOutputs), y[s], d_mode);
        draw[s].middleRows(kGaussianOutputs * m, kGaussianOutputs) = d_mode / static_cast<double>(raw.size() * kModes);
      }
    }
    total += nn::cross_entropy(network.summary(), labels, d_logits);
    network.backward(draw, d_logits);
    adam.step();
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * batch);
}
BENCHMARK(Stream1TrainStep)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

void Stream2TrainStep(benchmark::State& state) {
  const Eigen::Index batch = state.range(0);
  std::mt19937_64 rng(1);
  nn::LstmEncoderDecoder network({4, 32, kFutureSteps, 4, nn::DecoderKind::kDirect}, rng);
  nn::Adam adam(network.parameters(), 1e-3);
  const auto x = random_steps(20, 4, batch, rng);
  const auto y = random_steps(kFutureSteps, 4, batch, rng);
  for (auto _ : state) {
    const std::vector<Eigen::MatrixXd>& raw = network.forward(x);
    std::vector<Eigen::MatrixXd> draw(raw.size());
    double total = 0;
    for (std::size_t s = 0; s < raw.size(); ++s) {
      total += nn::mse(raw[s], y[s], draw[s]);
      draw[s] /= static_cast<double>(raw.size());
    }
    network.backward(draw);
    adam.step();
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * batch);
}
BENCHMARK(Stream2TrainStep)->Arg(64)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
