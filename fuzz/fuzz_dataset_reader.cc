// Every dataset reader on any text. The first byte picks the reader ('0' to '7' one of the eight
// formats, '8' the format detected from the first line, as roadcast-replay does; any other byte
// counts from '0' modulo 9); the rest is the file. A malformed line is the reader's to skip and report; only a file it cannot read
// at all (no needed column) may end the read, with std::runtime_error. What it returns must be a
// scene the replay can send: frames in increasing index and stamp, finite positions.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "data/dataset_reader.h"
#include "fuzz_check.h"

namespace {

constexpr roadcast::data::DatasetFormat kFormats[] = {
    roadcast::data::DatasetFormat::kApolloScape, roadcast::data::DatasetFormat::kArgoverse1,  roadcast::data::DatasetFormat::kArgoverse2,
    roadcast::data::DatasetFormat::kLyft,        roadcast::data::DatasetFormat::kInteraction, roadcast::data::DatasetFormat::kNgsimTxt,
    roadcast::data::DatasetFormat::kNgsimCsv,    roadcast::data::DatasetFormat::kEthUcy,
};
constexpr std::size_t kChoices = sizeof(kFormats) / sizeof(kFormats[0]) + 1;

void check_scene(const roadcast::core::Scene& scene) {
  for (std::size_t i = 0; i < scene.frames.size(); ++i) {
    const roadcast::core::Frame& f = scene.frames[i];
    if (i > 0) {
      ROADCAST_FUZZ_CHECK(f.index > scene.frames[i - 1].index, "frame indices not increasing");
      ROADCAST_FUZZ_CHECK(f.stamp_ns > scene.frames[i - 1].stamp_ns, "frame stamps not increasing");
    }
    ROADCAST_FUZZ_CHECK(!f.agents.empty(), "an empty frame");
    for (const roadcast::core::Agent& a : f.agents) {
      ROADCAST_FUZZ_CHECK(std::isfinite(a.x_m) && std::isfinite(a.y_m), "a position not finite");
      ROADCAST_FUZZ_CHECK(std::isfinite(a.vx_mps) && std::isfinite(a.vy_mps), "a velocity not finite");
      ROADCAST_FUZZ_CHECK(std::isfinite(a.heading_rad) && std::isfinite(a.length_m) && std::isfinite(a.width_m),
                          "a heading or size not finite");
    }
  }
  if (!scene.frames.empty()) ROADCAST_FUZZ_CHECK(scene.step_ns > 0, "a scene without a step");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::optional<roadcast::data::DatasetFormat> format;
  if (const std::size_t choice = static_cast<std::uint8_t>(data[0] - '0') % kChoices; choice < kChoices - 1) {
    format = kFormats[choice];
  } else {
    std::istringstream lines(text);
    std::string first;
    while (std::getline(lines, first) && first.find_first_not_of(" \t\r") == std::string::npos) {
    }
    format = roadcast::data::detect_format_from_line(first);
    if (!format) return 0;
  }
  std::istringstream in(text);
  roadcast::core::ReadReport report;
  try {
    check_scene(roadcast::data::read_scene_stream(in, "fuzz-input", *format, report));
  } catch (const std::runtime_error&) {
    // A header without a needed column: the file is refused whole, by name.
  }
  return 0;
}
