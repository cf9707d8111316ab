// Per-source ordering for stages whose input is not an agent frame (rc/graph, rc/spectrum_forecast):
// a bounded set of sources, stamps strictly increasing within each, and the gap in sequence
// numbers counted. A refused sample leaves the source's state as it was.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/rejection.h"

namespace roadcast::core {

class SourceOrder {
 public:
  explicit SourceOrder(std::size_t max_sources) : max_sources_(max_sources) {}

  struct Admitted {
    std::optional<RejectReason> refused;
    std::uint64_t missed_frames = 0;
  };
  Admitted admit(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence);
  std::size_t sources() const { return last_.size(); }

 private:
  struct Last {
    std::int64_t stamp_ns;
    std::uint64_t sequence;
  };
  std::size_t max_sources_;
  std::map<std::string, Last> last_;
};

}  // namespace roadcast::core
