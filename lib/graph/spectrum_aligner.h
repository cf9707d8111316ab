// Aligns each frame's canonical spectrum to the previous frame's, so that an agent's coordinates
// in the eigenvectors change smoothly and stream 2 has something learnable to predict.
//
// For each component and each degenerate subspace (a single eigenvector included), the columns
// are rotated by the orthogonal Procrustes solution R = argmin ||U R - U_prev|| over the agents
// the two frames share (U_prev holds each shared agent's previous coordinates in the same
// columns); for one column R is just a sign. A subspace with no overlap keeps its canonical form.
// The constant eigenvector of eigenvalue 0 is never touched.
#pragma once

#include <unordered_map>

#include <Eigen/Core>

#include "graph/spectrum.h"
#include "graph/traffic_graph.h"

namespace roadcast::graph {

class SpectrumAligner {
 public:
  void align(const TrafficGraph& graph, Spectrum& spectrum);
  void reset() { previous_.clear(); }

 private:
  // Frames an absent agent's last coordinates stay usable for alignment (a short occlusion).
  static constexpr long kMemoryFrames = 20;
  struct Remembered {
    Eigen::VectorXd embedding;  // the agent's last aligned embedding row (k)
    long frame = 0;
  };
  std::unordered_map<core::AgentId, Remembered> previous_;
  long frame_ = 0;
};

}  // namespace roadcast::graph
