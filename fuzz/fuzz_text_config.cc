// The services' text-format configs. The first byte picks the service ('0' graph, '1' trajectory,
// '2' spectral, '3' behavior; any other byte counts from '0' modulo 4), the rest is its config file. A config that parses and passes
// runtime::check_config is one a service would run with, so the whole pipeline is built with it and a short synthetic scene goes through: a
// config the check lets through must not crash, hang or make a forecast that is not finite.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "fuzz_pipeline.h"
#include "runtime/config_check.h"
#include "runtime/text_proto.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  spdlog::set_level(spdlog::level::off);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  roadcast::fuzz::PipelineConfigs configs;
  google::protobuf::Message* chosen[] = {&configs.graph, &configs.trajectory, &configs.spectral, &configs.behavior};
  google::protobuf::Message& config = *chosen[static_cast<std::uint8_t>(data[0] - '0') % 4];
  try {
    roadcast::runtime::parse_text_proto(text, "fuzz.pbtxt", config);
    roadcast::runtime::check_config(config, "fuzz.pbtxt");
  } catch (const std::runtime_error&) {
    return 0;  // refused at start, with a message: what a bad config must get
  }
  // The model files stay the shipped ones: the files a path names are fuzz_model_file's.
  configs.trajectory.clear_model_path();
  configs.spectral.clear_model_path();
  std::unique_ptr<roadcast::fuzz::Pipeline> pipeline;
  try {
    pipeline = std::make_unique<roadcast::fuzz::Pipeline>(configs);
  } catch (const std::runtime_error&) {
    return 0;  // a model that does not fit the config: refused at start, by name
  }
  pipeline->replay(roadcast::fuzz::small_synthetic_scene());
  return 0;
}
