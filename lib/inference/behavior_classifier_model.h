// The learned behavior classifier: a one-hidden-layer perceptron (tanh) from an agent's behavior
// features (behavior/behavior_features.h), standardised by the training set's mean and spread, to the
// logits of overspeeding, neutral and underspeeding (behavior::BehaviorLabel order). Small on purpose:
// 21 features, a few thousand weights, microseconds per agent. Model files of kind
// "behavior-mlp"; the file names its inputs, and a file of other features is refused.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "behavior/behavior_label.h"
#include "model.pb.h"
#include "nn/linear_layer.h"

namespace roadcast::inference {

inline constexpr const char* kBehaviorModelKind = "behavior-mlp";

struct FeatureScaling {
  Eigen::VectorXd mean;
  Eigen::VectorXd std;  // every entry positive
};

class BehaviorClassifierModel {
 public:
  // observed_steps and step_s: the window the features are computed over.
  BehaviorClassifierModel(int hidden_size, int observed_steps, double step_s, FeatureScaling scaling, std::uint64_t seed);
  static BehaviorClassifierModel from_file(const model::ModelFile& file);
  model::ModelFile to_file();

  // features: behavior::kBehaviorFeatureCount x batch, as behavior::behavior_features() computes them. Returns the
  // logits (behavior::kBehaviorClassCount x batch) and keeps what backward() needs.
  Eigen::MatrixXd forward(const Eigen::MatrixXd& features);
  void backward(const Eigen::MatrixXd& d_logits);
  // Per class (rows) and agent (columns); no state kept.
  Eigen::MatrixXd probabilities(const Eigen::MatrixXd& features) const;
  std::vector<nn::Parameter*> parameters();

  int hidden_size() const { return hidden_.output_size(); }
  int observed_steps() const { return observed_steps_; }
  double step_s() const { return step_s_; }

 private:
  Eigen::MatrixXd standardised(const Eigen::MatrixXd& features) const;
  Eigen::MatrixXd hidden_of(const Eigen::MatrixXd& standardised) const;

  int observed_steps_;
  double step_s_;
  FeatureScaling scaling_;
  std::mt19937_64 rng_;
  nn::LinearLayer hidden_, output_;
  Eigen::MatrixXd x_, h_;  // forward caches
};

// The most likely label of each column of probabilities.
behavior::BehaviorLabel most_likely(const Eigen::VectorXd& probabilities);

}  // namespace roadcast::inference
