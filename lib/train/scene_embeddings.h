// Stream 2's data: for every frame of a scene, each agent's coordinates in its component's k
// smallest eigenvectors, canonical and aligned frame to frame, exactly as roadcast-graph puts them
// on rc/graph (graph::GraphProcessor).
#pragma once

#include <cstdint>
#include <map>
#include <unordered_map>

#include <Eigen/Core>

#include "core/scene.h"
#include "graph_config.pb.h"

namespace roadcast::train {

// frame index -> agent -> its k coordinates.
using SceneEmbeddings = std::map<std::int64_t, std::unordered_map<core::AgentId, Eigen::VectorXd>>;

SceneEmbeddings scene_embeddings(const core::Scene& scene, const config::GraphConfig& graph, const config::SpectrumConfig& spectrum);

}  // namespace roadcast::train
