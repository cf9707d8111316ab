#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "forecast/agent_frame.h"
#include "gradient_check.h"
#include "nn/encoder_decoder_inference.h"
#include "nn/gaussian_head.h"
#include "nn/lstm_encoder_decoder.h"
#include "nn/optimizer.h"

namespace roadcast::nn {
namespace {

double mean_nll(const std::vector<Eigen::MatrixXd>& raw, const std::vector<Eigen::MatrixXd>& target, std::vector<Eigen::MatrixXd>* draw) {
  double total = 0;
  for (std::size_t s = 0; s < raw.size(); ++s) {
    Eigen::MatrixXd d;
    total += gaussian_nll(raw[s], target[s], d) / static_cast<double>(raw.size());
    if (draw) draw->push_back(d / static_cast<double>(raw.size()));
  }
  return total;
}

// `count` matrices of rows x cols standard normal draws.
std::vector<Eigen::MatrixXd> standard_normal(int count, Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  std::vector<Eigen::MatrixXd> out;
  for (int k = 0; k < count; ++k) out.push_back(Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return n(rng); }));
  return out;
}

// Both decoders, with a summary head whose outputs enter the loss too (a weighted sum), so every
// path back into the encoder is checked.
class BothDecoders : public ::testing::TestWithParam<DecoderKind> {};

TEST_P(BothDecoders, GradientCheckThroughEncoderDecoderHeadAndSummary) {
  std::mt19937_64 rng(5);
  LstmEncoderDecoder model({2, 3, 4, 5, GetParam(), 2}, rng);
  const std::vector<Eigen::MatrixXd> obs = standard_normal(3, 2, 2, rng), target = standard_normal(4, 2, 2, rng);
  const Eigen::MatrixXd summary_weight = Eigen::MatrixXd::Random(2, 2);
  const auto loss = [&] {
    const double nll = mean_nll(model.forward(obs), target, nullptr);
    return nll + model.summary().cwiseProduct(summary_weight).sum();
  };
  std::vector<Eigen::MatrixXd> draw;
  mean_nll(model.forward(obs), target, &draw);
  model.backward(draw, summary_weight);
  for (Parameter* p : model.parameters()) {
    const Eigen::MatrixXd analytic = p->grad;
    const double worst = worst_relative_error(p->value, analytic, loss);
    // Central differences through exp and tanh of a deep composite: up to about 1e-4 is noise on
    // near-zero recurrent gradients, a wrong term is O(1).
    EXPECT_LT(worst, 1e-3) << p->name;
  }
}

// The serving path computes what the training forward does: to rounding in double, to float's
// precision in float; buffers kept from a larger batch do not leak into a smaller one.
TEST_P(BothDecoders, InferenceMatchesTheTrainingForwardInDoubleAndFloat) {
  std::mt19937_64 rng(9);
  LstmEncoderDecoder network({4, 7, 5, 10, GetParam(), 3}, rng);
  EncoderDecoderInference<double> in_double(network);
  EncoderDecoderInference<float> in_float(network);
  std::normal_distribution<double> n;
  for (const Eigen::Index batch : {6, 3, 6}) {
    std::vector<Eigen::MatrixXd> observed(8, Eigen::MatrixXd(4, batch));
    for (auto& m : observed)
      for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = 2 * n(rng);
    const std::vector<Eigen::MatrixXd> expected = network.forward(observed);
    auto xd = in_double.inputs(8, batch);
    auto xf = in_float.inputs(8, batch);
    for (Eigen::Index t = 0; t < 8; ++t) {
      xd.middleCols(t * batch, batch) = observed[static_cast<std::size_t>(t)];
      xf.middleCols(t * batch, batch) = observed[static_cast<std::size_t>(t)].cast<float>();
    }
    in_double.run();
    in_float.run();
    for (int s = 0; s < 5; ++s) {
      const Eigen::MatrixXd& e = expected[static_cast<std::size_t>(s)];
      const Eigen::MatrixXd got_double = in_double.step_outputs(s);
      const Eigen::MatrixXd got_float = in_float.step_outputs(s).cast<double>();
      ASSERT_EQ(got_double.rows(), 10);
      ASSERT_EQ(got_double.cols(), batch);
      EXPECT_LT((got_double - e).cwiseAbs().maxCoeff(), 1e-12) << "batch " << batch << " step " << s;
      EXPECT_LT((got_float - e).cwiseAbs().maxCoeff(), 1e-5) << "batch " << batch << " step " << s;
    }
    const Eigen::MatrixXd summary_double = in_double.summary();
    EXPECT_LT((summary_double - network.summary()).cwiseAbs().maxCoeff(), 1e-12) << "batch " << batch;
    EXPECT_LT((in_float.summary().cast<double>() - network.summary()).cwiseAbs().maxCoeff(), 1e-5) << "batch " << batch;
  }
}

