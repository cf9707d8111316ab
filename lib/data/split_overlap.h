// Whether a model trained on one selection's training side may meet its own training recordings on
// another selection's test side: what roadcast-eval checks for every model against the selection
// it scores on (a model file carries its training config, selection and all). Recordings only, and
// only when both selections name the same paths as written: the synthetic generator and other data
// are not checked.
#pragma once

#include <optional>
#include <string>

#include "dataset_selection.pb.h"

namespace roadcast::data {

// Why `scored`'s test side may hold recordings `trained` trained or validated on, or nothing:
// another test fraction, seed or rule (test_per_place), or a held-out place scored whole that the
// model did not leave out. A model that left a place out scores honestly on the split it was
// trained beside, since it never trained on that split's test side.
std::optional<std::string> trained_on_test_side(const config::DatasetSelection& trained, const config::DatasetSelection& scored);

}  // namespace roadcast::data
