// runtime::check_config over every program's config: the defaults and shipped files pass, and for
// every bound of every numeric field (found by reflection, so a new field gets its tests by
// itself) a value just outside is refused, naming the field, while the bound itself passes.
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include "autoware_adapter_config.pb.h"
#include "autoware_input_config.pb.h"
#include "eval_config.pb.h"
#include "field_bounds.pb.h"
#include "forecast_service_config.pb.h"
#include "graph_service_config.pb.h"
#include "inspect_config.pb.h"
#include "loadtest_config.pb.h"
#include "runtime/config_check.h"
#include "runtime/config_string_checks.h"
#include "runtime/text_proto.h"
#include "train_config.pb.h"

namespace roadcast::runtime {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

std::vector<std::function<std::unique_ptr<Message>()>> all_configs() {
  return {[] { return std::make_unique<config::GraphServiceConfig>(); },
          [] { return std::make_unique<config::TrajectoryServiceConfig>(); },
          [] { return std::make_unique<config::SpectralServiceConfig>(); },
          [] { return std::make_unique<config::BehaviorServiceConfig>(); },
          [] { return std::make_unique<config::InspectConfig>(); },
          [] { return std::make_unique<config::TrainConfig>(); },
          [] { return std::make_unique<config::EvalConfig>(); },
          [] { return std::make_unique<config::LoadTestConfig>(); },
          [] { return std::make_unique<config::AutowareAdapterConfig>(); },
          [] { return std::make_unique<config::AutowareInputConfig>(); }};
}

// One probe of one bound of one field: in a fresh config of `top`, the field at `path` set just
// outside the bound must be refused by name, and set on the bound must pass.
struct Probe {
  std::size_t config = 0;  // index into all_configs()
  std::string top;         // its type, for the test name
  std::string path;        // field path; a repeated field's element is [0]
  double outside = 0;
  double on_bound = 0;
  std::string sibling;  // the field setting the bound, for a bound set by a sibling
  std::string what;     // "min", "max", "sibling"
};

void PrintTo(const Probe& p, std::ostream* os) { *os << p.top << "." << p.path << " (" << p.what << ")"; }

bool is_integer(const FieldDescriptor& f) {
  return f.cpp_type() != FieldDescriptor::CPPTYPE_DOUBLE && f.cpp_type() != FieldDescriptor::CPPTYPE_FLOAT;
}

std::pair<double, double> representable(const FieldDescriptor& f) {
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      return {std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()};
    case FieldDescriptor::CPPTYPE_UINT32:
      return {0, std::numeric_limits<std::uint32_t>::max()};
    case FieldDescriptor::CPPTYPE_INT64:
      return {-9e18, 9e18};
    case FieldDescriptor::CPPTYPE_UINT64:
      return {0, 1.8e19};
    default:
      return {-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  }
}

// Sets the (possibly repeated: element 0) field `f` of `m` to v.
void set_value(Message& m, const FieldDescriptor& f, double v) {
  const auto& r = *m.GetReflection();
  const bool rep = f.is_repeated();
  if (rep && r.FieldSize(m, &f) == 0) {
    switch (f.cpp_type()) {
      case FieldDescriptor::CPPTYPE_INT32:
        r.AddInt32(&m, &f, 0);
        break;
      case FieldDescriptor::CPPTYPE_UINT32:
        r.AddUInt32(&m, &f, 0);
        break;
      case FieldDescriptor::CPPTYPE_INT64:
        r.AddInt64(&m, &f, 0);
        break;
      case FieldDescriptor::CPPTYPE_UINT64:
        r.AddUInt64(&m, &f, 0);
        break;
      case FieldDescriptor::CPPTYPE_FLOAT:
        r.AddFloat(&m, &f, 0);
        break;
      default:
        r.AddDouble(&m, &f, 0);
        break;
    }
  }
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      rep ? r.SetRepeatedInt32(&m, &f, 0, static_cast<std::int32_t>(v)) : r.SetInt32(&m, &f, static_cast<std::int32_t>(v));
      break;
    case FieldDescriptor::CPPTYPE_UINT32:
      rep ? r.SetRepeatedUInt32(&m, &f, 0, static_cast<std::uint32_t>(v)) : r.SetUInt32(&m, &f, static_cast<std::uint32_t>(v));
      break;
    case FieldDescriptor::CPPTYPE_INT64:
      rep ? r.SetRepeatedInt64(&m, &f, 0, static_cast<std::int64_t>(v)) : r.SetInt64(&m, &f, static_cast<std::int64_t>(v));
      break;
    case FieldDescriptor::CPPTYPE_UINT64:
      rep ? r.SetRepeatedUInt64(&m, &f, 0, static_cast<std::uint64_t>(v)) : r.SetUInt64(&m, &f, static_cast<std::uint64_t>(v));
      break;
    case FieldDescriptor::CPPTYPE_FLOAT:
      rep ? r.SetRepeatedFloat(&m, &f, 0, static_cast<float>(v)) : r.SetFloat(&m, &f, static_cast<float>(v));
      break;
    default:
      rep ? r.SetRepeatedDouble(&m, &f, 0, v) : r.SetDouble(&m, &f, v);
  }
}

