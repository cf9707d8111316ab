// The sample targets' body: the input as records of one topic's CDR samples, each into a fresh
// pipeline at its place in the chain, the receiver's clock moved by each record.
#pragma once

#include <cstddef>
#include <cstdint>

#include <spdlog/spdlog.h>

#include "dds/cdr_bytes.h"

#include "fuzz_input.h"
#include "fuzz_pipeline.h"

namespace roadcast::fuzz {

template <typename T, typename PubSubType, typename Feed>
int run_samples(const std::uint8_t* data, std::size_t size, Feed feed) {
  spdlog::set_level(spdlog::level::off);  // refusals are logged; millions of them here
  const std::unique_ptr<Pipeline> pipeline = Pipeline::with_shared_models();
  RecordReader records(data, size);
  while (const auto record = records.next()) {
    pipeline->advance(record->clock_advance_ns);
    if (auto sample = dds::from_cdr<T, PubSubType>(record->payload)) feed(*pipeline, *sample);
  }
  return 0;
}

}  // namespace roadcast::fuzz
