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
  std::map<std::uint32_t, double> ours;
  for (const report::BenchmarkFigure& b : benchmarks) {
    if (b.name() == "Stream1TrainStep") ours[1] = b.items_per_second();
    if (b.name() == "Stream2TrainStep") ours[2] = b.items_per_second();
  }
  std::vector<report::TrainingSpeed> out;
  for (const auto& [stream, rate] : ours) {
    report::TrainingSpeed t;
    t.set_what("RoadCast stream " + std::to_string(stream) + " (double, 1 thread)");
    t.set_stream(stream);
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
    t.set_sequences_per_s(r.value("sequences_per_s", 0.0));
    const auto mine = ours.find(t.stream());
    if (mine != ours.end() && mine->second > 0) t.set_ratio_to_roadcast(t.sequences_per_s() / mine->second);
    out.push_back(t);
  }
  return out;
}

}  // namespace roadcast::loadtest
