// MCAP recordings as roadcast-replay reads them (steps::read_recorded_agent_frames over
// mcap::McapReader): any file is either refused with an McapError naming it, or read into
// scenes, each with frames, whose agents' frames came from messages that decoded.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "fuzz_check.h"
#include "fuzz_temp_file.h"
#include "mcap/mcap_reader.h"
#include "steps/recorded_agent_frames.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = roadcast::fuzz::process_temp_file("recording.mcap");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  roadcast::core::ReadReport report;
  try {
    const auto scenes = roadcast::steps::read_recorded_agent_frames(path, report);
    std::int64_t frames = 0;
    for (const auto& s : scenes) {
      ROADCAST_FUZZ_CHECK(!s.frames.empty(), "a scene without frames");
      frames += static_cast<std::int64_t>(s.frames.size());
    }
    ROADCAST_FUZZ_CHECK(frames + report.error_count == report.lines, "an agents message neither read nor counted as an error");
  } catch (const roadcast::mcap::McapError& e) {
    ROADCAST_FUZZ_CHECK(std::string(e.what()).rfind(path + ":", 0) == 0, "a refusal that does not name the file");
  }
  return 0;
}
