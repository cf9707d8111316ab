// Argoverse 1 motion forecasting CSV: `TIMESTAMP,TRACK_ID,OBJECT_TYPE,X,Y,CITY_NAME`, seconds and
// metres, 10 Hz. AV (the recording car) and AGENT (the scored track) are vehicles; OTHERS carry no
// class.
#include <cmath>

#include "data/row_format.h"

namespace roadcast::data {
namespace {

class Argoverse1Format : public RowFormat {
 public:
  char delimiter() const override { return ','; }
  bool has_header() const override { return true; }
  std::int64_t nominal_step_ns() const override { return 100'000'000; }
  void read_header(const LineFields& h) override { cols_ = ColumnIndex(h, {"TIMESTAMP", "TRACK_ID", "OBJECT_TYPE", "X", "Y"}); }

  ParsedRow parse(const LineFields& f) const override {
    f.require_at_least(cols_.width());
    ParsedRow row;
    row.stamp_ns = f.stamp_ns_of_decimal(cols_["TIMESTAMP"], 1e9);
    row.source_id = std::string(f.text(cols_["TRACK_ID"]));
    row.agent.cls =
        class_from_vocabulary(f.text(cols_["OBJECT_TYPE"]),
                              {{"AV", core::AgentClass::kCar}, {"AGENT", core::AgentClass::kCar}, {"OTHERS", core::AgentClass::kOther}});
    read_agent_columns(f, cols_, {.x = "X", .y = "Y"}, row.agent);
    return row;
  }

 private:
  ColumnIndex cols_;
};

}  // namespace

std::unique_ptr<RowFormat> make_argoverse1_format() { return std::make_unique<Argoverse1Format>(); }

}  // namespace roadcast::data