double get_value(const Message& m, const FieldDescriptor& f) {
  const auto& r = *m.GetReflection();
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      return r.GetInt32(m, &f);
    case FieldDescriptor::CPPTYPE_UINT32:
      return r.GetUInt32(m, &f);
    case FieldDescriptor::CPPTYPE_INT64:
      return static_cast<double>(r.GetInt64(m, &f));
    case FieldDescriptor::CPPTYPE_UINT64:
      return static_cast<double>(r.GetUInt64(m, &f));
    case FieldDescriptor::CPPTYPE_FLOAT:
      return r.GetFloat(m, &f);
    default:
      return r.GetDouble(m, &f);
  }
}

// Walks `path` ("a.b.c", no index) from `top`, making sub-messages mutable; returns the message
// that holds the last field, and that field.
Message* owner_of(Message& top, const std::string& path, const FieldDescriptor*& field) {
  Message* m = &top;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    field = m->GetDescriptor()->FindFieldByName(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return m;
    m = m->GetReflection()->MutableMessage(m, field);
    start = dot + 1;
  }
}

// Each message type once (SyntheticConfig sits in several configs), at its first place.
void collect_probes(const google::protobuf::Descriptor& d, const std::string& prefix, std::size_t config, const std::string& top,
                    std::set<std::string>& seen, std::vector<Probe>& out) {
  if (!seen.insert(d.full_name()).second) return;
  const std::unique_ptr<Message> fresh(all_configs()[config]());
  for (int i = 0; i < d.field_count(); ++i) {
    const FieldDescriptor& f = *d.field(i);
    const std::string path = prefix + f.name();
    if (f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      if (!f.is_repeated()) collect_probes(*f.message_type(), path + ".", config, top, seen, out);
      continue;
    }
    if (!f.options().HasExtension(config::bounds)) continue;
    const config::FieldBounds& b = f.options().GetExtension(config::bounds);
    const double step = is_integer(f) ? 1.0 : std::max(1e-6, 1e-9 * std::max(std::abs(b.min()), std::abs(b.max())));
    const auto [lowest, highest] = representable(f);
    const std::string at = path + (f.is_repeated() ? "[0]" : "");
    auto add = [&](double outside, double on_bound, const std::string& sibling, const std::string& what) {
      if (outside < lowest || outside > highest) return;  // not expressible in the field's type
      out.push_back({config, top, at, outside, on_bound, sibling, what});
    };
    if (b.has_min()) add(b.min_exclusive() ? b.min() : b.min() - step, b.min_exclusive() ? b.min() + step : b.min(), "", "min");
    if (b.has_max()) add(b.max_exclusive() ? b.max() : b.max() + step, b.max_exclusive() ? b.max() - step : b.max(), "", "max");
    for (const auto& [sibling, strict] : {std::pair{b.less_than_field(), true}, std::pair{b.at_most_field(), false}}) {
      if (sibling.empty()) continue;
      const FieldDescriptor* unused = nullptr;
      std::unique_ptr<Message> probe(fresh->New());
      probe->CopyFrom(*fresh);
      Message* owner = owner_of(*probe, path, unused);
      const double limit = get_value(*owner, *owner->GetDescriptor()->FindFieldByName(sibling));  // its default
      add(strict ? limit : limit + step, strict ? limit - step : limit, sibling, "sibling");
    }
  }
}

