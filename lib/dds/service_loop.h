// The loop every RoadCast service runs: take samples of its input topic as they come, hand each
// to the stage, publish rc/status once a period, until SIGINT or SIGTERM; and the rate-limited
// logging of refused input and of the stages' events.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <spdlog/spdlog.h>

#include "core/frame_validator.h"
#include "core/latest_per_source.h"
#include "core/service_event.h"
#include "dds/fastdds_log.h"
#include "dds/participant.h"
#include "dds/status_publisher.h"
#include "runtime/log_limiter.h"
#include "runtime/service_counters.h"
#include "runtime/stop_signal.h"
#include "runtime/systemd_notifier.h"
#include "source_limits.pb.h"

namespace roadcast::dds {

// The parts of serve(), below, which a service with several input topics puts together itself:
// each reader's samples, as one Item type (a std::variant of the topics' types), wait in one queue
// and are served round robin by source; undecodable counts the samples of all its inputs that did
// not deserialize, so far.
template <typename Item>
std::shared_ptr<core::LatestPerSource<Item>> pending_samples(const config::SourceLimits& limits) {
  // Shared with the receive threads, which may still be in a callback as the loop returns.
  return std::make_shared<core::LatestPerSource<Item>>(limits.max_sources(), limits.max_pending_per_source());
}

// What becomes of the samples the queue lets go of (core::LatestPerSource::offer): a stage that
// follows each source's sequence numbers counts them as dropped by the gap; a service that does
// not (roadcast-autoware, whose topics share one queue; roadcast-autoware-input, whose tracker
// numbers no message) counts them here.
enum class LetGo { kCountedBySequenceGap, kCountAsDropped };

// The queue's key of a sample: its source_id (cut past the longest legal one: all longer are
// refused alike), or "" for a type without one (Autoware's tracker's TrackedObjects: one topic,
// one source).
template <typename T>
std::string source_key(const T& sample, std::size_t key_length) {
  if constexpr (requires { sample.source_id(); }) {
    return sample.source_id().substr(0, key_length);
  } else {
    return {};
  }
}

template <typename Item, typename T, typename PubSubType>
void queue_arrivals(Reader<T, PubSubType>& input, std::shared_ptr<core::LatestPerSource<Item>> pending, runtime::ServiceCounters& counters,
                    const config::SourceLimits& limits, LetGo let_go = LetGo::kCountedBySequenceGap) {
  const std::size_t key_length = limits.max_source_id_length() + 1;
  input.on_data([pending, &input, &counters, key_length, let_go] {
    T arrived;
    while (input.take(arrived)) {
      counters.frame_in();
      const std::string key = source_key(arrived, key_length);
      const std::size_t dropped = pending->offer(key, Item(std::move(arrived)));
      if (dropped > 0 && let_go == LetGo::kCountAsDropped) counters.dropped(dropped);
      arrived = T();
    }
  });
}

// Samples a reader of PubSubType dropped as they did not deserialize (dds/guarded_type_support.h).
template <typename PubSubType>
std::uint64_t undecodable_count() {
  return GuardedTypeSupport<PubSubType>::undecodable().load();
}

template <typename Item>
void serve_pending(core::LatestPerSource<Item>& pending, StatusPublisher& status, runtime::ServiceCounters& counters,
                   const std::function<bool(Item&)>& on_sample, const std::function<void()>& housekeeping,
                   const std::function<std::uint64_t()>& undecodable) {
  status.publish(::roadcast_msgs::msg::ServiceStatus_Constants::STARTING);
  runtime::SystemdNotifier systemd;
  systemd.ready("serving");
  runtime::LogLimiter log;
  std::uint64_t undecodable_seen = 0;
  std::uint64_t oversized_seen = 0;
  while (!runtime::stop_requested()) {
    if (std::optional<Item> sample = pending.take(std::chrono::milliseconds(100))) {
      const auto start = std::chrono::steady_clock::now();
      try {
        if (on_sample(*sample)) {
          counters.frame_out(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        }
      } catch (const std::exception& e) {
        counters.rejected(core::RejectReason::kInternalError);
        if (auto left_out = log.admit("internal_error")) {
          spdlog::error("a sample could not be processed (internal_error): {}{}", e.what(), runtime::LogLimiter::left_out(*left_out));
        }
      }
    }
    if (const std::uint64_t n = undecodable(); n > undecodable_seen) {
      counters.rejected(core::RejectReason::kMalformedSample, static_cast<std::int64_t>(n - undecodable_seen));
      if (auto left_out = log.admit("malformed_sample")) {
        spdlog::warn("{} samples that do not deserialize dropped (malformed_sample){}", n - undecodable_seen,
                     runtime::LogLimiter::left_out(*left_out));
      }
      undecodable_seen = n;
    }
    if (const std::uint64_t n = oversized_samples(); n > oversized_seen) {  // logged as Fast DDS drops them (dds/fastdds_log.h)
      counters.rejected(core::RejectReason::kOversizedSample, static_cast<std::int64_t>(n - oversized_seen));
      oversized_seen = n;
    }
    housekeeping();
    status.tick();
    systemd.loop_alive();
  }
  systemd.stopping();
  status.publish(::roadcast_msgs::msg::ServiceStatus_Constants::STOPPING);
}

// Samples are taken on arrival, on Fast DDS's receive thread, into core::LatestPerSource: the
// newest max_pending_per_source samples of each source wait for the stage (a burst of one source
// lets go of its own oldest and never pushes out another's; those let go show as dropped, by the
// gap in that source's sequence numbers), so the reader's history never fills and a sample's
// queueing is bounded. The loop takes one sample at a time,
// round robin over the sources: on_sample returns whether it published an output (its time then
// counts as processing time); an exception out of it is counted (internal_error) and logged, and
// the loop goes on. After every sample, and at least every 100 ms without one, `housekeeping` runs
// (idle sources evicted, state sizes taken), rc/status is published if its period has passed (the
// status keeps its period under any input rate) and the systemd watchdog is fed: from the loop
// itself, so a loop stuck on one sample starves it.
template <typename T, typename PubSubType>
void serve(Reader<T, PubSubType>& input, StatusPublisher& status, runtime::ServiceCounters& counters, const config::SourceLimits& limits,
           const std::function<bool(T&)>& on_sample, const std::function<void()>& housekeeping,
           LetGo let_go = LetGo::kCountedBySequenceGap) {
  const auto pending = pending_samples<T>(limits);
  queue_arrivals(input, pending, counters, limits, let_go);
  serve_pending<T>(*pending, status, counters, on_sample, housekeeping, undecodable_count<PubSubType>);
}

// serve() for a stage of one input topic and one output topic (a step of lib/steps):
// `step.process(sample, out)` fills
// `out` when the sample makes an output, which is then written (a write that fails is counted,
// write_failed); `step.housekeeping()` is serve()'s housekeeping.
template <typename T, typename PubSubType, typename Out, typename OutPubSubType, typename Step>
void serve_step(Reader<T, PubSubType>& input, Writer<Out, OutPubSubType>& output, Step& step, StatusPublisher& status,
                runtime::ServiceCounters& counters, const config::SourceLimits& limits, LetGo let_go = LetGo::kCountedBySequenceGap) {
  Out out;  // reused sample after sample
  serve<T, PubSubType>(
      input, status, counters, limits,
      [&](T& sample) {
        if (!step.process(sample, out)) return false;
        if (!output.write(out)) counters.event(core::ServiceEvent::kWriteFailed);
        return true;
      },
      [&] { step.housekeeping(); }, let_go);
}

}  // namespace roadcast::dds
