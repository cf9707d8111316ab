// DDS XML profiles, loaded the way every program loads its --dds-profile (dds::load_dds_profile_file:
// parsed by Fast DDS, then its participant profile looked up). A profile Fast DDS cannot use must
// be an error with a message, never a crash. Fast DDS's parser is Debian's build, not
// instrumented: the fuzzer sees our code's coverage only, and finds its crashes by mutation alone.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include <fastrtps/log/Log.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "dds/dds_profile.h"
#include "fuzz_temp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    eprosima::fastdds::dds::Log::ClearConsumers();  // its XMLPARSER errors, one per input
    return roadcast::fuzz::process_temp_file("profile.xml");
  }();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    roadcast::dds::load_dds_profile_file(path);
  } catch (const std::runtime_error&) {
    // refused, by name
  }
  // Fast DDS keeps every profile and file it loaded: forget them, so each input is parsed afresh.
  eprosima::fastrtps::xmlparser::XMLProfileManager::DeleteInstance();
  return 0;
}
