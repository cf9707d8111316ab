// What a stage refuses and what happens in it, counted in the service's counters (rc/status) and
// logged one line per reason a second (runtime::LogLimiter), however fast they come.
#pragma once

#include <cstdint>
#include <string>

#include "core/service_event.h"
#include "core/stage_result.h"
#include "core/validation_result.h"
#include "runtime/log_limiter.h"
#include "runtime/service_counters.h"

namespace roadcast::runtime {

// Counts every refusal and logs one line per reason a second.
class RefusalLog {
 public:
  explicit RefusalLog(ServiceCounters& counters) : counters_(counters) {}
  void record(const std::string& source_id, std::uint64_t sequence, core::RejectReason reason, const std::string& what);
  void record(const std::string& source_id, std::uint64_t sequence, const core::ValidationResult& validation);

 private:
  ServiceCounters& counters_;
  LogLimiter log_;
};

// The stages' event sink: counts every event and logs one line per event a second.
class EventLog {
 public:
  explicit EventLog(ServiceCounters& counters) : counters_(counters) {}
  core::ServiceEventSink sink();

 private:
  ServiceCounters& counters_;
  LogLimiter log_;
};

// The logs every step of a service counts into. Not movable: the stage's event sink points at it.
class StageLogs {
 public:
  explicit StageLogs(ServiceCounters& counters) : counters(counters), refusals(counters), events(counters) {}
  StageLogs(const StageLogs&) = delete;
  StageLogs& operator=(const StageLogs&) = delete;
  // A stage's result for a sample: its refusals counted and logged, the frames missed before it
  // counted as dropped.
  template <typename Output>
  void record(const std::string& source_id, std::uint64_t sequence, const core::StageResult<Output>& result) {
    refusals.record(source_id, sequence, result.validation);
    if (result.missed_frames > 0) counters.dropped(result.missed_frames);
  }

  ServiceCounters& counters;
  RefusalLog refusals;
  EventLog events;
};

}  // namespace roadcast::runtime
