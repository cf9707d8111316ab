// INTERACTION dataset track CSV: `track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,
// length,width`, 10 Hz. Pedestrian/bicycle tracks leave psi_rad, length and width empty.
// A recording is two files of one location folder, `vehicle_tracks_NNN.csv` and
// `pedestrian_tracks_NNN.csv`, and every location numbers its recordings from 000.
#include <cctype>
#include <filesystem>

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

  // The location folder and the recording number: `DR_USA_Roundabout_FT/007` for both files of
  // that recording. A file not named so keeps its file name as the recording.
  Origin origin_of(const std::string& path) const override {
    const std::filesystem::path p(path);
    const std::string stem = p.stem().string(), place = p.parent_path().filename().string();
    std::size_t digits = stem.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(stem[digits - 1])) != 0) --digits;
    const bool numbered = digits < stem.size() && digits > 0 && stem[digits - 1] == '_';
    if (!numbered || place.empty()) return RowFormat::origin_of(path);
    return {place + "/" + stem.substr(digits), place};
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
