#include "data/split_overlap.h"

#include <algorithm>
#include <sstream>

namespace roadcast::data {
namespace {

std::string test_side(const config::DatasetSelection& s) {
  std::ostringstream out;
  out << "test fraction " << s.test_fraction() << (s.test_per_place() ? " of each place" : " by recording") << " (seed " << s.split_seed()
      << ")";
  return out.str();
}

}  // namespace

std::optional<std::string> trained_on_test_side(const config::DatasetSelection& trained, const config::DatasetSelection& scored) {
  if (trained.path().empty() || scored.path().empty()) return std::nullopt;
  if (!std::equal(trained.path().begin(), trained.path().end(), scored.path().begin(), scored.path().end())) return std::nullopt;
  if (test_side(trained) != test_side(scored)) {
    return "it was trained beside the test side of " + test_side(trained) + ", and this evaluation's is " + test_side(scored) +
           ": recordings it trained on may be on it";
  }
  if (!scored.held_out_place().empty() && trained.held_out_place() != scored.held_out_place()) {
    return "this evaluation scores every recording of " + scored.held_out_place() + ", and it " +
           (trained.held_out_place().empty() ? std::string("trained on that place's training recordings")
                                             : "left out " + trained.held_out_place() + ", not that place");
  }
  return std::nullopt;
}

}  // namespace roadcast::data
