// ApolloScape trajectory txt: `frame_id object_id object_type x y z length width height heading`,
// space separated, no header, 2 Hz (frame + 1 = 0.5 s). Types: 1 small vehicle, 2 big vehicle,
// 3 pedestrian, 4 motorcyclist/bicyclist, 5 others.
#include "data/row_format.h"

namespace roadcast::data {
namespace {

class ApolloScapeFormat : public RowFormat {
 public:
  char delimiter() const override { return ' '; }
  bool has_header() const override { return false; }
  std::int64_t nominal_step_ns() const override { return kStepNs; }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(10);
    ParsedRow row;
    row.stamp_ns = f.stamp_ns(0, kStepNs);
    row.source_id = std::string(f.text(1));
    row.agent.cls = class_from_vocabulary(f.text(2), {{"1", core::AgentClass::kCar},
                                                      {"2", core::AgentClass::kTruck},
                                                      {"3", core::AgentClass::kPedestrian},
                                                      {"4", core::AgentClass::kCyclist},
                                                      {"5", core::AgentClass::kOther}});
    row.agent.x_m = f.number(3);
    row.agent.y_m = f.number(4);
    row.agent.length_m = f.number(6);
    row.agent.width_m = f.number(7);
    // The box angle, often 180 degrees off the direction of motion (see the data README).
    row.agent.heading_rad = f.number(9);
    return row;
  }

 private:
  static constexpr std::int64_t kStepNs = 500'000'000;
};

}  // namespace

std::unique_ptr<RowFormat> make_apolloscape_format() { return std::make_unique<ApolloScapeFormat>(); }

}  // namespace roadcast::data