std::vector<Probe> all_probes() {
  std::vector<Probe> out;
  std::set<std::string> seen;
  for (std::size_t c = 0; c < all_configs().size(); ++c) {
    const std::unique_ptr<Message> m(all_configs()[c]());
    collect_probes(*m->GetDescriptor(), "", c, m->GetDescriptor()->name(), seen, out);
  }
  return out;
}

// The probed field's own violations of the kind probed: its interval, or its sibling's bound.
// Moving one field may also break another field's bound set by it (shard_count below 1 leaves
// shard_index 0 not below it): those are other fields' and not counted.
std::vector<ConfigViolation> probed(const std::vector<ConfigViolation>& all, const Probe& p) {
  std::vector<ConfigViolation> out;
  for (const auto& v : all) {
    if (v.field == p.path && v.sibling == p.sibling) out.push_back(v);
  }
  return out;
}

class BoundedField : public ::testing::TestWithParam<Probe> {};

TEST_P(BoundedField, JustOutsideIsRefusedByNameAndTheBoundItselfPasses) {
  const Probe& p = GetParam();
  auto with = [&](double value) {
    std::unique_ptr<Message> m(all_configs()[p.config]());
    const FieldDescriptor* f = nullptr;
    Message* owner = owner_of(*m, p.path.substr(0, p.path.find('[')), f);
    set_value(*owner, *f, value);
    return m;
  };
  const auto outside = with(p.outside);
  const auto refused = probed(config_violations(*outside), p);
  ASSERT_EQ(refused.size(), 1u) << p.path << " = " << p.outside << " must be refused";
  EXPECT_FALSE(refused[0].allowed.empty());
  try {
    check_config(*outside, "test.pbtxt");
    FAIL() << "check_config let " << p.path << " = " << p.outside << " through";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test.pbtxt"), std::string::npos) << what;
    EXPECT_NE(what.find(p.path + " = " + refused[0].value + ": allowed " + refused[0].allowed), std::string::npos) << what;
  }
  const auto on_bound = with(p.on_bound);
  const auto passed = probed(config_violations(*on_bound), p);
  EXPECT_TRUE(passed.empty()) << p.path << " = " << p.on_bound << " is on its bound, yet: " << passed.front().allowed;
}

INSTANTIATE_TEST_SUITE_P(EveryConfig, BoundedField, ::testing::ValuesIn(all_probes()), [](const ::testing::TestParamInfo<Probe>& info) {
  std::string name = info.param.top + "_" + info.param.path + "_" + info.param.what;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
});

// Every double of every config must be finite, bounded or not.
TEST(ConfigCheck, NonFiniteDoublesAreRefusedEverywhere) {
  std::set<std::string> seen;
  int checked = 0;
  std::function<void(std::size_t, const google::protobuf::Descriptor&, const std::string&)> walk =
      [&](std::size_t config, const google::protobuf::Descriptor& d, const std::string& prefix) {
        if (!seen.insert(d.full_name()).second) return;
        for (int i = 0; i < d.field_count(); ++i) {
          const FieldDescriptor& f = *d.field(i);
          if (f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE && !f.is_repeated()) {
            walk(config, *f.message_type(), prefix + f.name() + ".");
          } else if (!is_integer(f) && f.cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
            for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
              std::unique_ptr<Message> m(all_configs()[config]());
              const FieldDescriptor* field = nullptr;
              Message* owner = owner_of(*m, prefix + f.name(), field);
              set_value(*owner, *field, bad);
              const std::string at = prefix + f.name() + (f.is_repeated() ? "[0]" : "");
              bool named = false;
              for (const auto& v : config_violations(*m)) named = named || (v.field == at && v.allowed == "finite");
              EXPECT_TRUE(named) << at << " = " << bad;
              ++checked;
            }
          }
        }
      };
  for (std::size_t c = 0; c < all_configs().size(); ++c) walk(c, *all_configs()[c]()->GetDescriptor(), "");
  EXPECT_GT(checked, 100);
}

