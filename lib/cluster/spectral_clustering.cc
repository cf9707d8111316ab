#include "cluster/spectral_clustering.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace roadcast::cluster {

SpectralClustering spectral_clustering(const Eigen::MatrixXd& affinity, int k, SpectralMethod method,
                                       const KMeansOptions& options) {
  const Eigen::Index n = affinity.rows();
  if (affinity.cols() != n) throw std::invalid_argument("spectral_clustering: affinity must be square");
  if (n == 0) return {};
  k = std::clamp<int>(k, 1, static_cast<int>(n));
  Eigen::VectorXd degree = affinity.rowwise().sum();
  degree = degree.cwiseMax(1e-12);
  const Eigen::MatrixXd laplacian = Eigen::MatrixXd(degree.asDiagonal()) - affinity;

  SpectralClustering out;
  switch (method) {
    case SpectralMethod::kUnnormalized: {
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(laplacian);
      out.embedding = es.eigenvectors().leftCols(k);
      break;
    }
    case SpectralMethod::kShiMalik: {
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(laplacian, Eigen::MatrixXd(degree.asDiagonal()));
      out.embedding = es.eigenvectors().leftCols(k);
      break;
    }
    case SpectralMethod::kNgJordanWeiss: {
      const Eigen::VectorXd inv_sqrt = degree.cwiseSqrt().cwiseInverse();
      const Eigen::MatrixXd sym = inv_sqrt.asDiagonal() * laplacian * inv_sqrt.asDiagonal();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sym);
      out.embedding = es.eigenvectors().leftCols(k);
      const Eigen::VectorXd norms = out.embedding.rowwise().norm().cwiseMax(1e-300);
      out.embedding = norms.cwiseInverse().asDiagonal() * out.embedding;
      break;
    }
  }
  out.labels = kmeans(out.embedding, k, options).labels;
  return out;
}

}  // namespace roadcast::cluster
