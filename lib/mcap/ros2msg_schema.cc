#include "mcap/ros2msg_schema.h"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace roadcast::mcap {
namespace {

const std::set<std::string>& primitive_types() {
  static const std::set<std::string> types = {"bool",   "byte",  "char",   "float32", "float64", "int8",   "uint8",  "int16",
                                              "uint16", "int32", "uint32", "int64",   "uint64",  "string", "wstring"};
  return types;
}

// "Agent[]", "Agent[4]", "Agent[<=4]" -> "Agent"; "string<=8" -> "string".
std::string base_type(std::string token) {
  token = token.substr(0, token.find('['));
  return token.substr(0, token.find("<="));
}

std::string resource_name(const std::string& type, const std::string& package) {
  const auto slash = type.find('/');
  if (slash == std::string::npos) return package + "/msg/" + type;
  if (type.find('/', slash + 1) != std::string::npos) return type;  // already pkg/msg/Type
  return type.substr(0, slash) + "/msg/" + type.substr(slash + 1);
}

std::string package_of(const std::string& resource) { return resource.substr(0, resource.find('/')); }

// "p/msg/T" -> "p/T": how rosbag2 names a dependency on its MSG line (the name as a .msg field
// writes it), and the only form ROS 2's decoders match a field of another package against.
std::string field_type_name(const std::string& resource) {
  const auto first = resource.find('/');
  const auto last = resource.rfind('/');
  return first == last ? resource : resource.substr(0, first) + resource.substr(last);
}

}  // namespace

std::vector<std::string> used_message_types(const std::string& msg_text, const std::string& package) {
  std::vector<std::string> used;
  std::istringstream lines(msg_text);
  std::string line;
  while (std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream fields(line);
    std::string type;
    if (!(fields >> type)) continue;
    const std::string base = base_type(type);
    if (primitive_types().count(base) != 0) continue;
    const std::string name = resource_name(base, package);
    if (std::find(used.begin(), used.end(), name) == used.end()) used.push_back(name);
  }
  return used;
}

std::string ros2msg_schema(const std::string& type, const MsgDefinitions& definitions) {
  auto definition = [&](const std::string& name, const std::string& user) -> const std::string& {
    const auto it = definitions.find(name);
    if (it == definitions.end()) {
      throw std::invalid_argument("no .msg definition of " + name + (user.empty() ? "" : " (used by " + user + ")"));
    }
    return it->second;
  };
  std::string schema = definition(type, "");
  std::set<std::string> written = {type};
  // Depth first, each type after the one that first uses it.
  std::vector<std::pair<std::string, std::string>> pending;  // (type, user)
  auto push_used = [&](const std::string& user) {
    const auto used = used_message_types(definition(user, ""), package_of(user));
    for (auto it = used.rbegin(); it != used.rend(); ++it) pending.emplace_back(*it, user);
  };
  push_used(type);
  while (!pending.empty()) {
    const auto [name, user] = pending.back();
    pending.pop_back();
    if (!written.insert(name).second) continue;
    const std::string& text = definition(name, user);
    if (!schema.empty() && schema.back() != '\n') schema += '\n';
    schema += std::string(80, '=') + "\nMSG: " + field_type_name(name) + "\n" + text;
    push_used(name);
  }
  return schema;
}

}  // namespace roadcast::mcap
