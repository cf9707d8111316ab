#include "loadtest/benchmark_results.h"

#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace roadcast::loadtest {

std::vector<report::BenchmarkFigure> benchmark_medians(const std::string& json_text) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.contains("benchmarks") || !j["benchmarks"].is_array()) {
    throw std::runtime_error("not Google Benchmark JSON output (no \"benchmarks\" array)");
  }
  static const std::map<std::string, double> to_ms = {{"ns", 1e-6}, {"us", 1e-3}, {"ms", 1.0}, {"s", 1e3}};
  std::vector<report::BenchmarkFigure> out;
  for (const nlohmann::json& b : j["benchmarks"]) {
    if (b.value("aggregate_name", "") != "median") continue;
    const auto unit = to_ms.find(b.value("time_unit", "ns"));
    if (unit == to_ms.end() || !b.contains("real_time")) throw std::runtime_error("a median without a time or with an unknown unit");
    report::BenchmarkFigure f;
    f.set_name(b.value("run_name", b.value("name", "")));
    f.set_median_ms(b["real_time"].get<double>() * unit->second);
    f.set_items_per_second(b.value("items_per_second", 0.0));
    out.push_back(f);
  }
  return out;
}

std::vector<report::TrainingSpeed> training_speeds(const std::vector<report::BenchmarkFigure>& benchmarks,
                                                   const std::string& pytorch_json_text) {
  // (stream, batch) -> sequences/s, from bench_training's "Stream1TrainStep/64" and the like.
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> ours;
  for (const report::BenchmarkFigure& b : benchmarks) {
    for (const std::uint32_t stream : {1u, 2u}) {
      const std::string prefix = "Stream" + std::to_string(stream) + "TrainStep/";
      if (b.name().rfind(prefix, 0) == 0)
        ours[{stream, static_cast<std::uint32_t>(std::stoul(b.name().substr(prefix.size())))}] = b.items_per_second();
    }
  }
  std::vector<report::TrainingSpeed> out;
  for (const auto& [key, rate] : ours) {
    report::TrainingSpeed t;
    t.set_what("RoadCast stream " + std::to_string(key.first) + " (double, 1 thread)");
    t.set_stream(key.first);
    t.set_batch(key.second);
    t.set_sequences_per_s(rate);
    t.set_ratio_to_roadcast(1.0);
    out.push_back(t);
  }
  if (pytorch_json_text.empty()) return out;
  const nlohmann::json j = nlohmann::json::parse(pytorch_json_text, nullptr, false);
  if (j.is_discarded() || !j.contains("results")) throw std::runtime_error("not pytorch_yardstick.py output (no \"results\")");
  for (const nlohmann::json& r : j["results"]) {
    report::TrainingSpeed t;
    t.set_what(r.value("name", ""));
    t.set_stream(r.value("stream", 0u));
    t.set_batch(r.value("batch", 64u));
    t.set_sequences_per_s(r.value("sequences_per_s", 0.0));
    const auto mine = ours.find({t.stream(), t.batch()});
    if (mine != ours.end() && mine->second > 0) t.set_ratio_to_roadcast(t.sequences_per_s() / mine->second);
    out.push_back(t);
  }
  return out;
}

}  // namespace roadcast::loadtest