TEST(ConfigCheck, EveryDefaultPasses) {
  for (const auto& make : all_configs()) {
    const auto m = make();
    const auto v = config_violations(*m);
    EXPECT_TRUE(v.empty()) << m->GetTypeName() << ": " << v.front().field << " = " << v.front().value;
  }
}

template <typename Config>
void expect_valid(const std::filesystem::path& file) {
  Config m;
  load_text_proto(file.string(), m);
  EXPECT_NO_THROW(check_config(m, file.string()));
}

TEST(ConfigCheck, EveryShippedConfigAndRecipePasses) {
  const std::filesystem::path root = ROADCAST_SOURCE_DIR;
  expect_valid<config::GraphServiceConfig>(root / "deploy/config/graph.pbtxt");
  expect_valid<config::TrajectoryServiceConfig>(root / "deploy/config/trajectory.pbtxt");
  expect_valid<config::SpectralServiceConfig>(root / "deploy/config/spectral.pbtxt");
  expect_valid<config::BehaviorServiceConfig>(root / "deploy/config/behavior.pbtxt");
  expect_valid<config::InspectConfig>(root / "deploy/config/inspect.pbtxt");
  expect_valid<config::AutowareAdapterConfig>(root / "deploy/config/autoware.pbtxt");
  expect_valid<config::AutowareInputConfig>(root / "deploy/config/autoware-input.pbtxt");
  expect_valid<config::LoadTestConfig>(root / "tools/loadtest/loadtest.pbtxt");
  expect_valid<config::EvalConfig>(root / "tools/eval/argoverse1.pbtxt");
  int recipes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root / "tools/train/recipes")) {
    if (entry.path().extension() != ".pbtxt") continue;
    expect_valid<config::TrainConfig>(entry.path());
    ++recipes;
  }
  EXPECT_GE(recipes, 5);
}

TEST(ConfigCheck, EveryViolationIsListedAtOnce) {
  config::TrajectoryServiceConfig c;
  c.set_horizon_steps(-3);
  c.set_step_s(0);
  c.mutable_sources()->set_idle_timeout_s(std::nan(""));
  c.set_shard_count(2);
  c.set_shard_index(2);
  const auto v = config_violations(c);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].field, "horizon_steps");
  EXPECT_EQ(v[0].value, "-3");
  EXPECT_EQ(v[0].allowed, "[1, 1000]");
  EXPECT_EQ(v[1].field, "step_s");
  EXPECT_EQ(v[1].allowed, "(0, 60]");
  EXPECT_EQ(v[2].field, "shard_index");
  EXPECT_EQ(v[2].allowed, "< shard_count (2)");
  EXPECT_EQ(v[3].field, "sources.idle_timeout_s");
  EXPECT_EQ(v[3].allowed, "finite");
  EXPECT_THROW(check_config(c, "x"), ConfigError);
}

// What the bounds cannot say of a topic or a source id, said with the file and the field.
TEST(ConfigStringChecks, ForeignTopicsAndSourceIdsAreCheckedNamingTheFileAndField) {
  EXPECT_NO_THROW(check_foreign_topic("rt/perception/object_recognition/tracking/objects", "tracker.topic", "in.pbtxt"));
  for (const char* own : {"", "rc/agents", "rt/roadcast/agents"}) {
    try {
      check_foreign_topic(own, "tracker.topic", "in.pbtxt");
      ADD_FAILURE() << "\"" << own << "\" passed";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("in.pbtxt: tracker.topic = \"" + std::string(own) + "\": allowed", 0), 0u) << e.what();
    }
  }
  EXPECT_NO_THROW(check_source_id("autoware", 64, "tracker.source_id", "in.pbtxt"));
  EXPECT_NO_THROW(check_source_id(std::string(64, 'a'), 64, "tracker.source_id", "in.pbtxt"));
  EXPECT_THROW(check_source_id(std::string(65, 'a'), 64, "tracker.source_id", "in.pbtxt"), ConfigError);
  EXPECT_THROW(check_source_id("", 64, "tracker.source_id", "in.pbtxt"), ConfigError);
}

}  // namespace
}  // namespace roadcast::runtime
