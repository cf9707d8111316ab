// RoadCast under DDS Security, against outsiders: participants without credentials, of another
// CA, or without the permission they try to use get nothing and inject nothing, and a program
// whose credentials do not hold stops at start naming the file and why. Each test on its own
// domain, in its own process (a process runs on one DDS profile).
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "dds/participant.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "security/keystore.h"
#include "steps/agent_frame_conversion.h"
#include "util/child_process.h"
#include "util/text_file.h"

namespace roadcast {
namespace {

namespace fs = std::filesystem;
using util::ChildProcess;
using namespace std::chrono_literals;
using AgentsWriter = dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>;
using GraphReader = dds::Reader<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType>;

fs::path work_dir(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("roadcast-secured-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

fs::path new_keystore(const fs::path& dir) {
  const fs::path k = dir / "keystore";
  security::create_keystore(k, {});
  return k;
}

std::vector<std::string> secured(int domain, const fs::path& keystore, std::vector<std::string> args) {
  args.insert(args.end(), {"--domain", std::to_string(domain), "--keystore", keystore.string(), "--log-level", "warn"});
  return args;
}

// The secured graph service, a secured replay looping a small synthetic scene and a secured echo
// of rc/graph (its JSON lines in DIR/graph.jsonl): the legitimate pipeline an outsider faces.
struct SecuredGraphPipeline {
  SecuredGraphPipeline(int domain, const fs::path& keystore, const fs::path& dir) : echo_out(dir / "graph.jsonl") {
    graph = std::make_unique<ChildProcess>(ROADCAST_GRAPH_SERVICE, secured(domain, keystore, {}), (dir / "graph.log").string(), true);
    echo = std::make_unique<ChildProcess>(
        ROADCAST_ECHO_TOOL, secured(domain, keystore, {"rc/graph", "--json", "--count", "20", "--timeout", "60"}), echo_out.string());
    replay = std::make_unique<ChildProcess>(
        ROADCAST_REPLAY_TOOL,
        secured(domain, keystore, {"--synthetic", "--agents", "20", "--duration", "3", "--rate", "2", "--loop", "--wait-subscribers", "1"}),
        (dir / "replay.log").string(), true);
  }
  // The echo's exit code: 0 once it had its 20 graphs.
  int echo_result() { return echo->wait(60s).value_or(-1); }
  std::string echoed() const { return util::read_text_file(echo_out.string()); }
  ~SecuredGraphPipeline() {
    replay->stop(2s);
    graph->stop(2s);
    echo->stop(2s);
  }
  fs::path echo_out;
  std::unique_ptr<ChildProcess> graph, echo, replay;
};

// A probe frame of `source` with one agent, sequence k.
::roadcast_msgs::msg::AgentFrame injected_frame(const std::string& source, std::uint64_t k) {
  core::Frame f;
  f.agents.resize(1);
  f.stamp_ns = static_cast<std::int64_t>(k + 1) * 100'000'000;
  f.sequence = k;
  return steps::to_agent_frame(source, f);
}

// Writes injected frames for as long as the pipeline's echo takes to get its graphs.
void inject_while_the_pipeline_runs(AgentsWriter& writer, SecuredGraphPipeline& pipeline, const std::string& source) {
  for (std::uint64_t k = 0; pipeline.echo->running() && k < 1200; ++k) {
    ::roadcast_msgs::msg::AgentFrame s = injected_frame(source, k);
    writer.write(s);
    std::this_thread::sleep_for(50ms);
  }
}

TEST(Secured, AParticipantWithoutCredentialsDiscoversNothingSecuredAndInjectsNothing) {
  const int domain = 91;
  const fs::path dir = work_dir("plain");
  const fs::path keystore = new_keystore(dir);
  SecuredGraphPipeline pipeline(domain, keystore, dir);
  dds::DdsParticipant plain(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  GraphReader graphs(plain, core::kGraphTopic);
  dds::Reader<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> agents(plain, core::kAgentsTopic);
  AgentsWriter writer(plain, core::kAgentsTopic);
  inject_while_the_pipeline_runs(writer, pipeline, "plain-intruder");
  ASSERT_EQ(pipeline.echo_result(), 0) << "the secured pipeline ran: " << pipeline.echoed();
  // Each plain endpoint matched only its plain sibling in this participant, none of the pipeline's.
  EXPECT_EQ(graphs.matched(), 0) << "no secured writer of rc/graph matched the plain reader";
  EXPECT_EQ(agents.matched(), 1) << "the plain reader of rc/agents matched this participant's writer alone";
  EXPECT_EQ(writer.matched(), 1) << "the plain writer of rc/agents matched this participant's reader alone";
  ::roadcast_msgs::msg::TrafficGraph g;
  EXPECT_FALSE(graphs.take(g)) << "a plain reader got a secured graph";
  ::roadcast_msgs::msg::AgentFrame a;
  std::size_t own = 0;
  while (agents.take(a)) {
    EXPECT_EQ(a.source_id(), "plain-intruder") << "a plain reader got the secured replay's frames";
    ++own;
  }
  EXPECT_GT(own, 0u) << "the plain reader works: it gets its own participant's frames";
  EXPECT_EQ(pipeline.echoed().find("plain-intruder"), std::string::npos) << "a plain writer's frame reached the secured graph service";
  fs::remove_all(dir);
}

TEST(Secured, AnIdentityOfAnotherCaIsRefusedAndInjectsNothing) {
  const int domain = 92;
  const fs::path dir = work_dir("rogue");
  const fs::path keystore = new_keystore(dir);
  // A keystore of its own, good in itself, with an identity named as the real replay.
  const fs::path rogue = dir / "rogue";
  security::create_keystore(rogue, {});
  SecuredGraphPipeline pipeline(domain, keystore, dir);
  dds::DdsParticipant p(domain, ROADCAST_SECURE_DDS_PROFILE, {rogue.string(), "roadcast-replay"});
  AgentsWriter writer(p, core::kAgentsTopic);
  inject_while_the_pipeline_runs(writer, pipeline, "rogue-intruder");
  ASSERT_EQ(pipeline.echo_result(), 0) << "the secured pipeline ran on, unaffected: " << pipeline.echoed();
  EXPECT_EQ(writer.matched(), 0) << "the graph service never matched the rogue writer";
  EXPECT_EQ(pipeline.echoed().find("rogue-intruder"), std::string::npos) << "a rogue frame reached the graph service";
  fs::remove_all(dir);
}

// An authenticated consumer allowed only rc/behavior: its writer of rc/agents and its readers of
// any other topic are refused at creation; its rc/behavior reader gets the behavior service's labels.
TEST(Secured, AnIdentityAllowedOnlyBehaviorGetsBehaviorAndCanNeitherWriteNorReadAnythingElse) {
  const int domain = 93;
  const fs::path dir = work_dir("behavior-only");
  const fs::path keystore = new_keystore(dir);
  security::add_identity(keystore, {"planner", {}, {core::kBehaviorTopic}}, {});
  std::vector<std::unique_ptr<ChildProcess>> services;
  for (const char* s : {"graph", "spectral", "behavior"}) {
    services.push_back(std::make_unique<ChildProcess>(ROADCAST_SERVICE_DIR "/roadcast-" + std::string(s), secured(domain, keystore, {}),
                                                      (dir / (std::string(s) + ".log")).string(), true));
  }
  dds::DdsParticipant p(domain, ROADCAST_SECURE_DDS_PROFILE, {keystore.string(), "planner"});
  EXPECT_THROW(AgentsWriter(p, core::kAgentsTopic), std::runtime_error) << "no permission to publish rc/agents";
  EXPECT_THROW(GraphReader(p, core::kGraphTopic), std::runtime_error) << "no permission to read rc/graph";
  EXPECT_THROW((dds::Reader<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>(
                   p, core::kTrajectoryForecastTopic)),
               std::runtime_error);
  dds::Reader<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType> behaviors(p, core::kBehaviorTopic);
  ChildProcess replay(
      ROADCAST_REPLAY_TOOL,
      secured(domain, keystore, {"--synthetic", "--agents", "20", "--duration", "3", "--rate", "2", "--loop", "--wait-subscribers", "2"}),
      (dir / "replay.log").string(), true);
  std::size_t received = 0;
  const auto end = std::chrono::steady_clock::now() + 60s;
  ::roadcast_msgs::msg::BehaviorForecast b;
  while (received < 5 && std::chrono::steady_clock::now() < end) {
    behaviors.wait(100ms);
    while (behaviors.take(b)) received += !b.agents().empty();
  }
  EXPECT_GE(received, 5u) << "labelled frames on rc/behavior";
  replay.stop(2s);
  for (auto& s : services) EXPECT_EQ(s->stop(2s), 0) << "every service ran on and stopped cleanly";
  fs::remove_all(dir);
}

// In place of Autoware's prediction under DDS Security: the replay plays Autoware's tracker as its
// own identity, the input side turns each message into an rc/agents frame as its own, and an echo
// reads the frames; an identity that may not publish the tracker's topic cannot.
TEST(Secured, TheInputSideRunsAsItsOwnIdentityFromTheTrackerToTheFrames) {
  const int domain = 11;
  const fs::path dir = work_dir("tracker-input");
  const fs::path keystore = new_keystore(dir);
  ChildProcess input(ROADCAST_SERVICE_DIR "/roadcast-autoware-input", secured(domain, keystore, {}), (dir / "input.log").string(), true);
  const fs::path echo_out = dir / "agents.jsonl";
  ChildProcess echo(ROADCAST_ECHO_TOOL, secured(domain, keystore, {"rc/agents", "--json", "--count", "10", "--timeout", "60"}),
                    echo_out.string());
  ChildProcess replay(ROADCAST_REPLAY_TOOL,
                      secured(domain, keystore,
                              {"--as", "tracked-objects", "--synthetic", "--agents", "10", "--duration", "3", "--rate", "2", "--loop",
                               "--wait-subscribers", "1"}),
                      (dir / "replay.log").string(), true);
  EXPECT_EQ(echo.wait(60s).value_or(-1), 0) << "10 frames on rc/agents: " << util::read_text_file((dir / "input.log").string());
  EXPECT_NE(util::read_text_file(echo_out.string()).find("\"source_id\":\"autoware\""), std::string::npos)
      << util::read_text_file(echo_out.string()).substr(0, 400);
  dds::DdsParticipant graph(domain, ROADCAST_SECURE_DDS_PROFILE, {keystore.string(), "roadcast-graph"});
  using TrackedWriter =
      dds::Writer<::autoware_perception_msgs::msg::TrackedObjects, ::autoware_perception_msgs::msg::TrackedObjectsPubSubType>;
  EXPECT_THROW(TrackedWriter(graph, core::kAutowareTrackedObjectsTopic), std::runtime_error) << "roadcast-graph may not play the tracker";
  replay.stop(2s);
  EXPECT_EQ(input.stop(2s), 0) << "the input side ran on and stopped cleanly";
  fs::remove_all(dir);
}

// The program's output (stdout and stderr) and exit code, given `args`.
std::pair<int, std::string> run_graph_service(const fs::path& dir, const std::string& name, const std::vector<std::string>& args) {
  const fs::path log = dir / (name + ".log");
  ChildProcess p(ROADCAST_GRAPH_SERVICE, args, log.string(), true);
  const int code = p.wait(30s).value_or(-1);
  return {code, util::read_text_file(log.string())};
}

std::string replaced_byte(std::string text, const std::string& at, char c) {
  text[text.find(at) + 3] = c;
  return text;
}

TEST(Secured, AProgramWhoseCredentialsDoNotHoldStopsAtStartNamingTheFileAndWhy) {
  const int domain = 94;
  const fs::path dir = work_dir("credentials");
  const fs::path keystore = new_keystore(dir), other = dir / "other";
  security::create_keystore(other, {});
  security::KeystoreOptions expired;
  expired.validity_days = -1;
  const fs::path enclaves = keystore / "enclaves";
  // Four identities of the graph service's grant, each bad in its own way.
  for (const char* name : {"expired", "wrong-ca", "tampered", "keyless"}) {
    security::add_identity(keystore, {name, {core::kGraphTopic, core::kStatusTopic}, {core::kAgentsTopic}},
                           std::string(name) == "expired" ? expired : security::KeystoreOptions());
  }
  fs::copy_file(other / "enclaves" / "roadcast-graph" / "cert.pem", enclaves / "wrong-ca" / "cert.pem",
                fs::copy_options::overwrite_existing);
  fs::copy_file(other / "enclaves" / "roadcast-graph" / "key.pem", enclaves / "wrong-ca" / "key.pem", fs::copy_options::overwrite_existing);
  const fs::path tampered = enclaves / "tampered" / "permissions.p7s";
  util::write_text_file(tampered.string(), replaced_byte(util::read_text_file(tampered.string()), "rc/agents", 'A'));
  fs::remove(enclaves / "keyless" / "key.pem");
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"expired", {"expired/cert.pem", "certificate has expired"}},
      {"wrong-ca", {"wrong-ca/cert.pem", "not issued by the keystore's CA"}},
      {"tampered", {"tampered/permissions.p7s", "not signed by the keystore's CA, or changed since"}},
      {"keyless", {"keyless/key.pem: missing"}},
      {"nobody", {"enclaves/nobody: no such identity"}}};
  for (const auto& [identity, words] : cases) {
    const auto [code, out] = run_graph_service(dir, identity, secured(domain, keystore, {"--identity", identity}));
    EXPECT_EQ(code, 78) << identity << ": EX_CONFIG, which systemd does not restart into: " << out;
    for (const std::string& w : words) EXPECT_NE(out.find(w), std::string::npos) << identity << ": \"" << w << "\" not in:\n" << out;
    EXPECT_EQ(out.find("Cannot create participant"), std::string::npos) << identity << ": stopped before Fast DDS was asked:\n" << out;
  }
  {
    const auto [code, out] = run_graph_service(dir, "no-such-keystore", secured(domain, dir / "nowhere", {}));
    EXPECT_EQ(code, 78);
    EXPECT_NE(out.find("nowhere: no keystore here"), std::string::npos) << out;
  }
  {  // a keystore with a profile that does not turn security on, and the secure profile without one
    const auto [code, out] =
        run_graph_service(dir, "plain-profile", secured(domain, keystore, {"--dds-profile", ROADCAST_DEFAULT_DDS_PROFILE}));
    EXPECT_EQ(code, 78);
    EXPECT_NE(out.find("roadcast-loopback.xml: a keystore needs a secure DDS profile"), std::string::npos) << out;
  }
  {
    const auto [code, out] =
        run_graph_service(dir, "no-keystore", {"--domain", std::to_string(domain), "--dds-profile", ROADCAST_SECURE_DDS_PROFILE});
    EXPECT_EQ(code, 78);
    EXPECT_NE(out.find("a secure DDS profile, and no keystore given"), std::string::npos) << out;
  }
  fs::remove_all(dir);
}

// Security fails closed: ROADCAST_KEYSTORE set but empty ran the service in plain (measured: it
// joined the domain unsecured), and so did a misspelled variable; where security is required
// (--security-required, ROADCAST_SECURITY_REQUIRED=1) a missing credential stops the start.
TEST(Secured, AMissingCredentialIsFatalWhereSecurityIsAskedFor) {
  const fs::path dir = work_dir("required");
  const std::string domain = "70";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"ROADCAST_KEYSTORE="}, "ROADCAST_KEYSTORE is set but empty"},
      {{"-u", "ROADCAST_KEYSTORE", "ROADCAST_SECURITY_REQUIRED=1", "ROADCAST_KEYSTROE=/etc/roadcast/keystore"}, "security is required"},
      {{"-u", "ROADCAST_KEYSTORE", "-u", "ROADCAST_SECURITY_REQUIRED", "--security-required"}, "security is required"},
      {{"-u", "ROADCAST_KEYSTORE", "ROADCAST_SECURITY_REQUIRED=yes"}, "ROADCAST_SECURITY_REQUIRED=\"yes\": 1"},
  };
  int n = 0;
  for (const auto& [env, words] : cases) {
    std::vector<std::string> args;
    for (const std::string& e : env) {
      if (e != "--security-required") args.push_back(e);
    }
    args.push_back(ROADCAST_GRAPH_SERVICE);
    args.insert(args.end(), {"--domain", domain, "--log-level", "warn"});
    if (env.back() == "--security-required") args.push_back("--security-required");
    const fs::path log = dir / ("case" + std::to_string(n++) + ".log");
    ChildProcess p("/usr/bin/env", args, log.string(), true);
    const int code = p.wait(20s).value_or(-1);
    const std::string out = util::read_text_file(log.string());
    EXPECT_EQ(code, 78) << words << ": it ran (unsecured) instead: " << out;
    EXPECT_NE(out.find(words), std::string::npos) << out;
  }
  fs::remove_all(dir);
}

