// Training cost: one step (forward, loss and its gradient, backward through time, Adam) of each
// stream's network on a batch of 64 sequences, with the shapes roadcast-train uses (stream 1: 19
// input steps of 4 features, hidden 48, 30 future steps of 5 Gaussian outputs, NLL; stream 2: 20
// steps of k = 4 spectral coordinates, hidden 32, 30 future steps, MSE). items_per_second is
// sequences per second: the figure tools/train/pytorch_yardstick.py measures for PyTorch.
// Run: build/tests/bench/bench_training
#include <random>

#include <benchmark/benchmark.h>

#include "nn/gaussian_head.h"
#include "nn/lstm_encoder_decoder.h"
#include "nn/optimizer.h"

namespace {

using namespace roadcast;

constexpr int kBatch = 64;

std::vector<Eigen::MatrixXd> random_steps(int steps, int rows, std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  std::vector<Eigen::MatrixXd> out(static_cast<std::size_t>(steps), Eigen::MatrixXd(rows, kBatch));
  for (auto& m : out) m = m.unaryExpr([&](double) { return n(rng); });
  return out;
}

// loss(raw step, target step, d raw) -> loss value
template <typename Loss>
void train_steps(benchmark::State& state, int input, int hidden, int observed, int output, int target_rows, Loss loss) {
  std::mt19937_64 rng(1);
  nn::LstmEncoderDecoder network({input, hidden, 30, output}, rng);
  nn::Adam adam(network.parameters(), 1e-3);
  const auto x = random_steps(observed, input, rng);
  const auto y = random_steps(30, target_rows, rng);
  for (auto _ : state) {
    const std::vector<Eigen::MatrixXd> raw = network.forward(x);
    std::vector<Eigen::MatrixXd> draw(raw.size());
    double total = 0;
    for (std::size_t s = 0; s < raw.size(); ++s) {
      total += loss(raw[s], y[s], draw[s]);
      draw[s] /= static_cast<double>(raw.size());
    }
    network.backward(draw);
    adam.step();
    benchmark::DoNotOptimize(total);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kBatch);
}

void Stream1TrainStep(benchmark::State& state) {
  train_steps(state, 4, 48, 19, 5, 2, [](const Eigen::MatrixXd& raw, const Eigen::MatrixXd& y, Eigen::MatrixXd& d) {
    return nn::gaussian_nll(raw, y, d);
  });
}
BENCHMARK(Stream1TrainStep)->Unit(benchmark::kMillisecond);

void Stream2TrainStep(benchmark::State& state) {
  train_steps(state, 4, 32, 20, 4, 4, [](const Eigen::MatrixXd& raw, const Eigen::MatrixXd& y, Eigen::MatrixXd& d) {
    return nn::mse(raw, y, d);
  });
}
BENCHMARK(Stream2TrainStep)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
