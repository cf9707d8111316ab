#include "data/dataset_selection.h"

#include <set>
#include <sstream>
#include <stdexcept>

#include "data/dataset_reader.h"
#include "data/scene_split.h"
#include "data/synthetic_scene.h"

namespace roadcast::data {

double SelectedScenes::step_s() const {
  std::int64_t step_ns = 0;
  for (const auto* side : {&train, &validation, &test, &irregular_test}) {
    for (const core::Scene& s : *side) {
      if (step_ns != 0 && s.step_ns != step_ns) {
        throw std::runtime_error("scenes of different steps (" + std::to_string(step_ns) + " and " + std::to_string(s.step_ns) + " ns, " +
                                 s.name + "): select one dataset at a time");
      }
      step_ns = s.step_ns;
    }
  }
  return static_cast<double>(step_ns) * 1e-9;
}

SelectedScenes select_scenes(const config::DatasetSelection& selection) {
  SelectedScenes out;
  if (selection.path().empty()) {
    if (!selection.held_out_place().empty())
      throw std::runtime_error("data.held_out_place: for recordings (data.path), not the synthetic generator");
    const auto& synthetic = selection.synthetic();
    auto generate = [&](std::uint64_t seed, std::vector<core::Scene>& side) {
      config::SyntheticConfig c = synthetic;
      c.set_seed(seed);
      SyntheticScene generated = generate_synthetic_scene(c);
      out.styles[generated.scene.name] = std::move(generated.styles);
      side.push_back(std::move(generated.scene));
    };
    for (int k = 0; k < selection.synthetic_train_scenes(); ++k) generate(synthetic.seed() + k, out.train);
    for (int k = 0; k < selection.synthetic_validation_scenes(); ++k) {
      generate(synthetic.seed() + selection.validation_seed_offset() + k, out.validation);
    }
    for (int k = 0; k < selection.synthetic_test_scenes(); ++k) {
      generate(synthetic.seed() + selection.test_seed_offset() + k, out.test);
    }
    out.dataset = "synthetic default";
    std::ostringstream rule;
    rule << "synthetic seeds from " << synthetic.seed() << " train (" << selection.synthetic_train_scenes() << "), from "
         << synthetic.seed() + selection.validation_seed_offset() << " validation (" << selection.synthetic_validation_scenes()
         << "), from " << synthetic.seed() + selection.test_seed_offset() << " test (" << selection.synthetic_test_scenes() << ")";
    out.split_rule = rule.str();
  } else {
    std::optional<DatasetFormat> format;
    if (!selection.format().empty()) {
      format = dataset_format_from_name(selection.format());
      if (!format) throw std::runtime_error("unknown dataset format '" + selection.format() + "'");
    }
    const std::string& held_out = selection.held_out_place();
    std::vector<core::Scene> read;
    for (const std::string& path : selection.path()) {
      out.dataset += (out.dataset.empty() ? "" : " ") + path;
      for (core::Scene& s : read_dataset(path, format, out.read)) read.push_back(std::move(s));
    }
    std::set<std::string> places, test_by_place;
    if (selection.test_per_place()) {
      std::vector<std::pair<std::string, std::string>> place_recordings;
      for (const core::Scene& s : read) place_recordings.emplace_back(s.place, s.recording);
      test_by_place = test_recordings_by_place(place_recordings, selection.test_fraction(), selection.split_seed());
    }
    for (core::Scene& s : read) {
      places.insert(s.place);
      const bool split_test = selection.test_per_place()
                                  ? test_by_place.count(s.recording) > 0
                                  : is_test_recording(s.recording, selection.test_fraction(), selection.split_seed());
      if (!held_out.empty() && split_test && s.place != held_out) continue;  // the split's test side: never trained on
      const bool test = held_out.empty() ? split_test : s.place == held_out;
      if (selection.exclude_irregular() && s.irregular()) {
        if (test) {
          out.irregular_test.push_back(std::move(s));
        } else {
          ++out.irregular_train;
        }
      } else if (test) {
        out.test.push_back(std::move(s));
      } else {
        const bool validation = is_test_recording(s.recording, selection.validation_fraction(), selection.split_seed() + 1);
        (validation ? out.validation : out.train).push_back(std::move(s));
      }
    }
    if (!held_out.empty() && places.count(held_out) == 0) {
      std::string named;
      for (const std::string& p : places) named += (named.empty() ? "" : ", ") + (p.empty() ? "(none)" : p);
      throw std::runtime_error("data.held_out_place '" + held_out + "': no recording of " + out.dataset +
                               " is of it; its places: " + named);
    }
    std::ostringstream rule;
    rule << "recordings by key hash (file name; INTERACTION: location/number): test fraction " << selection.test_fraction()
         << (selection.test_per_place() ? " of each place's recordings, at least one" : "") << " (seed " << selection.split_seed()
         << "), validation " << selection.validation_fraction() << " of the rest"
         << (selection.exclude_irregular() ? ", irregularly sampled files apart" : "");
    if (!held_out.empty())
      rule << "; place " << held_out << " held out: every recording of it is the test side, the other places' test recordings left out";
    out.split_rule = rule.str();
  }
  if (out.train.empty()) throw std::runtime_error(out.dataset + ": no training scenes in this selection");
  if (out.test.empty()) throw std::runtime_error(out.dataset + ": no test scenes in this selection");
  return out;
}

}  // namespace roadcast::data
