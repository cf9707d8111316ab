// NGSIM US-101 / I-80 vehicle trajectories, in feet, 10 Hz: the original whitespace-separated txt
// (`Vehicle_ID Frame_ID Total_Frames Global_Time Local_X Local_Y Global_X Global_Y v_Length v_Width
// v_Class v_Vel ...`) or the CSV export with those names in its header. Positions are the local
// road frame (Local_X across, Local_Y along the road), converted to metres. One location per file.
#include <cmath>

#include "data/row_format.h"

namespace roadcast::data {
namespace {

constexpr double kFootM = 0.3048;

class NgsimFormat : public RowFormat {
 public:
  explicit NgsimFormat(bool csv) : csv_(csv) {}
  char delimiter() const override { return csv_ ? ',' : ' '; }
  bool has_header() const override { return csv_; }
  std::int64_t nominal_step_ns() const override { return 100'000'000; }
  void read_header(const LineFields& h) override {
    const ColumnIndex cols(h, {"Vehicle_ID", "Frame_ID", "Local_X", "Local_Y", "v_Width", "v_Class"});
    vehicle_ = cols["Vehicle_ID"];
    frame_ = cols["Frame_ID"];
    x_ = cols["Local_X"];
    y_ = cols["Local_Y"];
    // The original files spell it v_Length, the CSV export v_length.
    if (!cols.has("v_Length") && !cols.has("v_length")) throw FieldError("header has no column 'v_Length'");
    length_ = cols.has("v_Length") ? cols["v_Length"] : cols["v_length"];
    width_ = cols["v_Width"];
    class_ = cols["v_Class"];
    min_fields_ = cols.width();
  }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(min_fields_);
    ParsedRow row;
    row.stamp_ns = f.stamp_ns(frame_, 100'000'000);
    row.source_id = std::string(f.text(vehicle_));
    // 1 motorcycle, 2 automobile, 3 truck
    row.agent.cls = class_from_vocabulary(
        f.text(class_), {{"1", core::AgentClass::kCyclist}, {"2", core::AgentClass::kCar}, {"3", core::AgentClass::kTruck}});
    row.agent.x_m = f.number(x_) * kFootM;
    row.agent.y_m = f.number(y_) * kFootM;
    row.agent.length_m = f.number(length_) * kFootM;
    row.agent.width_m = f.number(width_) * kFootM;
    row.agent.heading_rad = M_PI / 2;  // along +Local_Y, the direction of travel
    return row;
  }

 private:
  bool csv_;
  // Positions in the original txt layout; a CSV header overrides them.
  std::size_t vehicle_ = 0, frame_ = 1, x_ = 4, y_ = 5, length_ = 8, width_ = 9, class_ = 10, min_fields_ = 11;
};

}  // namespace

std::unique_ptr<RowFormat> make_ngsim_format(bool csv_with_header) { return std::make_unique<NgsimFormat>(csv_with_header); }

}  // namespace roadcast::data
