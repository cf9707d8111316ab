// Per-source state that follows its sources and stays bounded (SourceLimits, docs/faults.md, "Sources and
// their state"): a source whose sequence number goes back or whose stamp jumps by more than
// max_stamp_jump_s is reset (state dropped, the sample starts it afresh); a stamp not after the
// last one by less is refused (stamp_not_increasing) and changes nothing; a sequence number
// more than kMaxSequenceGap ahead resets it too; a source silent for
// idle_timeout_s on the receiver's clock is evicted; at max_sources a new source evicts the least
// recently used one. Each reset and eviction goes to the event sink once. Stamp arithmetic is
// overflow-free for any int64 stamps.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/receiver_clock.h"
#include "core/recency_map.h"
#include "core/rejection.h"
#include "core/service_event.h"
#include "core/stage_result.h"
#include "core/stamp.h"
#include "source_limits.pb.h"

namespace roadcast::core {

template <typename State>
class SourceTable {
 public:
  struct Admitted {
    std::optional<RejectReason> refused;  // set: the sample is refused and nothing changed
    std::string detail;                   // why, for the log
    State* state = nullptr;               // the source's state, valid until the next call
    std::uint64_t missed_frames = 0;      // sequence numbers never seen since the last accepted one
  };

  // A sequence number this far ahead of the last is no gap but a new numbering: a reset.
  static constexpr std::uint64_t kMaxSequenceGap = 1'000'000;

  SourceTable(const config::SourceLimits& limits, std::function<State()> make_state, ServiceEventSink sink,
              ReceiverClock clock = steady_now_ns)
      : limits_(limits),
        max_jump_ns_(core::seconds_to_ns(limits.max_stamp_jump_s())),
        idle_ns_(core::seconds_to_ns(limits.idle_timeout_s())),
        make_state_(std::move(make_state)),
        sink_(std::move(sink)),
        clock_(std::move(clock)) {}

  // Evicts idle sources, then admits a sample of `source_id` or refuses it. `content_ok` runs once
  // the sample's order is found good, before anything changes: false refuses the sample too (the
  // caller knows why; the result has no state and no reason), leaving every state as it was.
  template <typename ContentCheck>
  Admitted admit(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, ContentCheck&& content_ok) {
    const std::int64_t now = clock_();
    evict_idle(now);
    Admitted a;
    if (source_id.size() > limits_.max_source_id_length()) {
      a.refused = RejectReason::kOversizedSourceId;
      a.detail =
          "source id of " + std::to_string(source_id.size()) + " characters, limit " + std::to_string(limits_.max_source_id_length());
      return a;
    }
    auto found = sources_.find(source_id);
    if (found != sources_.end()) {
      Entry& e = found->value;
      std::optional<ServiceEvent> reset;
      if (sequence < e.last_sequence || sequence - e.last_sequence > kMaxSequenceGap) {
        reset = ServiceEvent::kSourceResetSequence;
      } else if (stamp_distance_ns(stamp_ns, e.last_stamp_ns) > max_jump_ns_) {
        reset = ServiceEvent::kSourceResetStampJump;
      } else if (stamp_ns <= e.last_stamp_ns) {
        e.note_refused(sequence);
        a.refused = RejectReason::kStampNotIncreasing;
        a.detail = "stamp " + std::to_string(stamp_ns) + " ns not after " + std::to_string(e.last_stamp_ns) + " ns";
        return a;
      }
      if (!content_ok()) {
        if (!reset) e.note_refused(sequence);
        return a;
      }
      if (reset) {
        e.state = make_state_();
        if (sink_) sink_(*reset, source_id, 1);
      } else {
        std::uint64_t gap = sequence - e.last_sequence - (sequence > e.last_sequence ? 1 : 0);
        for (const std::uint64_t r : e.refused_since_accepted) gap -= (r < sequence && gap > 0) ? 1 : 0;
        a.missed_frames = gap;
      }
      sources_.touch(found);
    } else {
      if (!content_ok()) return a;
      if (sources_.size() >= limits_.max_sources()) evict(sources_.begin(), ServiceEvent::kSourceEvictedLru);
      found = sources_.emplace_newest(source_id, Entry{make_state_(), 0, 0, 0, {}});
    }
    Entry& e = found->value;
    e.last_stamp_ns = stamp_ns;
    e.last_sequence = sequence;
    e.last_accepted_ns = now;
    e.refused_since_accepted.clear();
    a.state = &e.state;
    return a;
  }

  Admitted admit(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence) {
    return admit(source_id, stamp_ns, sequence, [] { return true; });
  }