// A certificate that expires within 30 days is logged at start and counted on rc/status.
TEST(Secured, ACertificateNearItsExpiryIsLoggedAtStartAndCountedOnTheStatus) {
  const int domain = 76;
  const fs::path dir = work_dir("expiring");
  security::KeystoreOptions ten_days;
  ten_days.validity_days = 10;
  const fs::path keystore = dir / "keystore";
  security::create_keystore(keystore, ten_days);
  ChildProcess graph(ROADCAST_GRAPH_SERVICE, {"--domain", std::to_string(domain), "--keystore", keystore.string(), "--log-level", "info"},
                     (dir / "graph.log").string(), true);
  ChildProcess echo(ROADCAST_ECHO_TOOL, secured(domain, keystore, {"rc/status", "--json", "--count", "1", "--timeout", "30"}),
                    (dir / "status.jsonl").string());
  EXPECT_EQ(echo.wait(40s).value_or(-1), 0);
  graph.stop(2s);
  const std::string status = util::read_text_file((dir / "status.jsonl").string());
  const std::string log = util::read_text_file((dir / "graph.log").string());
  EXPECT_NE(status.find("\"certificate_expiring\":1"), std::string::npos) << status;
  EXPECT_NE(log.find("the certificate of identity roadcast-graph expires on"), std::string::npos) << log;
  fs::remove_all(dir);
}

