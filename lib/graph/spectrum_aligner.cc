#include "graph/spectrum_aligner.h"

#include <iterator>

#include <Eigen/SVD>

namespace roadcast::graph {

void SpectrumAligner::align(const TrafficGraph& graph, Spectrum& spectrum) {
  for (ComponentSpectrum& c : spectrum.components) {
    const auto n = static_cast<Eigen::Index>(c.rows.size());
    for (std::size_t g = 1; g + 1 < c.group_starts.size(); ++g) {
      const int start = c.group_starts[g], width = c.group_starts[g + 1] - start;
      Eigen::MatrixXd prev = Eigen::MatrixXd::Zero(n, width);
      for (Eigen::Index r = 0; r < n; ++r) {
        const auto it = previous_.find(graph.ids[c.rows[r]]);
        if (it != previous_.end() && it->second.embedding.size() >= start + width) {
          prev.row(r) = it->second.embedding.segment(start, width).transpose();
        }
      }
      auto cur = c.eigenvectors.middleCols(start, width);
      const Eigen::MatrixXd m = cur.transpose() * prev;
      if (m.norm() < 1e-12) continue;
      if (width == 1) {
        if (m(0, 0) < 0) cur *= -1.0;
        continue;
      }
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Eigen::MatrixXd rotation = svd.matrixU() * svd.matrixV().transpose();
      cur = Eigen::MatrixXd(cur * rotation);
    }
  }
  ++frame_;
  const Eigen::MatrixXd embedding = spectrum.agent_embedding(graph.size());
  for (int i = 0; i < graph.size(); ++i) previous_[graph.ids[i]] = {embedding.row(i).transpose(), frame_};
  for (auto it = previous_.begin(); it != previous_.end();) {
    it = (frame_ - it->second.frame > kMemoryFrames) ? previous_.erase(it) : std::next(it);
  }
}

}  // namespace roadcast::graph