// A reordered direct head serves the same outputs in the asked order; an order that is not a
// permutation, or one for a recurrent decoder, is refused.
TEST(EncoderDecoderInference, ReordersTheDirectHeadsOutputs) {
  std::mt19937_64 rng(4);
  LstmEncoderDecoder network({3, 6, 4, 5, DecoderKind::kDirect, 0}, rng);
  std::vector<int> reversed(20);
  for (int r = 0; r < 20; ++r) reversed[static_cast<std::size_t>(r)] = 19 - r;
  EncoderDecoderInference<double> plain(network), reordered(network, reversed);
  std::normal_distribution<double> n;
  const Eigen::MatrixXd x = Eigen::MatrixXd::NullaryExpr(3, 6 * 2, [&] { return n(rng); });
  plain.inputs(6, 2) = x;
  reordered.inputs(6, 2) = x;
  plain.run();
  reordered.run();
  const Eigen::MatrixXd want = plain.direct_outputs(), got = reordered.direct_outputs();
  ASSERT_EQ(got.rows(), 20);
  for (int r = 0; r < 20; ++r) EXPECT_EQ(got.row(r), want.row(19 - r)) << "row " << r;
  EXPECT_THROW(reordered.step_outputs(0), std::logic_error) << "steps are in the network's order";
  std::vector<int> repeated = reversed;
  repeated[3] = repeated[4];
  EXPECT_THROW(EncoderDecoderInference<double>(network, repeated), std::invalid_argument);
  EXPECT_THROW(EncoderDecoderInference<double>(network, std::vector<int>(19, 0)), std::invalid_argument);
  LstmEncoderDecoder recurrent({3, 6, 4, 5, DecoderKind::kRecurrent, 0}, rng);
  EXPECT_THROW(EncoderDecoderInference<double>(recurrent, reversed), std::invalid_argument);
}