  // The one admission of every stage that keeps per-source state: admits a sample (check(validation)
  // judges its content once its order is good: false refuses it, with the reason put in
  // `validation`), then runs work(state, result) on its source's state, which sets result.output
  // or refuses the sample itself, leaving the state as it was. A throw refuses the sample
  // (internal_error) and resets the source; the stage goes on. After an output, sources beyond the
  // agent budget are let go (agents_of counts a state's), never this one.
  template <typename Output, typename Check, typename Work, typename AgentsOf>
  StageResult<Output> run(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, Check&& check, Work&& work,
                          AgentsOf&& agents_of) {
    StageResult<Output> result;
    Admitted admitted = admit(source_id, stamp_ns, sequence, [&] { return check(result.validation); });
    result.missed_frames = admitted.missed_frames;
    if (admitted.refused) result.validation.refuse(*admitted.refused, std::move(admitted.detail));
    if (admitted.state == nullptr) return result;
    if (const auto error = run_guarded(source_id, [&] { work(*admitted.state, result); })) {
      result.refuse(RejectReason::kInternalError, *error);
      return result;
    }
    if (result.output) enforce_agent_budget(source_id, agents_of);
    return result;
  }

  // Drops the source's state (after processing one of its samples threw); its next sample starts
  // it afresh.
  void reset(const std::string& source_id, ServiceEvent why) {
    const auto found = sources_.find(source_id);
    if (found == sources_.end()) return;
    evict(found, why);
  }

  // A sample of a known source refused before admission (it did not even convert): the next gap
  // in its sequence numbers does not count it as missed, since it was seen and counted as refused.
  void note_refused(const std::string& source_id, std::uint64_t sequence) {
    const auto found = sources_.find(source_id);
    if (found != sources_.end()) found->value.note_refused(sequence);
  }

  // Runs `work` on a sample of `source_id` already admitted. If it throws, the source is reset
  // (source_reset_internal_error: its next sample starts it afresh) and the error's text returned,
  // for the caller to refuse the sample as internal_error: no sample can end a service.
  template <typename Work>
  std::optional<std::string> run_guarded(const std::string& source_id, Work&& work) {
    try {
      work();
      return std::nullopt;
    } catch (const std::exception& e) {
      reset(source_id, ServiceEvent::kSourceResetInternalError);
      return std::string(e.what());
    }
  }

  // After a frame of `keep`: while the states hold more than SourceLimits.max_tracked_agents_total
  // agents (`agents_of` counts a state's), lets go of a source other than `keep`
  // (source_evicted_budget): the least recently heard of those holding at least the mean share,
  // so that a small source beside big ones keeps its state; else the least recently heard.
  // Returns the agents held after.
  template <typename AgentsOf>
  std::size_t enforce_agent_budget(const std::string& keep, AgentsOf&& agents_of) {
    std::size_t total = agents(agents_of);
    const std::size_t budget = limits_.max_tracked_agents_total();
    while (total > budget) {
      const std::size_t mean = total / sources_.size();
      auto victim = sources_.end(), fallback = sources_.end();
      for (auto it = sources_.begin(); it != sources_.end() && victim == sources_.end(); ++it) {
        if (it->key == keep) continue;
        if (fallback == sources_.end()) fallback = it;
        if (agents_of(it->value.state) >= mean) victim = it;
      }
      if (victim == sources_.end()) victim = fallback;
      if (victim == sources_.end()) break;  // `keep` alone: its own cap bounds it
      total -= agents_of(victim->value.state);
      evict(victim, ServiceEvent::kSourceEvictedBudget);
    }
    return total;
  }

  // The agents every source's state holds (`agents_of` counts a state's).
  template <typename AgentsOf>
  std::size_t agents(AgentsOf&& agents_of) const {
    std::size_t total = 0;
    for (const auto& e : sources_) total += agents_of(e.value.state);
    return total;
  }

  void evict_idle() { evict_idle(clock_()); }
  std::size_t size() const { return sources_.size(); }

 private:
  struct Entry {
    State state;
    std::int64_t last_stamp_ns = 0;
    std::uint64_t last_sequence = 0;
    std::int64_t last_accepted_ns = 0;  // receiver's clock
    // Sequence numbers after the last accepted one that were seen and refused (a few kept: under
    // a flood of refusals the rest may count as missed too).
    std::vector<std::uint64_t> refused_since_accepted;

    void note_refused(std::uint64_t sequence) {
      if (sequence > last_sequence && refused_since_accepted.size() < kRefusalsRemembered) {
        refused_since_accepted.push_back(sequence);
      }
    }
  };
  static constexpr std::size_t kRefusalsRemembered = 64;
  using Sources = RecencyMap<std::string, Entry>;  // least recently accepted first

  void evict(typename Sources::iterator it, ServiceEvent why) {
    const std::string id = it->key;
    sources_.erase(it);
    if (sink_) sink_(why, id, 1);
  }
  void evict_idle(std::int64_t now) {
    while (!sources_.empty() && stamp_diff_ns(now, sources_.begin()->value.last_accepted_ns) > idle_ns_) {
      evict(sources_.begin(), ServiceEvent::kSourceEvictedIdle);
    }
  }

  config::SourceLimits limits_;
  std::int64_t max_jump_ns_;
  std::int64_t idle_ns_;
  std::function<State()> make_state_;
  ServiceEventSink sink_;
  ReceiverClock clock_;
  Sources sources_;
};

}  // namespace roadcast::core
