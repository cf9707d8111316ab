#include "graph/component_eigensolver.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymShiftSolve.h>
#include <Spectra/SymEigsShiftSolver.h>

namespace roadcast::graph {

EigenPairs smallest_eigenpairs_dense(const Eigen::SparseMatrix<double>& laplacian, int m) {
  const Eigen::MatrixXd dense = Eigen::MatrixXd(laplacian);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense);
  if (solver.info() != Eigen::Success) throw std::runtime_error("dense eigensolver did not converge");
  m = std::min<int>(m, static_cast<int>(dense.rows()));
  return {solver.eigenvalues().head(m), solver.eigenvectors().leftCols(m)};
}

EigenPairs smallest_eigenpairs_sparse(const Eigen::SparseMatrix<double>& laplacian, int m) {
  const auto n = laplacian.rows();
  if (m >= n) throw std::invalid_argument("sparse eigensolver needs fewer eigenpairs than rows");
  // A shift well below the smallest non-zero eigenvalue keeps L - sigma I well conditioned
  // enough, and its scale follows the matrix so tiny exp(-d) weights are not swamped.
  const double scale = laplacian.diagonal().maxCoeff();
  const double sigma = -1e-3 * std::max(scale, 1e-12);
  using Op = Spectra::SparseSymShiftSolve<double>;
  Op op(laplacian);
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * m + 1, 20));
  Spectra::SymEigsShiftSolver<Op> solver(op, m, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (solver.info() != Spectra::CompInfo::Successful) {
    throw std::runtime_error("sparse eigensolver did not converge (n = " + std::to_string(n) + ")");
  }
  const Eigen::VectorXd values = solver.eigenvalues();
  const Eigen::MatrixXd vectors = solver.eigenvectors();
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  EigenPairs out{Eigen::VectorXd(m), Eigen::MatrixXd(n, m)};
  for (int k = 0; k < m; ++k) {
    out.values[k] = values[order[k]];
    out.vectors.col(k) = vectors.col(order[k]);
  }
  return out;
}

}  // namespace roadcast::graph