// A context beside the sequence (stream 1's lanes): its ReLU layer and the heads' reading of it
// are checked by central differences, and served the same in double and float.
TEST(LstmEncoderDecoder, GradientCheckThroughAContext) {
  std::mt19937_64 rng(6);
  EncoderDecoderShape shape{2, 3, 4, 5, DecoderKind::kDirect, 2};
  shape.context_size = 4;
  shape.context_hidden_size = 3;
  LstmEncoderDecoder model(shape, rng);
  ASSERT_NE(model.context_encoder(), nullptr);
  EXPECT_EQ(model.head_input_size(), 3 + 3);
  EXPECT_TRUE(model.head().a().rightCols(3).isZero()) << "the heads start blind to the context";
  ASSERT_NE(model.summary_head(), nullptr);
  EXPECT_TRUE(model.summary_head()->a().rightCols(3).isZero());
  EXPECT_FALSE(model.head().a().leftCols(3).isZero());
  // Weights as training makes them, so that every path through the context is checked.
  for (Parameter* p : model.parameters()) {
    if (p->name.find("head.") != std::string::npos) p->value = 0.3 * Eigen::MatrixXd::Random(p->value.rows(), p->value.cols());
  }
  std::normal_distribution<double> n;
  const std::vector<Eigen::MatrixXd> obs = standard_normal(3, 2, 5, rng), target = standard_normal(4, 2, 5, rng);
  const Eigen::MatrixXd context = Eigen::MatrixXd::NullaryExpr(4, 5, [&] { return 2 * n(rng); });
  const Eigen::MatrixXd summary_weight = Eigen::MatrixXd::Random(2, 5);
  const auto loss = [&] {
    const double nll = mean_nll(model.forward(obs, context), target, nullptr);
    return nll + model.summary().cwiseProduct(summary_weight).sum();
  };
  std::vector<Eigen::MatrixXd> draw;
  mean_nll(model.forward(obs, context), target, &draw);
  model.backward(draw, summary_weight);
  bool context_checked = false;
  for (Parameter* p : model.parameters()) {
    context_checked = context_checked || p->name.rfind("context_encoder.", 0) == 0;
    EXPECT_GT(p->grad.cwiseAbs().maxCoeff(), 0.0) << p->name << " gets no gradient";
    EXPECT_LT(worst_relative_error(p->value, Eigen::MatrixXd(p->grad), loss), 1e-3) << p->name;
  }
  EXPECT_TRUE(context_checked);
  EXPECT_THROW(model.forward(obs), std::invalid_argument) << "a network with a context needs one";
  shape.decoder = DecoderKind::kRecurrent;
  EXPECT_THROW(LstmEncoderDecoder(shape, rng), std::invalid_argument) << "only the direct head reads a context";

  EncoderDecoderInference<double> in_double(model);
  EncoderDecoderInference<float> in_float(model);
  for (const Eigen::Index batch : {5, 2}) {
    const std::vector<Eigen::MatrixXd> o(obs.begin(), obs.end());
    std::vector<Eigen::MatrixXd> cut(3);
    for (int t = 0; t < 3; ++t) cut[static_cast<std::size_t>(t)] = o[static_cast<std::size_t>(t)].leftCols(batch);
    const std::vector<Eigen::MatrixXd> expected = model.forward(cut, context.leftCols(batch));
    auto xd = in_double.inputs(3, batch);
    auto xf = in_float.inputs(3, batch);
    for (Eigen::Index t = 0; t < 3; ++t) {
      xd.middleCols(t * batch, batch) = cut[static_cast<std::size_t>(t)];
      xf.middleCols(t * batch, batch) = cut[static_cast<std::size_t>(t)].cast<float>();
    }
    in_double.context() = context.leftCols(batch);
    in_float.context() = context.leftCols(batch).cast<float>();
    in_double.run();
    in_float.run();
    for (int s = 0; s < 4; ++s) {
      const Eigen::MatrixXd got_double = in_double.step_outputs(s), got_float = in_float.step_outputs(s).cast<double>();
      EXPECT_LT((got_double - expected[static_cast<std::size_t>(s)]).cwiseAbs().maxCoeff(), 1e-12) << "batch " << batch;
      EXPECT_LT((got_float - expected[static_cast<std::size_t>(s)]).cwiseAbs().maxCoeff(), 1e-4) << "batch " << batch;
    }
    const Eigen::MatrixXd summary_double = in_double.summary();
    EXPECT_LT((summary_double - model.summary()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Decoders, BothDecoders, ::testing::Values(DecoderKind::kRecurrent, DecoderKind::kDirect),
                         [](const auto& info) { return info.param == DecoderKind::kDirect ? "Direct" : "Recurrent"; });

// Agent-centric windows of the synthetic default: observed displacements in, future positions out.
struct Batch {
  std::vector<Eigen::MatrixXd> observed;  // per step, 2 x B
  std::vector<Eigen::MatrixXd> future;    // per step, 2 x B
};

Batch synthetic_batch(std::uint64_t seed, int windows) {
  config::SyntheticConfig c;
  c.set_agents(40);
  c.set_duration_s(6);
  c.set_warmup_s(10);
  c.set_seed(seed);
  const auto scene = data::generate_synthetic_scene(c).scene;
  const auto all = data::make_windows(scene, {10, 10, 10});
  const int B = std::min<int>(windows, static_cast<int>(all.size()));
  Batch b{std::vector<Eigen::MatrixXd>(9, Eigen::MatrixXd(2, B)), std::vector<Eigen::MatrixXd>(10, Eigen::MatrixXd(2, B))};
  for (int k = 0; k < B; ++k) {
    const auto& w = all[static_cast<std::size_t>(k)];
    const auto frame = forecast::AgentFrameTransform::from_positions(w.observed_m, 1);
    for (int t = 1; t < 10; ++t) {
      b.observed[t - 1].col(k) = frame.to_agent(w.observed_m.col(t)) - frame.to_agent(w.observed_m.col(t - 1));
    }
    for (int s = 0; s < 10; ++s) b.future[s].col(k) = frame.to_agent(w.future_m.col(s));
  }
  return b;
}

TEST(LstmEncoderDecoder, LearnsSyntheticTrafficReproducibly) {
  const Batch train = synthetic_batch(1, 64);
  auto run = [&](int steps) {
    std::mt19937_64 rng(11);
    LstmEncoderDecoder model({2, 16, 10, 5}, rng);
    Adam adam(model.parameters(), 1e-2);
    std::vector<double> losses;
    for (int s = 0; s < steps; ++s) {
      std::vector<Eigen::MatrixXd> draw;
      losses.push_back(mean_nll(model.forward(train.observed), train.future, &draw));
      model.backward(draw);
      clip_gradients(model.parameters(), 10.0);
      adam.step();
    }
    return losses;
  };
  const auto losses = run(300);
  EXPECT_LT(losses.back(), losses.front() - 3.0) << "NLL from " << losses.front() << " to " << losses.back();
  EXPECT_EQ(losses, run(300)) << "the same seed trains the same";
}

}  // namespace
}  // namespace roadcast::nn
