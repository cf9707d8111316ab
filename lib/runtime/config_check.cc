#include "runtime/config_check.h"

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "field_bounds.pb.h"

namespace roadcast::runtime {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

bool is_numeric(const FieldDescriptor& f) {
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64:
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
      return true;
    default:
      return false;
  }
}

bool is_floating(const FieldDescriptor& f) {
  return f.cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE || f.cpp_type() == FieldDescriptor::CPPTYPE_FLOAT;
}

template <typename T>
std::pair<double, std::string> number(T v) {
  return {static_cast<double>(v), fmt::format("{}", v)};
}

// The value (element `index` of a repeated field, else the field's value or default) as a double,
// and as written.
std::pair<double, std::string> numeric_value(const Message& m, const FieldDescriptor& f, int index) {
  const Reflection& r = *m.GetReflection();
  const bool rep = f.is_repeated();
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_INT32:
      return number(rep ? r.GetRepeatedInt32(m, &f, index) : r.GetInt32(m, &f));
    case FieldDescriptor::CPPTYPE_INT64:
      return number(rep ? r.GetRepeatedInt64(m, &f, index) : r.GetInt64(m, &f));
    case FieldDescriptor::CPPTYPE_UINT32:
      return number(rep ? r.GetRepeatedUInt32(m, &f, index) : r.GetUInt32(m, &f));
    case FieldDescriptor::CPPTYPE_UINT64:
      return number(rep ? r.GetRepeatedUInt64(m, &f, index) : r.GetUInt64(m, &f));
    case FieldDescriptor::CPPTYPE_FLOAT:
      return number(rep ? r.GetRepeatedFloat(m, &f, index) : r.GetFloat(m, &f));
    default:
      return number(rep ? r.GetRepeatedDouble(m, &f, index) : r.GetDouble(m, &f));
  }
}

std::string interval(const config::FieldBounds& b) {
  if (b.has_min() && b.has_max()) {
    return fmt::format("{}{}, {}{}", b.min_exclusive() ? "(" : "[", b.min(), b.max(), b.max_exclusive() ? ")" : "]");
  }
  if (b.has_min()) return fmt::format("{} {}", b.min_exclusive() ? ">" : ">=", b.min());
  if (b.has_max()) return fmt::format("{} {}", b.max_exclusive() ? "<" : "<=", b.max());
  return "";
}

struct Broken {
  std::string allowed;
  std::string sibling;
};

// What the value breaks of `b`, if anything: the interval, or the bound set by a sibling field.
std::optional<Broken> broken_bound(const Message& m, const config::FieldBounds& b, double v) {
  const bool below_min = b.has_min() && (b.min_exclusive() ? !(v > b.min()) : !(v >= b.min()));
  const bool above_max = b.has_max() && (b.max_exclusive() ? !(v < b.max()) : !(v <= b.max()));
  if (below_min || above_max) return Broken{interval(b), ""};
  for (const auto& [name, strict] : {std::pair{b.less_than_field(), true}, std::pair{b.at_most_field(), false}}) {
    if (name.empty()) continue;
    const FieldDescriptor* other = m.GetDescriptor()->FindFieldByName(name);
    if (other == nullptr || other->is_repeated() || !is_numeric(*other)) {
      return Broken{fmt::format("a bound on '{}', which is not a numeric field of {} (a schema error)", name, m.GetTypeName()), name};
    }
    const auto [limit, written] = numeric_value(m, *other, 0);
    if (strict ? !(v < limit) : !(v <= limit)) return Broken{fmt::format("{} {} ({})", strict ? "<" : "<=", name, written), name};
  }
  return std::nullopt;
}

void check_message(const Message& m, const std::string& prefix, std::vector<ConfigViolation>& out) {
  const Reflection& r = *m.GetReflection();
  const auto& d = *m.GetDescriptor();
  for (int i = 0; i < d.field_count(); ++i) {
    const FieldDescriptor& f = *d.field(i);
    const std::string path = prefix + f.name();
    const int count = f.is_repeated() ? r.FieldSize(m, &f) : 1;
    for (int k = 0; k < count; ++k) {
      const std::string where = f.is_repeated() ? fmt::format("{}[{}]", path, k) : path;
      if (f.cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
        check_message(f.is_repeated() ? r.GetRepeatedMessage(m, &f, k) : r.GetMessage(m, &f), where + ".", out);
        continue;
      }
      if (!is_numeric(f)) continue;
      const auto [v, written] = numeric_value(m, f, k);
      if (is_floating(f) && !std::isfinite(v)) {
        out.push_back({where, written, "finite", ""});
        continue;
      }
      if (!f.options().HasExtension(config::bounds)) continue;
      if (auto broken = broken_bound(m, f.options().GetExtension(config::bounds), v)) {
        out.push_back({where, written, std::move(broken->allowed), std::move(broken->sibling)});
      }
    }
  }
}

}  // namespace

std::vector<ConfigViolation> config_violations(const Message& config) {
  std::vector<ConfigViolation> out;
  check_message(config, "", out);
  return out;
}

void check_config(const Message& config, const std::string& origin) {
  const auto violations = config_violations(config);
  if (violations.empty()) return;
  std::string what =
      fmt::format("{}: invalid {} ({} field{}):", origin, config.GetTypeName(), violations.size(), violations.size() == 1 ? "" : "s");
  for (const auto& v : violations) what += fmt::format("\n  {} = {}: allowed {}", v.field, v.value, v.allowed);
  throw ConfigError(what);
}

}  // namespace roadcast::runtime
