#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/topic_names.h"
#include "security/distinguished_name.h"
#include "security/governance_document.h"
#include "security/openssl_command.h"
#include "security/permissions_document.h"
#include "security/topic_grants.h"
#include "util/private_temp_dir.h"

namespace roadcast::security {
namespace {

namespace fs = std::filesystem;
using Attributes = std::vector<std::pair<std::string, std::string>>;

// A command's standard output and exit status.
std::pair<std::string, int> run(const std::string& command) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return {"", -1};
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, p) != nullptr) out += buffer;
  return {out, pclose(p)};
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("roadcast-security-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Well-formed XML by xmllint's reading, the error text otherwise.
std::string xml_problems(const std::string& xml, const fs::path& dir) {
  const fs::path f = dir / "document.xml";
  std::ofstream(f) << xml;
  const auto [out, status] = run("xmllint --noout " + shell_quoted(f.string()) + " 2>&1");
  return status == 0 ? "" : out;
}

std::string between(const std::string& s, const std::string& open, const std::string& close) {
  const auto a = s.find(open);
  if (a == std::string::npos) return "";
  const auto b = s.find(close, a + open.size());
  return b == std::string::npos ? "" : s.substr(a + open.size(), b - a - open.size());
}

TEST(DistinguishedName, Rfc2253ListsTheAttributesInReverseAndEscapesItsSpecials) {
  const DistinguishedName plain({{"O", "RoadCast"}, {"CN", "roadcast-graph"}});
  EXPECT_EQ(plain.rfc2253(), "CN=roadcast-graph,O=RoadCast");
  EXPECT_EQ(plain.openssl_subject(), "/O=RoadCast/CN=roadcast-graph");
  const DistinguishedName special({{"O", "RoadCast, Inc. <R&D>"}, {"CN", "#a+b; c "}});
  EXPECT_EQ(special.rfc2253(), "CN=\\#a\\+b\\; c\\ ,O=RoadCast\\, Inc. \\<R&D\\>");
  EXPECT_THROW(DistinguishedName(Attributes{}), std::invalid_argument);
  EXPECT_THROW(DistinguishedName(Attributes{{"O", ""}}), std::invalid_argument);
  EXPECT_THROW(DistinguishedName(Attributes{{"O=1", "x"}}), std::invalid_argument);
  EXPECT_THROW(DistinguishedName(Attributes{{"CN", "a\nb"}}), std::invalid_argument);
  EXPECT_THROW(DistinguishedName(Attributes{{"CN",
                                             "Stra\xc3\x9f"
                                             "e"}}),
               std::invalid_argument)
      << "not ASCII";
}

// The string the plugin compares against is openssl's, so openssl decides: a certificate made
// with openssl_subject() prints rfc2253() under -nameopt RFC2253, specials and all.
TEST(DistinguishedName, OpensslMakesTheSubjectAndPrintsItBackAsRfc2253) {
  const fs::path dir = scratch_dir("dn");
  for (const DistinguishedName& dn : {DistinguishedName({{"O", "RoadCast"}, {"CN", "roadcast-graph"}}),
                                      DistinguishedName({{"C", "DE"}, {"O", "RoadCast, Inc. / R+D"}, {"CN", "planner=1"}})}) {
    const fs::path key = dir / "key.pem", cert = dir / "cert.pem";
    const auto [made_out, made] =
        run("openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -sha256 -days 1 -keyout " +
            shell_quoted(key.string()) + " -out " + shell_quoted(cert.string()) + " -subj " + shell_quoted(dn.openssl_subject()) + " 2>&1");
    ASSERT_EQ(made, 0) << made_out;
    const auto [subject, printed] = run("openssl x509 -noout -subject -nameopt RFC2253 -in " + shell_quoted(cert.string()));
    ASSERT_EQ(printed, 0);
    EXPECT_EQ(subject, "subject=" + dn.rfc2253() + "\n");
  }
  fs::remove_all(dir);
}

// openssl's output goes to a folder of the process's own (mkdtemp, owner only): links planted in
// $TMPDIR at the names the output once had (roadcast-openssl-PID-N.log) are never followed, and
// nothing is left behind.
TEST(OpensslCommand, ItsOutputNeverGoesThroughALinkPlantedInTheSharedTempFolder) {
  const fs::path tmp = scratch_dir("planted");
  const fs::path victim = tmp / "victim.txt";
  { std::ofstream(victim) << "keep me\n"; }
  for (int n = 0; n < 64; ++n) {
    fs::create_symlink(victim, tmp / ("roadcast-openssl-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".log"));
  }
  const char* before = std::getenv("TMPDIR");
  const std::string kept = before != nullptr ? before : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);
  const CommandResult r = run_openssl({"version"});
  const util::PrivateTempDir dir;
  const auto mode = fs::status(dir.path()).permissions();
  const fs::path made = dir.path();
  if (before != nullptr) {
    ::setenv("TMPDIR", kept.c_str(), 1);
  } else {
    ::unsetenv("TMPDIR");
  }
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("OpenSSL", 0), 0u) << r.output;
  std::ifstream in(victim);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "keep me") << "openssl's output went through a planted link";
  EXPECT_EQ(made.parent_path(), tmp);
  EXPECT_EQ(mode & fs::perms::all, fs::perms::owner_all) << "the private folder is its owner's alone";
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(tmp)) left += e.path().filename().string().rfind("roadcast-", 0) == 0 && !e.is_symlink();
  EXPECT_EQ(left, 1u) << "only the folder still held above";
  fs::remove_all(tmp);
}

