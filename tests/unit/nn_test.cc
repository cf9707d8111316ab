#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "gradient_check.h"
#include "nn/flush_subnormals.h"
#include "nn/gaussian_head.h"
#include "nn/linear_layer.h"
#include "nn/lstm_layer.h"
#include "nn/optimizer.h"
#include "nn/softmax.h"

namespace roadcast::nn {
namespace {

Eigen::MatrixXd random_matrix(Eigen::Index r, Eigen::Index c, std::mt19937_64& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
  return m;
}

// Through volatiles, so that the compiler cannot fold the product at build time.
float product(float a, float b) {
  volatile float x = a, y = b;
  return x * y;
}

TEST(FlushSubnormals, FlushesInItsScopeOnlyAndRestoresTheModeAfter) {
  if (!FlushSubnormals::supported()) GTEST_SKIP() << "this CPU's flush-to-zero mode is not known to RoadCast";
  const float subnormal = std::numeric_limits<float>::denorm_min() * 1000.0f;
  ASSERT_GT(product(1e-30f, 1e-10f), 0.0f) << "subnormal results before the scope";
  ASSERT_GT(product(subnormal, 1.0f), 0.0f);
  {
    const FlushSubnormals flush;
    EXPECT_EQ(product(1e-30f, 1e-10f), 0.0f) << "a subnormal result";
    EXPECT_EQ(product(subnormal, 1.0f), 0.0f) << "a subnormal operand";
    EXPECT_FLOAT_EQ(product(1e-20f, 1e-10f), 1e-30f) << "normal numbers are untouched";
    { const FlushSubnormals nested; }
    EXPECT_EQ(product(1e-30f, 1e-10f), 0.0f) << "a nested scope restores the outer one's mode";
  }
  EXPECT_GT(product(1e-30f, 1e-10f), 0.0f) << "subnormal results after the scope";
  EXPECT_GT(product(subnormal, 1.0f), 0.0f);
}

TEST(GradientCheck, LinearLayer) {
  std::mt19937_64 rng(1);
  LinearLayer layer(4, 3, rng);
  Eigen::MatrixXd x = random_matrix(4, 5, rng);
  const Eigen::MatrixXd r = random_matrix(3, 5, rng);
  const auto loss = [&] { return layer.forward(x).cwiseProduct(r).sum(); };
  const Eigen::MatrixXd dx = layer.backward(x, r);
  for (Parameter* p : layer.parameters()) EXPECT_LT(worst_relative_error(p->value, p->grad, loss), 1e-7) << p->name;
  EXPECT_LT(worst_relative_error(x, dx, loss), 1e-7);
}

TEST(GradientCheck, LstmLayerThroughTimeAndStates) {
  std::mt19937_64 rng(2);
  const int I = 3, H = 4, B = 2, T = 5;
  LstmLayer lstm(I, H, rng);
  std::vector<Eigen::MatrixXd> x;
  std::vector<Eigen::MatrixXd> r;
  for (int t = 0; t < T; ++t) {
    x.push_back(random_matrix(I, B, rng));
    r.push_back(random_matrix(H, B, rng));
  }
  LstmLayer::State init{random_matrix(H, B, rng, 0.5), random_matrix(H, B, rng, 0.5)};
  const Eigen::MatrixXd rh = random_matrix(H, B, rng), rc = random_matrix(H, B, rng);
  // Loss reads every h_t and the final (h, c), as an encoder feeding a decoder would.
  const auto loss = [&] {
    const auto h = lstm.forward(x, init);
    double l = 0;
    for (int t = 0; t < T; ++t) l += h[t].cwiseProduct(r[t]).sum();
    return l + lstm.final_state().h.cwiseProduct(rh).sum() + lstm.final_state().c.cwiseProduct(rc).sum();
  };
  loss();
  LstmLayer::State dinit;
  const auto dx = lstm.backward(r, {rh, rc}, dinit);
  for (Parameter* p : lstm.parameters()) {
    const Eigen::MatrixXd analytic = p->grad;
    EXPECT_LT(worst_relative_error(p->value, analytic, loss), 1e-6) << p->name;
  }
  for (int t = 0; t < T; ++t) EXPECT_LT(worst_relative_error(x[t], dx[t], loss), 1e-6) << "input " << t;
  EXPECT_LT(worst_relative_error(init.h, dinit.h, loss), 1e-6);
  EXPECT_LT(worst_relative_error(init.c, dinit.c, loss), 1e-6);
}

TEST(LstmLayer, RepeatedInputEqualsTheInputCopiedPerStep) {
  std::mt19937_64 rng(8);
  LstmLayer lstm(3, 4, rng);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 5);
  const auto start = lstm.zero_state(5);
  const auto copied = lstm.forward(std::vector<Eigen::MatrixXd>(6, x), start);
  const std::vector<Eigen::MatrixXd> dh(6, Eigen::MatrixXd::Ones(4, 5));
  LstmLayer::State d0;
  const auto dx_copied = lstm.backward(dh, lstm.zero_state(5), d0);
  std::vector<Eigen::MatrixXd> grads_copied;
  for (Parameter* p : lstm.parameters()) {
    grads_copied.push_back(p->grad);
    p->zero_grad();
  }
  const auto repeated = lstm.forward_repeated(x, 6, start);
  const auto dx_repeated = lstm.backward(dh, lstm.zero_state(5), d0);
  ASSERT_EQ(repeated.size(), 6u);
  for (std::size_t t = 0; t < 6; ++t) {
    EXPECT_LT((repeated[t] - copied[t]).norm(), 1e-12);
    EXPECT_LT((dx_repeated[t] - dx_copied[t]).norm(), 1e-12);
  }
  for (std::size_t k = 0; k < grads_copied.size(); ++k) EXPECT_LT((lstm.parameters()[k]->grad - grads_copied[k]).norm(), 1e-12);
}

TEST(GradientCheck, GaussianNllAndMse) {
  std::mt19937_64 rng(3);
  Eigen::MatrixXd raw = random_matrix(5, 6, rng, 0.7);
  const Eigen::MatrixXd target = random_matrix(2, 6, rng, 2.0);
  Eigen::MatrixXd draw, scratch;
  gaussian_nll(raw, target, draw);
  EXPECT_LT(worst_relative_error(raw, draw, [&] { return gaussian_nll(raw, target, scratch); }), 1e-6);
  Eigen::MatrixXd pred = random_matrix(2, 6, rng), dpred;
  mse(pred, target, dpred);
  EXPECT_LT(worst_relative_error(pred, dpred, [&] { return mse(pred, target, scratch); }), 1e-7);
}

// Class weights: a label's weight counts as that many copies of its columns, and the gradient is
// the weighted mean's.
TEST(CrossEntropy, ClassWeightsCountAsCopiesOfTheirSamples) {
  std::mt19937_64 rng(3);
  Eigen::MatrixXd logits = random_matrix(3, 4, rng);
  const std::vector<int> labels = {0, 2, 2, 1};
  Eigen::MatrixXd d, d_copies;
  const double weighted = cross_entropy(logits, labels, d, {2.0, 1.0, 1.0});
  Eigen::MatrixXd copies(3, 5);
  copies << logits, logits.col(0);
  EXPECT_NEAR(weighted, cross_entropy(copies, {0, 2, 2, 1, 0}, d_copies), 1e-12);
  EXPECT_NEAR(cross_entropy(logits, labels, d_copies, {1.0, 1.0, 1.0}), cross_entropy(logits, labels, d_copies), 1e-15);
  cross_entropy(logits, labels, d, {2.0, 0.5, 1.0});
  const auto loss = [&] {
    Eigen::MatrixXd unused;
    return cross_entropy(logits, labels, unused, {2.0, 0.5, 1.0});
  };
  EXPECT_LT(worst_relative_error(logits, d, loss), 1e-7);
  EXPECT_THROW(cross_entropy(logits, labels, d, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(cross_entropy(logits, labels, d, {0.0, 0.0, 0.0}), std::invalid_argument);
}

TEST(GaussianHead, KnownValuesAndStability) {
  Eigen::MatrixXd raw = Eigen::MatrixXd::Zero(5, 1), target = Eigen::MatrixXd::Zero(2, 1), d;
  EXPECT_NEAR(gaussian_nll(raw, target, d), std::log(2 * M_PI), 1e-12) << "unit Gaussian at its mean";
  raw(2, 0) = std::log(2.0);
  target(0, 0) = 2.0;  // one sigma away in x
  EXPECT_NEAR(gaussian_nll(raw, target, d), std::log(2 * M_PI) + std::log(2.0) + 0.5, 1e-12);
  raw << 1e3, -1e3, -30, 30, 50;  // tiny and huge sigma, rho saturated
  EXPECT_TRUE(std::isfinite(gaussian_nll(raw, target, d)));
  EXPECT_TRUE(d.allFinite());
  const Gaussian2 g = gaussian_from_raw(Eigen::VectorXd(raw.col(0)));
  EXPECT_LT(g.rho, 1.0);
  EXPECT_THROW(gaussian_nll(Eigen::MatrixXd::Zero(4, 1), target, d), std::invalid_argument);
}

// A tiny LSTM + linear model learns to continue sine waves; the same seed trains the same.
std::vector<double> train_sine(std::uint64_t seed, int steps, bool rmsprop) {
  std::mt19937_64 rng(seed);
  LstmLayer lstm(1, 8, rng);
  LinearLayer out(8, 1, rng);
  std::vector<Parameter*> params = lstm.parameters();
  for (Parameter* p : out.parameters()) params.push_back(p);
  std::unique_ptr<Optimizer> opt =
      rmsprop ? std::unique_ptr<Optimizer>(new RmsProp(params, 5e-3)) : std::unique_ptr<Optimizer>(new Adam(params, 1e-2));
  const int T = 12, B = 4;
  std::vector<Eigen::MatrixXd> x(T, Eigen::MatrixXd(1, B)), y(T, Eigen::MatrixXd(1, B));
  for (int b = 0; b < B; ++b) {
    for (int t = 0; t < T; ++t) {
      x[t](0, b) = std::sin(0.5 * t + b);
      y[t](0, b) = std::sin(0.5 * (t + 1) + b);
    }
  }
  std::vector<double> losses;
  for (int s = 0; s < steps; ++s) {
    const auto h = lstm.forward(x, lstm.zero_state(B));
    std::vector<Eigen::MatrixXd> dh(T);
    double loss = 0;
    for (int t = 0; t < T; ++t) {
      Eigen::MatrixXd d;
      loss += mse(out.forward(h[t]), y[t], d) / T;
      dh[t] = out.backward(h[t], d / T);
    }
    LstmLayer::State dinit;
    lstm.backward(dh, lstm.zero_state(B), dinit);
    clip_gradients(params, 5.0);
    opt->step();
    losses.push_back(loss);
  }
  return losses;
}

TEST(Training, TinyModelOverfitsTinySetReproducibly) {
  const auto a = train_sine(7, 2000, false);
  EXPECT_LT(a.back(), a.front() / 100) << "first " << a.front() << " last " << a.back();
  EXPECT_EQ(a, train_sine(7, 2000, false)) << "a fixed seed trains the same, bit for bit";
  const auto r = train_sine(7, 2000, true);
  EXPECT_LT(r.back(), r.front() / 20) << "RMSprop learns too: first " << r.front() << " last " << r.back();
}

TEST(Optimizer, ClipGradientsBoundsTheGlobalNorm) {
  Parameter a("a", 2, 1), b("b", 1, 1);
  a.grad << 3, 0;
  b.grad << 4;
  EXPECT_DOUBLE_EQ(clip_gradients({&a, &b}, 1.0), 5.0);
  EXPECT_NEAR(std::sqrt(a.grad.squaredNorm() + b.grad.squaredNorm()), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.grad(0, 0), 0.6);
}

}  // namespace
}  // namespace roadcast::nn
