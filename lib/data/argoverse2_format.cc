// Argoverse 2 scenario CSV (converted from its parquet): `timestep,track_id,object_type,
// object_category,observed,position_x,position_y,heading,velocity_x,velocity_y`, 10 Hz.
#include "data/row_format.h"

namespace roadcast::data {
namespace {

class Argoverse2Format : public RowFormat {
 public:
  char delimiter() const override { return ','; }
  bool has_header() const override { return true; }
  std::int64_t nominal_step_ns() const override { return kStepNs; }
  void read_header(const LineFields& h) override {
    cols_ = ColumnIndex(h, {"timestep", "track_id", "object_type", "position_x", "position_y", "heading", "velocity_x", "velocity_y"});
  }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(cols_.width());
    ParsedRow row;
    row.stamp_ns = f.stamp_ns(cols_["timestep"], kStepNs);
    row.source_id = std::string(f.text(cols_["track_id"]));
    using C = core::AgentClass;
    row.agent.cls = class_from_vocabulary(f.text(cols_["object_type"]), {{"vehicle", C::kCar},
                                                                         {"bus", C::kTruck},
                                                                         {"cyclist", C::kCyclist},
                                                                         {"motorcyclist", C::kCyclist},
                                                                         {"riderless_bicycle", C::kCyclist},
                                                                         {"pedestrian", C::kPedestrian},
                                                                         {"static", C::kOther},
                                                                         {"background", C::kOther},
                                                                         {"construction", C::kOther},
                                                                         {"unknown", C::kOther}});
    read_agent_columns(f, cols_, {.x = "position_x", .y = "position_y", .heading = "heading", .vx = "velocity_x", .vy = "velocity_y"},
                       row.agent);
    return row;
  }

 private:
  static constexpr std::int64_t kStepNs = 100'000'000;
  ColumnIndex cols_;
};

}  // namespace

std::unique_ptr<RowFormat> make_argoverse2_format() { return std::make_unique<Argoverse2Format>(); }

}  // namespace roadcast::data