TEST(TopicGrants, EachProgramGetsExactlyItsTopicsAndEveryServiceItsStatus) {
  const std::set<std::string> topics(std::begin(core::kTopics), std::end(core::kTopics));
  std::set<std::string> names;
  for (const TopicGrant& g : program_grants()) {
    EXPECT_NO_THROW(check_grant(g)) << g.identity;
    EXPECT_TRUE(names.insert(g.identity).second) << g.identity << " twice";
    for (const auto* list : {&g.publish, &g.subscribe}) {
      for (const std::string& t : *list) EXPECT_TRUE(topics.count(t)) << g.identity << ": " << t;
    }
  }
  for (const char* service : {"roadcast-graph", "roadcast-trajectory", "roadcast-spectral", "roadcast-behavior", "roadcast-autoware",
                              "roadcast-autoware-input"}) {
    const auto g = program_grant(service);
    ASSERT_TRUE(g) << service;
    EXPECT_EQ(g->publish.size(), 2u) << service << ": its output and rc/status, nothing else";
    EXPECT_EQ(g->publish.back(), core::kStatusTopic) << service;
  }
  const auto graph = program_grant("roadcast-graph");
  EXPECT_EQ(graph->publish, std::vector<std::string>({"rc/graph", "rc/status"}));
  EXPECT_EQ(graph->subscribe, std::vector<std::string>({"rc/agents"}));
  EXPECT_EQ(program_grant("roadcast-replay")->publish,
            std::vector<std::string>({"rc/agents", "rt/perception/object_recognition/tracking/objects"}));
  const auto input = program_grant("roadcast-autoware-input");
  EXPECT_EQ(input->publish, std::vector<std::string>({"rc/agents", "rc/status"}));
  EXPECT_EQ(input->subscribe, std::vector<std::string>({"rt/perception/object_recognition/tracking/objects"}));
  EXPECT_TRUE(program_grant("roadcast-echo")->publish.empty()) << "the echo tool only reads";
  EXPECT_FALSE(program_grant("planner"));
}

TEST(TopicGrants, RefusesNamesThatCannotNameAFolderAndTopicsOutsideRoadCast) {
  EXPECT_NO_THROW(check_grant({"planner_2.v1", {}, {"rc/behavior"}}));
  for (const std::string& bad : std::vector<std::string>{"", ".hidden", "a/b", "a b", std::string(65, 'x')}) {
    EXPECT_THROW(check_grant({bad, {}, {}}), std::invalid_argument) << "\"" << bad << "\"";
  }
  EXPECT_NO_THROW(check_grant({"planner", {}, {"rt/perception/object_recognition/objects"}}));
  for (const std::string bad : {"behavior", "rc/", "rc/a b", "rc/*", "rc/x/", "other/rc/agents", "rt/", "rt/a b", "/perception/objects"}) {
    EXPECT_THROW(check_grant({"planner", {bad}, {}}), std::invalid_argument) << bad;
    EXPECT_THROW(check_grant({"planner", {}, {bad}}), std::invalid_argument) << bad;
  }
}

TEST(PermissionsDocument, GrantsTheTopicsInTheirSectionsAndDeniesTheRest) {
  const fs::path dir = scratch_dir("permissions");
  const TopicGrant grant = {"planner", {}, {"rc/behavior", "rc/trajectory_forecast"}};
  const std::string xml = permissions_xml(grant, "CN=planner,O=RoadCast\\, Inc.", {1'800'000'000, 1'900'000'000}, {5, 9});
  EXPECT_EQ(xml_problems(xml, dir), "");
  EXPECT_EQ(between(xml, "<subject_name>", "</subject_name>"), "CN=planner,O=RoadCast\\, Inc.");
  EXPECT_EQ(xml.find("<publish>"), std::string::npos) << "nothing to publish: no publish rule";
  const std::string subscribe = between(xml, "<subscribe>", "</subscribe>");
  EXPECT_NE(subscribe.find("<topic>rc/behavior</topic>"), std::string::npos);
  EXPECT_NE(subscribe.find("<topic>rc/trajectory_forecast</topic>"), std::string::npos);
  EXPECT_NE(subscribe.find("<topic>rt/roadcast/behavior</topic>"), std::string::npos) << "a grant holds under ROS 2's naming too";
  EXPECT_NE(subscribe.find("<topic>rt/roadcast/trajectory_forecast</topic>"), std::string::npos);
  EXPECT_EQ(between(xml, "<default>", "</default>"), "DENY");
  EXPECT_EQ(between(xml, "<min>", "</min>"), "5");
  EXPECT_EQ(between(xml, "<max>", "</max>"), "9");
  EXPECT_EQ(between(xml, "<not_before>", "</not_before>"), "2027-01-15T08:00:00");
  EXPECT_EQ(between(xml, "<not_after>", "</not_after>"), "2030-03-17T17:46:40");
  const std::string graph = permissions_xml(*program_grant("roadcast-graph"), "CN=roadcast-graph,O=RoadCast", {0, 1});
  EXPECT_EQ(between(between(graph, "<publish>", "</publish>"), "<topics>", "</topics>"),
            "\n            <topic>rc/graph</topic>\n            <topic>rt/roadcast/graph</topic>\n"
            "            <topic>rc/status</topic>\n            <topic>rt/roadcast/status</topic>\n          ");
  EXPECT_THROW(permissions_xml(grant, "", {0, 1}), std::invalid_argument);
  EXPECT_THROW(permissions_xml(grant, "CN=planner", {1, 1}), std::invalid_argument);
  EXPECT_THROW(permissions_xml(grant, "CN=planner", {0, 1}, {9, 5}), std::invalid_argument);
  EXPECT_THROW(permissions_xml({"bad name", {}, {}}, "CN=planner", {0, 1}), std::invalid_argument);
  fs::remove_all(dir);
}

