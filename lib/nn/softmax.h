// Mode probabilities from logits: the softmax of each column, and the cross-entropy of the
// softmax against one label per column with its gradient (stream 1's mode-classification loss).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace roadcast::nn {

// Column-wise softmax of logits (K x batch), from each column's largest logit: no exp overflows.
Eigen::MatrixXd softmax(const Eigen::MatrixXd& logits);

// Mean over the batch of -log softmax(logits)(label_j, j); dlogits gets its gradient,
// (softmax - one-hot) / batch. With class_weights (one per row), the mean is weighted by each
// column's label's weight: inverse class frequencies make it the loss of balanced accuracy.
double cross_entropy(const Eigen::MatrixXd& logits, const std::vector<int>& labels, Eigen::MatrixXd& dlogits,
                     const std::vector<double>& class_weights = {});

}  // namespace roadcast::nn