// A service runs as its own user: a key only root can read stops it at start, by name.
TEST(Secured, AKeyTheServicesUserCannotReadStopsItAtStart) {
  if (::geteuid() != 0 || !fs::exists("/usr/bin/setpriv")) GTEST_SKIP() << "needs root and setpriv to run a service as another user";
  const fs::path dir = work_dir("unreadable");
  const fs::path keystore = new_keystore(dir);  // keys 0600, owned by root
  // The service and its profile copied beside the keystore: the build tree may lie where that user cannot go.
  const fs::path service = dir / "roadcast-graph", profile = dir / "secure.xml", qos = dir / "qos.xml", log = dir / "nobody.log";
  fs::copy_file(ROADCAST_GRAPH_SERVICE, service);
  fs::copy_file(ROADCAST_SECURE_DDS_PROFILE, profile);
  fs::copy_file(dds::default_qos_profile_path(), qos);
  for (const auto& f : {profile, qos}) fs::permissions(f, fs::perms::others_read, fs::perm_options::add);
  std::vector<std::string> args = {"--reuid=65534", "--regid=65534",  "--clear-groups", service.string(),
                                   "--dds-profile", profile.string(), "--qos-profile",  qos.string()};
  for (const std::string& a : secured(99, keystore, {})) args.push_back(a);
  ChildProcess p("/usr/bin/setpriv", args, log.string(), true);
  EXPECT_EQ(p.wait(30s).value_or(-1), 78);
  const std::string out = util::read_text_file(log.string());
  EXPECT_NE(out.find("roadcast-graph/key.pem: cannot be read by this user (uid 65534)"), std::string::npos) << out;
  fs::remove_all(dir);
}

// Fast DDS reads the permissions' validity in local time: a keystore made this minute must work
// at once 10 h west of UTC and 14 h east of it.
TEST(Secured, AFreshKeystoreWorksAtOnceWhereLocalTimeIsNotUtc) {
  const fs::path dir = work_dir("time-zones");
  const fs::path keystore = new_keystore(dir);
  int domain = 95;
  for (const char* tz : {"HST10", "<+14>-14"}) {
    ::setenv("TZ", tz, 1);  // the children's local time
    {
      SecuredGraphPipeline pipeline(domain++, keystore, dir);
      EXPECT_EQ(pipeline.echo_result(), 0) << "TZ=" << tz << ": " << util::read_text_file((dir / "graph.log").string());
    }
    ::unsetenv("TZ");
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace roadcast
