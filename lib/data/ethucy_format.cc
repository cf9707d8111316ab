// ETH/UCY pedestrian files as commonly distributed: `frame id x y`, blank or tab separated, metres.
// Frame numbers count video frames at 25 fps (annotated every 10, i.e. 0.4 s); the step is inferred.
#include <cmath>

#include "data/row_format.h"

namespace roadcast::data {
namespace {

class EthUcyFormat : public RowFormat {
 public:
  char delimiter() const override { return ' '; }
  bool has_header() const override { return false; }
  std::int64_t nominal_step_ns() const override { return 0; }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(4);
    ParsedRow row;
    row.stamp_ns = f.stamp_ns_of_decimal(0, kFrameNs);
    row.source_id = std::string(f.text(1));
    row.agent.cls = core::AgentClass::kPedestrian;
    row.agent.x_m = f.number(2);
    row.agent.y_m = f.number(3);
    return row;
  }

 private:
  static constexpr double kFrameNs = 40'000'000.0;  // one video frame at 25 fps
};

}  // namespace

std::unique_ptr<RowFormat> make_ethucy_format() { return std::make_unique<EthUcyFormat>(); }

}  // namespace roadcast::data
