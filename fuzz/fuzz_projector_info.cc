// Any bytes as Autoware's map_projector_info.yaml, read as a service reads MapConfig.projector_info
// (map::read_projector_info), then set up as the map's projector. A file RoadCast cannot use must be
// a MapError naming the file, never a crash; a projector it reads must name a type and, for MGRS,
// its grid.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "fuzz_check.h"
#include "fuzz_temp_file.h"
#include "map/map_error.h"
#include "map/map_projector.h"
#include "map/projector_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcast::map;
  static const std::string path = roadcast::fuzz::process_temp_file("map_projector_info.yaml");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const roadcast::config::MapProjector p = read_projector_info(path);
    ROADCAST_FUZZ_CHECK(p.type() != roadcast::config::MapProjector::MGRS || !p.mgrs_grid().empty(), "MGRS without its grid");
    const MapProjector projector(p);  // a grid or origin GeographicLib refuses: MapError
  } catch (const MapError& e) {
    ROADCAST_FUZZ_CHECK(
        std::string(e.what()).find("map_projector_info.yaml") != std::string::npos || std::string(e.what()).rfind("projector", 0) == 0,
        "a refusal that names neither the file nor the projector");
  }
  return 0;
}
