#include "train/scene_embeddings.h"

#include "graph/graph_processor.h"

namespace roadcast::train {

SceneEmbeddings scene_embeddings(const core::Scene& scene, const config::GraphConfig& graph, const config::SpectrumConfig& spectrum) {
  graph::GraphProcessor processor(graph, spectrum, config::DegreeConfig());
  SceneEmbeddings out;
  for (const core::Frame& f : scene.frames) {
    const graph::GraphFrame g = processor.process(f).value();
    const Eigen::MatrixXd e = g.spectrum.agent_embedding(g.graph.size());
    auto& frame = out[f.index];
    for (int r = 0; r < g.graph.size(); ++r) frame[g.graph.ids[static_cast<std::size_t>(r)]] = e.row(r).transpose();
  }
  return out;
}

}  // namespace roadcast::train
