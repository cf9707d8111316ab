#include "nn/lstm_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roadcast::nn {
namespace {

Eigen::MatrixXd sigmoid(const Eigen::MatrixXd& z) { return (1.0 + (-z.array()).exp()).inverse().matrix(); }

}  // namespace

LstmLayer::LstmLayer(int input_size, int hidden_size, std::mt19937_64& rng, const std::string& name)
    : input_size_(input_size),
      hidden_size_(hidden_size),
      w_(name + ".W", 4 * hidden_size, input_size),
      u_(name + ".U", 4 * hidden_size, hidden_size),
      b_(name + ".b", 4 * hidden_size, 1) {
  if (input_size < 1 || hidden_size < 1) throw std::invalid_argument("LstmLayer: sizes must be positive");
  const double scale = 1.0 / std::sqrt(static_cast<double>(hidden_size));
  init_uniform(w_, scale, rng);
  init_uniform(u_, scale, rng);
  // Forget-gate bias 1: remember by default early in training (Jozefowicz et al. 2015).
  b_.value.block(hidden_size, 0, hidden_size, 1).setOnes();
}

LstmLayer::State LstmLayer::zero_state(Eigen::Index batch) const {
  return {Eigen::MatrixXd::Zero(hidden_size_, batch), Eigen::MatrixXd::Zero(hidden_size_, batch)};
}

std::vector<Eigen::MatrixXd> LstmLayer::forward(const std::vector<Eigen::MatrixXd>& inputs, const State& initial) {
  x_ = inputs;
  if (inputs.empty()) return recur(0, nullptr, initial);
  const Eigen::Index B = inputs.front().cols();
  // W x_t for every step in one product: [x_0 x_1 ...] is input x (T * B).
  Eigen::MatrixXd all_x(input_size_, static_cast<Eigen::Index>(inputs.size()) * B);
  for (std::size_t t = 0; t < inputs.size(); ++t) all_x.middleCols(static_cast<Eigen::Index>(t) * B, B) = inputs[t];
  const Eigen::MatrixXd wx = w_.value * all_x;
  return recur(
      inputs.size(), [&](std::size_t t) { return Eigen::Ref<const Eigen::MatrixXd>(wx.middleCols(static_cast<Eigen::Index>(t) * B, B)); },
      initial);
}

std::vector<Eigen::MatrixXd> LstmLayer::forward_repeated(const Eigen::MatrixXd& input, int steps, const State& initial) {
  x_.assign(static_cast<std::size_t>(std::max(steps, 0)), input);
  const Eigen::MatrixXd wx = w_.value * input;
  return recur(
      x_.size(), [&](std::size_t) { return Eigen::Ref<const Eigen::MatrixXd>(wx); }, initial);
}

std::vector<Eigen::MatrixXd> LstmLayer::recur(std::size_t T, const std::function<Eigen::Ref<const Eigen::MatrixXd>(std::size_t)>& wx,
                                              const State& initial) {
  const int H = hidden_size_;
  gates_.assign(T, {});
  c_.assign(T, {});
  tanh_c_.assign(T, {});
  h_prev_.assign(T, {});
  c_prev_.assign(T, {});
  std::vector<Eigen::MatrixXd> h(T);
  Eigen::MatrixXd hp = initial.h, cp = initial.c;
  for (std::size_t t = 0; t < T; ++t) {
    Eigen::MatrixXd z = wx(t) + u_.value * hp;
    z.colwise() += b_.value.col(0);
    const Eigen::Index B = z.cols();
    Eigen::MatrixXd g(4 * H, B);
    g.topRows(2 * H) = sigmoid(z.topRows(2 * H));                             // i, f
    g.middleRows(2 * H, H) = z.middleRows(2 * H, H).array().tanh().matrix();  // g
    g.bottomRows(H) = sigmoid(z.bottomRows(H));                               // o
    const Eigen::MatrixXd c = g.middleRows(H, H).cwiseProduct(cp) + g.topRows(H).cwiseProduct(g.middleRows(2 * H, H));
    const Eigen::MatrixXd tc = c.array().tanh().matrix();
    h[t] = g.bottomRows(H).cwiseProduct(tc);
    h_prev_[t] = hp;
    c_prev_[t] = cp;
    gates_[t] = std::move(g);
    c_[t] = c;
    tanh_c_[t] = tc;
    hp = h[t];
    cp = c;
  }
  final_ = {hp, cp};
  return h;
}

std::vector<Eigen::MatrixXd> LstmLayer::backward(const std::vector<Eigen::MatrixXd>& dh, const State& dfinal, State& dinitial) {
  const int H = hidden_size_;
  const std::size_t T = x_.size();
  std::vector<Eigen::MatrixXd> dx(T);
  Eigen::MatrixXd dh_next = dfinal.h, dc_next = dfinal.c;
  for (std::size_t s = T; s-- > 0;) {
    const Eigen::MatrixXd& g = gates_[s];
    const auto i = g.topRows(H), f = g.middleRows(H, H), gg = g.middleRows(2 * H, H), o = g.bottomRows(H);
    const Eigen::MatrixXd dht = (s < dh.size() && dh[s].size() > 0) ? Eigen::MatrixXd(dh[s] + dh_next) : dh_next;
    const Eigen::MatrixXd dc = dc_next + dht.cwiseProduct(o).cwiseProduct((1.0 - tanh_c_[s].array().square()).matrix());
    Eigen::MatrixXd dz(4 * H, g.cols());
    dz.topRows(H) = dc.cwiseProduct(gg).cwiseProduct(i.cwiseProduct((1.0 - i.array()).matrix()));
    dz.middleRows(H, H) = dc.cwiseProduct(c_prev_[s]).cwiseProduct(f.cwiseProduct((1.0 - f.array()).matrix()));
    dz.middleRows(2 * H, H) = dc.cwiseProduct(i).cwiseProduct((1.0 - gg.array().square()).matrix());
    dz.bottomRows(H) = dht.cwiseProduct(tanh_c_[s]).cwiseProduct(o.cwiseProduct((1.0 - o.array()).matrix()));
    w_.grad.noalias() += dz * x_[s].transpose();
    u_.grad.noalias() += dz * h_prev_[s].transpose();
    b_.grad += dz.rowwise().sum();
    dx[s] = w_.value.transpose() * dz;
    dh_next = u_.value.transpose() * dz;
    dc_next = dc.cwiseProduct(f);
  }
  dinitial = {dh_next, dc_next};
  return dx;
}

}  // namespace roadcast::nn
