// The spectrum of a traffic graph, computed per connected component with a canonical choice of
// eigenvectors.
//
// Convention (the eigenvectors of L are otherwise arbitrary, and stream 2 would learn noise):
//  1. L is block-diagonal over components, so each component is solved on its own and its
//     eigenvectors are zero outside it. A component's eigenvalue 0 has the constant vector
//     +1/sqrt(n) (exact, not solved), so the null space of L gets the basis of normalized
//     component indicators and no rotation is left in it.
//  2. Eigenvalues of a component closer than the degenerate tolerance form one subspace. Its basis
//     is chosen by pivoting on agents: repeatedly take the agent whose row in the remaining basis
//     is largest (ties within 1e-9 go to the smallest agent id), make the basis vector pointing
//     along it (its entry positive), and remove that direction. For a simple eigenvalue this is:
//     the largest-magnitude entry is positive, ties to the smallest id.
//  Both rules depend on agent ids only, so the spectrum is the same under any row order.
//  3. SpectrumAligner then aligns each frame to the previous one (spectrum_aligner.h).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "graph/traffic_graph.h"
#include "graph_config.pb.h"

namespace roadcast::graph {

struct ComponentSpectrum {
  std::vector<int> rows;         // graph rows, increasing agent id (as TrafficGraph::components)
  Eigen::VectorXd eigenvalues;   // the m = min(k, n) smallest, ascending; [0] == 0
  Eigen::MatrixXd eigenvectors;  // n x m, canonical then aligned
  // Degenerate subspaces: columns [group_starts[g], group_starts[g + 1]); the last entry is m.
  std::vector<int> group_starts;

  // Algebraic connectivity and Fiedler vector (eigenpair 1); zero / empty for a single agent.
  double algebraic_connectivity() const { return eigenvalues.size() > 1 ? eigenvalues[1] : 0.0; }
  Eigen::VectorXd fiedler_vector() const;
};

struct Spectrum {
  int k = 0;
  std::vector<ComponentSpectrum> components;  // index-aligned with TrafficGraph::components

  // n x k: row i holds agent i's coordinates in its own component's k smallest eigenvectors,
  // zero-padded where the component has fewer than k agents. The per-agent form stream 2 uses:
  // independent of the agent count.
  Eigen::MatrixXd agent_embedding(int n) const;
  // n x k: per agent, its component's eigenvalues, zero-padded likewise.
  Eigen::MatrixXd agent_eigenvalues(int n) const;

  // The k smallest eigenpairs of the whole L (what rc/graph carries): the union of the components'
  // pairs, ordered by eigenvalue, ties by component order then index. Exact, since no component
  // can contribute more than the k it was solved for. values: k (fewer if n < k), vectors: n x k.
  struct Global {
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
  };
  Global smallest(int n) const;
};

// Solves each component (dense up to config.dense_max_agents, Spectra beyond) and applies the
// canonical convention above.
Spectrum compute_spectrum(const TrafficGraph& graph, const config::SpectrumConfig& config);

// The canonical basis of the subspace spanned by the orthonormal columns of `basis` (rows in
// increasing agent id order); exposed for tests.
Eigen::MatrixXd canonical_subspace_basis(const Eigen::MatrixXd& basis);

}  // namespace roadcast::graph
