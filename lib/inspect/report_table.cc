#include "inspect/report_table.h"

#include <iomanip>
#include <map>
#include <sstream>

namespace roadcast::inspect {
namespace {

std::string dist(const report::Distribution& d, int precision = 1) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << d.min() << " / " << d.mean() << " / " << d.max();
  return o.str();
}

std::string counts(const google::protobuf::Map<std::string, std::int64_t>& m) {
  std::map<std::string, std::int64_t> sorted(m.begin(), m.end());
  std::ostringstream o;
  for (const auto& [k, v] : sorted) o << (o.tellp() > 0 ? ", " : "") << k << " " << v;
  return sorted.empty() ? "-" : o.str();
}

}  // namespace

std::string format_report_table(const report::InspectReport& report) {
  std::ostringstream o;
  for (const report::DatasetReport& d : report.datasets()) {
    auto row = [&](const std::string& name, const std::string& value) { o << "  " << std::left << std::setw(40) << name << value << "\n"; };
    o << d.path() << " (" << d.format() << ")\n";
    std::ostringstream step;
    step << std::fixed << std::setprecision(3) << d.step_s() << " s";
    row("scenes",
        std::to_string(d.scenes()) + (d.irregular_scenes() ? " (" + std::to_string(d.irregular_scenes()) + " irregularly sampled)" : ""));
    row("frames", std::to_string(d.frames()));
    row("step", step.str());
    row("agents", std::to_string(d.agents()));
    row("agents per frame (min/mean/max)", dist(d.agents_per_frame()));
    row("classes", counts(d.agents_by_class()));
    row("edges per frame (min/mean/max)", dist(d.edges_per_frame()));
    row("components per frame (min/mean/max)", dist(d.components_per_frame()));
    row("largest component (min/mean/max)", dist(d.largest_component()));
    std::ostringstream us;
    us << std::fixed << std::setprecision(1) << d.graph_and_spectrum_us_per_frame().median() << " median, "
       << d.graph_and_spectrum_us_per_frame().p99() << " p99";
    row("graph stage per frame (us)", us.str());
    row("theta' (min/mean/max, 1/s)", dist(d.theta_rate(), 3));
    row("behavior labels (agent-frames)", counts(d.behavior_labels()));
    row("malformed or refused lines",
        std::to_string(d.read_errors()) + (d.rejected_by_reason().empty() ? "" : " (" + counts(d.rejected_by_reason()) + ")"));
    for (const auto& e : d.first_read_errors()) row("", e);
    for (const report::ThresholdAccuracy& a : d.synthetic_accuracy()) {
      std::ostringstream acc;
      acc << std::fixed << std::setprecision(3) << a.weighted_accuracy() << " (lambda1 " << a.lambda1() << ", lambda2 " << a.lambda2()
          << ", calibration " << a.calibration_weighted_accuracy() << ", " << a.samples() << " agent-frames)";
      row("weighted accuracy " + a.variant(), acc.str());
      static const char* kNames[] = {"over", "neutral", "under"};
      for (int t = 0; t < 3 && a.confusion_size() == 9; ++t) {
        std::ostringstream line;
        line << "true " << std::left << std::setw(8) << kNames[t] << " -> over " << a.confusion(t * 3) << ", neutral "
             << a.confusion(t * 3 + 1) << ", under " << a.confusion(t * 3 + 2);
        row("", line.str());
      }
    }
    std::ostringstream secs;
    secs << std::fixed << std::setprecision(1) << d.seconds() << " s";
    row("inspected in", secs.str());
    o << "\n";
  }
  return o.str();
}

}  // namespace roadcast::inspect
