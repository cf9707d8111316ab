// Spectral clustering after von Luxburg, "A Tutorial on Spectral Clustering" (2007): embed the
// points in the first k eigenvectors of a graph Laplacian of the affinity matrix, then k-means.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cluster/kmeans.h"

namespace roadcast::cluster {

enum class SpectralMethod {
  kUnnormalized,   // L = D - W (tutorial, algorithm 1)
  kShiMalik,       // generalized problem L u = lambda D u, i.e. L_rw (algorithm 2)
  kNgJordanWeiss,  // L_sym = D^-1/2 L D^-1/2, rows normalized to unit length (algorithm 3)
};

struct SpectralClustering {
  std::vector<int> labels;
  Eigen::MatrixXd embedding;  // n x k rows that were clustered
};

// affinity: symmetric n x n, non-negative. Isolated points (zero degree) are given a tiny
// self-affinity so that the normalized methods stay defined.
SpectralClustering spectral_clustering(const Eigen::MatrixXd& affinity, int k, SpectralMethod method,
                                       const KMeansOptions& options = {});

}  // namespace roadcast::cluster
