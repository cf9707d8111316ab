#include "inference/behavior_classifier_model.h"

#include <stdexcept>
#include <string>

#include "behavior/behavior_features.h"
#include "nn/model_file.h"
#include "nn/softmax.h"

namespace roadcast::inference {
namespace {

constexpr int kFeatures = static_cast<int>(behavior::kBehaviorFeatureCount);

std::vector<double> to_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

BehaviorClassifierModel::BehaviorClassifierModel(int hidden_size, int observed_steps, double step_s, FeatureScaling scaling,
                                                 std::uint64_t seed)
    : observed_steps_(observed_steps),
      step_s_(step_s),
      scaling_(std::move(scaling)),
      rng_(seed),
      hidden_(kFeatures, hidden_size, rng_, "behavior.hidden"),
      output_(hidden_size, behavior::kBehaviorClassCount, rng_, "behavior.output") {
  if (observed_steps < 4 || !(step_s > 0))
    throw std::invalid_argument("behavior model: needs 4 observed steps at least and a positive step");
  if (scaling_.mean.size() != kFeatures || scaling_.std.size() != kFeatures || !(scaling_.std.array() > 0).all() ||
      !scaling_.mean.allFinite() || !scaling_.std.allFinite()) {
    throw std::invalid_argument("behavior model: a finite mean and a positive spread per feature");
  }
}

BehaviorClassifierModel BehaviorClassifierModel::from_file(const model::ModelFile& file) {
  const model::Architecture& a = file.architecture();
  const std::string name = "model '" + file.model_id() + "'";
  if (a.kind() != kBehaviorModelKind) throw std::runtime_error(name + " is a '" + a.kind() + "', not a " + kBehaviorModelKind);
  const auto& names = behavior::behavior_feature_names();
  if (a.input_names_size() != kFeatures) {
    throw std::runtime_error(name + ": " + std::to_string(a.input_names_size()) + " inputs, this build computes " +
                             std::to_string(kFeatures) + " behavior features");
  }
  for (int i = 0; i < kFeatures; ++i) {
    if (a.input_names(i) != names[static_cast<std::size_t>(i)]) {
      throw std::runtime_error(name + ": input " + std::to_string(i) + " is '" + a.input_names(i) + "', this build computes '" +
                               std::string(names[static_cast<std::size_t>(i)]) + "'");
    }
  }
  const model::Normalization& n = file.normalization();
  if (n.input_mean_size() != kFeatures || n.input_std_size() != kFeatures)
    throw std::runtime_error(name + ": its input scaling is incomplete");
  FeatureScaling s{Eigen::Map<const Eigen::VectorXd>(n.input_mean().data(), kFeatures),
                   Eigen::Map<const Eigen::VectorXd>(n.input_std().data(), kFeatures)};
  try {
    BehaviorClassifierModel m(static_cast<int>(a.hidden_size()), static_cast<int>(a.observed_steps()), a.step_s(), std::move(s), 0);
    nn::restore_parameters(file, m.parameters());
    return m;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(name + ": " + e.what());
  }
}

model::ModelFile BehaviorClassifierModel::to_file() {
  model::ModelFile f;
  model::Architecture& a = *f.mutable_architecture();
  a.set_kind(kBehaviorModelKind);
  a.set_input_size(static_cast<std::uint32_t>(kFeatures));
  a.set_hidden_size(static_cast<std::uint32_t>(hidden_size()));
  a.set_observed_steps(static_cast<std::uint32_t>(observed_steps_));
  a.set_step_s(step_s_);
  for (std::string_view n : behavior::behavior_feature_names()) a.add_input_names(std::string(n));
  for (double v : to_vector(scaling_.mean)) f.mutable_normalization()->add_input_mean(v);
  for (double v : to_vector(scaling_.std)) f.mutable_normalization()->add_input_std(v);
  nn::store_parameters(parameters(), f);
  return f;
}

Eigen::MatrixXd BehaviorClassifierModel::standardised(const Eigen::MatrixXd& features) const {
  if (features.rows() != kFeatures) throw std::invalid_argument("behavior model: features of another width");
  return (features.colwise() - scaling_.mean).array().colwise() / scaling_.std.array();
}

Eigen::MatrixXd BehaviorClassifierModel::hidden_of(const Eigen::MatrixXd& x) const { return hidden_.forward(x).array().tanh().matrix(); }

Eigen::MatrixXd BehaviorClassifierModel::forward(const Eigen::MatrixXd& features) {
  x_ = standardised(features);
  h_ = hidden_of(x_);
  return output_.forward(h_);
}

void BehaviorClassifierModel::backward(const Eigen::MatrixXd& d_logits) {
  const Eigen::MatrixXd dh = output_.backward(h_, d_logits);
  hidden_.backward(x_, (dh.array() * (1.0 - h_.array().square())).matrix());
}

Eigen::MatrixXd BehaviorClassifierModel::probabilities(const Eigen::MatrixXd& features) const {
  return nn::softmax(output_.forward(hidden_of(standardised(features))));
}

std::vector<nn::Parameter*> BehaviorClassifierModel::parameters() {
  std::vector<nn::Parameter*> p = hidden_.parameters();
  for (nn::Parameter* q : output_.parameters()) p.push_back(q);
  return p;
}

behavior::BehaviorLabel most_likely(const Eigen::VectorXd& probabilities) {
  Eigen::Index best = 0;
  probabilities.maxCoeff(&best);
  return static_cast<behavior::BehaviorLabel>(best);
}

}  // namespace roadcast::inference
