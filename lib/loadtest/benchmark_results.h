// Medians out of Google Benchmark's JSON output (--benchmark_format=json with repetitions and
// aggregates), in milliseconds, named as the benchmark is without the "_median" suffix.
#pragma once

#include <string>
#include <vector>

#include "loadtest_report.pb.h"

namespace roadcast::loadtest {

// Throws std::runtime_error naming what is wrong when the text is not such output.
std::vector<report::BenchmarkFigure> benchmark_medians(const std::string& json_text);

// RoadCast's training figures (Stream1TrainStep, Stream2TrainStep of bench_training) and, beside
// each, PyTorch's from the JSON pytorch_yardstick.py wrote (empty text: none), with their ratios.
std::vector<report::TrainingSpeed> training_speeds(const std::vector<report::BenchmarkFigure>& benchmarks,
                                                   const std::string& pytorch_json_text);

}  // namespace roadcast::loadtest
