// The smallest eigenpairs of one connected component's Laplacian.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace roadcast::graph {

struct EigenPairs {
  Eigen::VectorXd values;   // ascending
  Eigen::MatrixXd vectors;  // orthonormal columns, matching values
};

// All of L's eigenpairs by a dense symmetric solve, truncated to the m smallest.
EigenPairs smallest_eigenpairs_dense(const Eigen::SparseMatrix<double>& laplacian, int m);
// The m smallest by Spectra's shift-invert Lanczos around a shift just below 0 (L is positive
// semi-definite, so L - sigma I is positive definite); needs m < n.
EigenPairs smallest_eigenpairs_sparse(const Eigen::SparseMatrix<double>& laplacian, int m);

}  // namespace roadcast::graph
