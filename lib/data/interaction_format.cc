// INTERACTION dataset track CSV: `track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,
// length,width`, 10 Hz. Pedestrian/bicycle tracks leave psi_rad, length and width empty.
#include "data/row_format.h"

namespace roadcast::data {
namespace {

class InteractionFormat : public RowFormat {
 public:
  char delimiter() const override { return ','; }
  bool has_header() const override { return true; }
  std::int64_t nominal_step_ns() const override { return 100'000'000; }
  void read_header(const LineFields& h) override {
    cols_ = ColumnIndex(h, {"track_id", "timestamp_ms", "agent_type", "x", "y", "vx", "vy"});
  }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(cols_.width());
    ParsedRow row;
    row.stamp_ns = f.stamp_ns(cols_["timestamp_ms"], 1'000'000);
    row.source_id = std::string(f.text(cols_["track_id"]));
    using C = core::AgentClass;
    // The dataset does not tell walking from riding VRUs apart ("pedestrian/bicycle"); they move at
    // walking pace, so they are pedestrians here.
    row.agent.cls = class_from_vocabulary(f.text(cols_["agent_type"]), {{"car", C::kCar},
                                                                        {"truck", C::kTruck},
                                                                        {"bus", C::kTruck},
                                                                        {"bicycle", C::kCyclist},
                                                                        {"motorcycle", C::kCyclist},
                                                                        {"pedestrian", C::kPedestrian},
                                                                        {"pedestrian/bicycle", C::kPedestrian}});
    read_agent_columns(f, cols_,
                       {.x = "x",
                        .y = "y",
                        .heading = cols_.has("psi_rad") ? "psi_rad" : "",
                        .length = cols_.has("length") ? "length" : "",
                        .width = cols_.has("width") ? "width" : "",
                        .vx = "vx",
                        .vy = "vy"},
                       row.agent);
    return row;
  }

 private:
  ColumnIndex cols_;
};

}  // namespace

std::unique_ptr<RowFormat> make_interaction_format() { return std::make_unique<InteractionFormat>(); }

}  // namespace roadcast::data
