// ros2/roadcast_msgs (the ROS 2 message package) says field for field what idl/roadcast.idl says:
// every struct a .msg of the same name, the same fields in the same order with ROS 2's names for
// the IDL's types, the struct's <Name>_Constants as the message's constants, every .msg listed in
// the package's rosidl_generate_interfaces, and every name one ROS 2 accepts.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

const fs::path kIdl = fs::path(ROADCAST_SOURCE_DIR) / "idl/roadcast.idl";
const fs::path kPackage = fs::path(ROADCAST_SOURCE_DIR) / "ros2/roadcast_msgs";

struct Message {
  std::vector<std::string> fields;     // "type name", in ROS 2's types
  std::vector<std::string> constants;  // "uint8 NAME=VALUE"
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string without_comment(const std::string& line, const std::string& marker) {
  const auto at = line.find(marker);
  std::string s = at == std::string::npos ? line : line.substr(0, at);
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

// The IDL's type as a .msg type: the mapping rosidl uses between the two.
std::string ros2_type(const std::string& idl) {
  static const std::map<std::string, std::string> scalars = {{"unsigned long long", "uint64"},
                                                             {"long long", "int64"},
                                                             {"unsigned long", "uint32"},
                                                             {"long", "int32"},
                                                             {"double", "float64"},
                                                             {"float", "float32"},
                                                             {"boolean", "bool"},
                                                             {"string", "string"},
                                                             {"uint8", "uint8"},
                                                             {"octet", "byte"}};
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_match(idl, r, std::regex(R"(sequence<(.+)>)"));
    return r;
  }();
  const std::string element = m.empty() ? idl : m[1].str();
  const auto it = scalars.find(element);
  return (it != scalars.end() ? it->second : element) + (m.empty() ? "" : "[]");
}

std::map<std::string, Message> idl_messages() {
  std::map<std::string, Message> out;
  std::map<std::string, std::vector<std::string>> constants;
  std::istringstream in(read(kIdl));
  std::string line, in_struct, in_constants;
  const std::regex field(
      R"((?:@key )?(sequence<[^>]+>|unsigned long long|long long|unsigned long|long|double|float|boolean|string|uint8|octet|[A-Za-z]+) (\w+);)");
  std::smatch m;
  while (std::getline(in, line)) {
    const std::string s = without_comment(line, "//");
    if (std::regex_match(s, m, std::regex(R"(module (\w+)_Constants \{)"))) {
      in_constants = m[1];
    } else if (std::regex_match(s, m, std::regex(R"(struct (\w+) \{)"))) {
      in_struct = m[1];
      out[in_struct];
    } else if (s.rfind("};", 0) == 0) {
      in_struct.clear();
      in_constants.clear();
    } else if (!in_constants.empty() && std::regex_match(s, m, std::regex(R"(const uint8 (\w+) = (\d+);)"))) {
      constants[in_constants].push_back("uint8 " + m[1].str() + "=" + m[2].str());
    } else if (!in_struct.empty() && std::regex_match(s, m, field)) {
      out[in_struct].fields.push_back(ros2_type(m[1]) + " " + m[2].str());
    } else if (!in_struct.empty() && !s.empty()) {
      ADD_FAILURE() << kIdl << ": a line of struct " << in_struct << " this test does not read: " << s;
    }
  }
  for (auto& [name, c] : constants) {
    EXPECT_TRUE(out.count(name)) << name << "_Constants belongs to no struct";
    out[name].constants = c;
  }
  return out;
}

Message msg_file(const fs::path& p) {
  Message out;
  std::istringstream in(read(p));
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    const std::string s = without_comment(line, "#");
    if (s.empty()) continue;
    if (std::regex_match(s, m, std::regex(R"((\S+) ([A-Z][A-Z0-9_]*)=(\S+))"))) {
      out.constants.push_back(m[1].str() + " " + m[2].str() + "=" + m[3].str());
    } else {
      out.fields.push_back(s);
    }
  }
  return out;
}

TEST(Ros2Messages, EveryIdlStructIsAMessageFieldForField) {
  const std::map<std::string, Message> idl = idl_messages();
  ASSERT_GE(idl.size(), 14u) << "the IDL's structs were not read";
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(kPackage / "msg")) files.insert(entry.path().stem().string());
  for (const auto& [name, expected] : idl) {
    const fs::path p = kPackage / "msg" / (name + ".msg");
    ASSERT_TRUE(fs::exists(p)) << p << " is missing: the IDL has struct " << name;
    const Message actual = msg_file(p);
    EXPECT_EQ(actual.fields, expected.fields) << p;
    EXPECT_EQ(actual.constants, expected.constants) << p << " against " << name << "_Constants";
    files.erase(name);
  }
  EXPECT_TRUE(files.empty()) << "a .msg without a struct in the IDL: " << *files.begin();
}

TEST(Ros2Messages, ThePackageGeneratesEveryMessageAndEveryNameIsOneRos2Takes) {
  const std::string cmake = read(kPackage / "CMakeLists.txt");
  EXPECT_NE(cmake.find("rosidl_generate_interfaces"), std::string::npos);
  EXPECT_NE(read(kPackage / "package.xml").find("<member_of_group>rosidl_interface_packages</member_of_group>"), std::string::npos);
  const std::regex message_name("[A-Z][A-Za-z0-9]*"), field_name("[a-z][a-z0-9_]*");
  for (const auto& entry : fs::directory_iterator(kPackage / "msg")) {
    const std::string name = entry.path().stem().string();
    EXPECT_TRUE(std::regex_match(name, message_name)) << name;
    EXPECT_NE(cmake.find("\"msg/" + name + ".msg\""), std::string::npos) << name << ".msg is not in rosidl_generate_interfaces";
    for (const std::string& f : msg_file(entry.path()).fields) {
      const std::string field = f.substr(f.find(' ') + 1);
      EXPECT_TRUE(std::regex_match(field, field_name) && field.find("__") == std::string::npos && field.back() != '_')
          << name << "." << field << ": ROS 2 field names are lower case, letters, digits and single underscores";
    }
  }
}

}  // namespace
