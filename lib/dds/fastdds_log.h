// Fast DDS's own log, routed through RoadCast's consumer: every entry is printed as Fast DDS prints
// it (its stdout consumer), except the one error Fast DDS logs for each sample a reader refuses
// for being over the reader's size limit (dds/reader_sample_limit.h). Those come as fast as a
// writer sends them and say nothing of the topic: they are counted, for a service to report as
// oversized_sample, and logged at most once a second with how many were left out.
#pragma once

#include <cstdint>
#include <string_view>

namespace roadcast::dds {

// Once per process, before the first participant (DdsParticipant does it); further calls do nothing.
void route_fastdds_log();

// Samples Fast DDS dropped in this process for being over their reader's limit, so far. Counted on
// Fast DDS's log thread: a drop shows here shortly after it happens.
std::uint64_t oversized_samples();

// Whether a Fast DDS log entry of `category` saying `message` is such a refusal (split out for tests).
bool is_oversized_sample_refusal(std::string_view category, std::string_view message);

}  // namespace roadcast::dds