// The documents state UTC whatever the zone of the machine that writes them.
TEST(PermissionsDocument, ValidityIsWrittenInUtcInAnyLocalTimeZone) {
  const char* before = std::getenv("TZ");
  const std::string saved = before ? before : "";
  for (const char* zone : {"XYZ-9", "ABC+5:30", "UTC0"}) {  // POSIX zones: no tzdata needed
    ::setenv("TZ", zone, 1);
    ::tzset();
    EXPECT_EQ(utc_date_time(0), "1970-01-01T00:00:00") << zone;
    EXPECT_EQ(utc_date_time(1'800'000'000), "2027-01-15T08:00:00") << zone;
  }
  if (before)
    ::setenv("TZ", saved.c_str(), 1);
  else
    ::unsetenv("TZ");
  ::tzset();
}

TEST(GovernanceDocument, NobodyJoinsUnauthenticatedDataIsEncryptedStatusSigned) {
  const fs::path dir = scratch_dir("governance");
  const std::string xml = governance_xml(roadcast_governance({0, 232}));
  EXPECT_EQ(xml_problems(xml, dir), "");
  EXPECT_EQ(between(xml, "<allow_unauthenticated_participants>", "</"), "false");
  EXPECT_EQ(between(xml, "<enable_join_access_control>", "</"), "true");
  EXPECT_EQ(between(xml, "<discovery_protection_kind>", "</"), "ENCRYPT");
  EXPECT_EQ(between(xml, "<liveliness_protection_kind>", "</"), "ENCRYPT");
  // The first matching rule applies: rc/status (and rt/roadcast/status, its ROS 2 name) before
  // the rule for every other topic.
  const auto rest = xml.find("<topic_expression>*</topic_expression>");
  ASSERT_NE(rest, std::string::npos);
  for (const char* name : {"rc/status", "rt/roadcast/status"}) {
    const auto status = xml.find(std::string("<topic_expression>") + name + "</topic_expression>");
    ASSERT_NE(status, std::string::npos) << name;
    EXPECT_LT(status, rest) << name;
    EXPECT_EQ(between(xml.substr(status), "<data_protection_kind>", "</"), "SIGN") << name;
  }
  EXPECT_EQ(between(xml.substr(rest), "<data_protection_kind>", "</"), "ENCRYPT");
  EXPECT_EQ(between(xml.substr(rest), "<metadata_protection_kind>", "</"), "ENCRYPT");
  Governance none = roadcast_governance();
  none.topics.clear();
  EXPECT_THROW(governance_xml(none), std::invalid_argument);
  EXPECT_THROW(governance_xml(roadcast_governance({9, 5})), std::invalid_argument);
  fs::remove_all(dir);
}

// A closed network may trade the encryption for its cost: the data topics signed or unprotected,
// rc/status never more than signed, discovery and liveliness encrypted whatever the choice.
TEST(GovernanceDocument, TheDataTopicsProtectionIsAChoiceAndStatusNeverExceedsSigning) {
  for (const Protection p : {Protection::kNone, Protection::kSign, Protection::kEncrypt}) {
    const Governance g = roadcast_governance({}, p);
    ASSERT_EQ(g.topics.size(), 3u);
    EXPECT_EQ(g.topics[2].expression, "*");
    EXPECT_EQ(g.topics[2].data, p);
    EXPECT_EQ(g.topics[2].metadata, p);
    for (int status = 0; status < 2; ++status) {
      EXPECT_EQ(g.topics[status].data, p == Protection::kNone ? Protection::kNone : Protection::kSign) << protection_name(p);
    }
    EXPECT_EQ(g.discovery, Protection::kEncrypt);
    EXPECT_EQ(protection_from_name(protection_name(p)), p);
  }
  EXPECT_FALSE(protection_from_name("encrypt")) << "the names are the documents' own, upper case";
}

}  // namespace
}  // namespace roadcast::security
