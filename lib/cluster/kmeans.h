// k-means (Lloyd) with k-means++ seeding and a fixed seed: the same input gives the same clusters.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace roadcast::cluster {

struct KMeansResult {
  std::vector<int> labels;  // per point, in [0, k)
  Eigen::MatrixXd centres;  // k x d
  double inertia = 0.0;     // sum of squared distances to the assigned centre
  int iterations = 0;
};

struct KMeansOptions {
  std::uint64_t seed = 1;
  int max_iterations = 100;
  int restarts = 4;  // best inertia of this many seeded runs
};

// points: n x d. k is clamped to the number of distinct points; n == 0 gives an empty result.
KMeansResult kmeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options = {});
// 1-D convenience (the regularizer clusters Fiedler values).
KMeansResult kmeans(const Eigen::VectorXd& values, int k, const KMeansOptions& options = {});

}  // namespace roadcast::cluster
