// Model files. The first byte, counted from '0': bit 0 repairs the rest (if it parses as a ModelFile it is written
// anew with magic, version and checksum set, so the fuzzer reaches past the checksum into the
// models' own checks), bits 1 and 2 pick the service that loads it (trajectory, spectral or
// behavior). A file the service accepts at start must then serve a short synthetic scene, its
// forecasts finite.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "fuzz_pipeline.h"
#include "fuzz_temp_file.h"
#include "nn/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  spdlog::set_level(spdlog::level::off);
  static const std::string model_path = roadcast::fuzz::process_temp_file("model.rcmodel");
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  roadcast::model::ModelFile parsed;
  const auto choice = static_cast<std::uint8_t>(data[0] - '0');
  if ((choice & 1) != 0 && parsed.ParseFromString(bytes)) {
    roadcast::nn::write_model_file(model_path, parsed);
  } else {
    std::ofstream(model_path, std::ios::binary | std::ios::trunc) << bytes;
  }
  roadcast::fuzz::PipelineConfigs configs;
  if ((choice & 4) != 0) {
    configs.behavior.set_model_path(model_path);
  } else if ((choice & 2) != 0) {
    configs.spectral.set_model_path(model_path);
  } else {
    configs.trajectory.set_model_path(model_path);
  }
  std::unique_ptr<roadcast::fuzz::Pipeline> pipeline;
  try {
    pipeline = std::make_unique<roadcast::fuzz::Pipeline>(configs);
  } catch (const std::runtime_error&) {
    return 0;  // refused at start, naming the file and what is wrong with it
  }
  pipeline->replay(roadcast::fuzz::small_synthetic_scene());
  return 0;
}
