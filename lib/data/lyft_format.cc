// The Lyft Level 5 scene CSV in ../shared/data: `frame_index,timestamp_ns,track_id,x,y,yaw,length,
// width,height,vx,vy,label,label_prob`, 10 Hz. The recording car's poses are in a separate file.
#include "data/row_format.h"

namespace roadcast::data {
namespace {

class LyftFormat : public RowFormat {
 public:
  char delimiter() const override { return ','; }
  bool has_header() const override { return true; }
  std::int64_t nominal_step_ns() const override { return 100'000'000; }
  void read_header(const LineFields& h) override {
    cols_ = ColumnIndex(h, {"timestamp_ns", "track_id", "x", "y", "yaw", "length", "width", "vx", "vy", "label"});
  }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(cols_.width());
    ParsedRow row;
    row.stamp_ns = f.stamp_ns(cols_["timestamp_ns"], 1);
    row.source_id = std::string(f.text(cols_["track_id"]));
    using C = core::AgentClass;
    row.agent.cls = class_from_vocabulary(f.text(cols_["label"]), {{"CAR", C::kCar},
                                                                   {"VAN", C::kCar},
                                                                   {"TRUCK", C::kTruck},
                                                                   {"BUS", C::kTruck},
                                                                   {"TRAM", C::kTruck},
                                                                   {"EMERGENCY_VEHICLE", C::kTruck},
                                                                   {"OTHER_VEHICLE", C::kTruck},
                                                                   {"CYCLIST", C::kCyclist},
                                                                   {"MOTORCYCLIST", C::kCyclist},
                                                                   {"BICYCLE", C::kCyclist},
                                                                   {"MOTORCYCLE", C::kCyclist},
                                                                   {"PEDESTRIAN", C::kPedestrian},
                                                                   {"UNKNOWN", C::kOther},
                                                                   {"ANIMAL", C::kOther}});
    read_agent_columns(f, cols_, {.x = "x", .y = "y", .heading = "yaw", .length = "length", .width = "width", .vx = "vx", .vy = "vy"},
                       row.agent);
    return row;
  }

 private:
  ColumnIndex cols_;
};

}  // namespace

std::unique_ptr<RowFormat> make_lyft_format() { return std::make_unique<LyftFormat>(); }

}  // namespace roadcast::data
