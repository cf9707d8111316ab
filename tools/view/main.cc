// roadcast-view: RoadCast seen live. Serves on 127.0.0.1:8765 by default (another address only
// with --address) (a) the Foxglove WebSocket protocol, foxglove.websocket.v1, with two JSON
// channels: /roadcast/scene, one foxglove.SceneUpdate per frame shown (agents as boxes coloured by
// behavior, DGG edges, each mode's mean path, the most likely mode's 2σ ellipses), and
// /roadcast/status, every stage's rc/status; and (b) on the same port, over HTTP, a page of its
// own that draws the same stream as a bird's-eye view with every stage's health and a pause/step
// control. Frames are assembled from rc/agents, rc/graph, rc/trajectory_forecast and rc/behavior
// (view::SceneAssembly) and shown once, in the order their agents came. With --map, a third channel,
// /roadcast/map, holds the lanelet2 map as one SceneUpdate, latched: each client gets it as it
// subscribes, and the page draws it under the agents.
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include <spdlog/spdlog.h>

#include "core/stamp.h"
#include "core/wall_clock.h"
#include "dds/participant.h"
#include "dds/program_options.h"
#include "dds/status_publisher.h"
#include "map/lanelet_map.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/program_setup.h"
#include "runtime/stop_signal.h"
#include "source_limits.pb.h"
#include "steps/sample_json.h"
#include "steps/view_step.h"
#include "view/map_scene.h"
#include "view/wire_json.h"
#include "view_files.h"
#include "websocket/foxglove_server.h"

namespace roadcast {
namespace {

namespace rc = ::roadcast_msgs::msg;

constexpr std::uint32_t kSceneChannel = 1;
constexpr std::uint32_t kStatusChannel = 2;
constexpr std::uint32_t kMapChannel = 3;

struct ViewOptions {
  websocket::ServerOptions server;
  double max_buffered_mb = 16;
  view::AssemblyLimits limits;
  double max_wait_s = 0.5;
  std::size_t max_sources = 64;
  std::size_t max_source_id_length = config::SourceLimits().max_source_id_length();  // the services' default
  std::string map_path;                                                              // the lanelet2 .osm file; empty: no map
  std::string projector_info_path;  // Autoware's map_projector_info.yaml; empty: UTM at 0, 0 (INTERACTION's)
};

std::vector<websocket::Channel> channels(bool with_map) {
  const std::string scene_schema = view_files::text("schemas/scene_update.schema.json");
  std::vector<websocket::Channel> c = {{kSceneChannel, "/roadcast/scene", "json", "foxglove.SceneUpdate", scene_schema, "jsonschema"},
                                       {kStatusChannel, "/roadcast/status", "json", "roadcast_msgs/msg/ServiceStatus",
                                        view_files::text("schemas/service_status.schema.json"), "jsonschema"}};
  if (with_map) c.push_back({kMapChannel, "/roadcast/map", "json", "foxglove.SceneUpdate", scene_schema, "jsonschema"});
  return c;
}

// The map as Autoware's map loader reads it: the .osm file and the projector its
// map_projector_info.yaml names. Loaded and checked whole: a map that does not parse or does not
// fit its projector stops the view with the file, element and reason.
std::optional<map::LaneletMap> load_map(const ViewOptions& o) {
  if (o.map_path.empty()) return std::nullopt;
  config::MapConfig c;
  c.set_path(o.map_path);
  c.set_projector_info(o.projector_info_path);
  map::LaneletMap m = map::load_lanelet_map(c, ".");
  spdlog::info("map {}: {} lanelets ({} roads)", o.map_path, m.lanelets.size(), m.road_lanelets());
  return m;
}

std::vector<websocket::HttpFile> page_files() {
  return {{"/", "text/html; charset=utf-8", view_files::text("page/index.html")},
          {"/view.js", "text/javascript; charset=utf-8", view_files::text("page/view.js")},
          {"/view.css", "text/css; charset=utf-8", view_files::text("page/view.css")}};
}

bool is_loopback(const std::string& address) { return address.rfind("127.", 0) == 0 || address == "::1"; }

// The frames as they are assembled (steps::ViewStep), each sent as a SceneUpdate; statuses as they come.
class Viewer {
 public:
  Viewer(const ViewOptions& o, websocket::FoxgloveServer& server)
      : step_(o.limits, o.max_source_id_length, core::steady_now_ns, [&server] { return server.subscribed(kSceneChannel); }),
        server_(server) {}

  template <typename Sample>
  void process(const Sample& s) {
    std::lock_guard lock(mutex_);
    send(step_.process(s));
  }
  void status(const rc::ServiceStatus& s) {
    if (server_.subscribed(kStatusChannel)) server_.publish(kStatusChannel, core::wall_clock_ns(), view::wire_json(steps::to_json(s)));
  }
  void expire() {
    std::lock_guard lock(mutex_);
    send(step_.expire());
  }
  steps::ViewStep::Counts counts() {
    std::lock_guard lock(mutex_);
    return step_.counts();
  }

 private:
  void send(std::vector<std::string> scenes) {
    for (std::string& s : scenes) server_.publish(kSceneChannel, core::wall_clock_ns(), std::move(s));
  }

  std::mutex mutex_;
  steps::ViewStep step_;
  websocket::FoxgloveServer& server_;
};

template <typename T, typename PubSubType>
class ViewedTopic {
 public:
  std::uint64_t callback_failures() const { return reader_.callback_failures(); }
  template <typename Handler>
  ViewedTopic(dds::DdsParticipant& participant, const char* topic, Handler handler) : reader_(participant, topic) {
    reader_.on_data([this, handler] {
      std::int64_t source_ns = 0;
      while (reader_.take(sample_, source_ns)) handler(sample_);
    });
  }

 private:
  T sample_;
  dds::Reader<T, PubSubType> reader_;  // last: its callback uses the member above
};

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-view: RoadCast live, for Foxglove and for a browser. Serves the Foxglove WebSocket protocol "
      "(foxglove.websocket.v1: /roadcast/scene as foxglove.SceneUpdate, /roadcast/status) and, on the same port, "
      "a page of its own (http://ADDRESS:PORT/) drawing the same stream with every stage's health."};
  dds::CommonOptions common;
  ViewOptions o;
  dds::add_common_options(app, common, "roadcast-view");
  app.add_option("--address", o.server.address, "The address to serve on; anything but loopback is reachable from other hosts")
      ->capture_default_str();
  app.add_option("--port", o.server.port, "The TCP port (0: any free one, logged)")->capture_default_str();
  app.add_option("--max-clients", o.server.max_clients, "Connections served at once; more are refused")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}))
      ->capture_default_str();
  app.add_option("--max-buffered-mb", o.max_buffered_mb,
                 "A client with more than this many MB not yet sent to it is skipped, message by message, until it catches up")
      ->check(CLI::Range(0.1, 1024.0))
      ->capture_default_str();
  app.add_option("--max-sources", o.max_sources, "Sources shown at once; a further one replaces the least recently heard")
      ->check(CLI::Range(std::size_t{1}, std::size_t{4096}))
      ->capture_default_str();
  app.add_option("--max-source-id-length", o.max_source_id_length,
                 "Samples whose source id is longer are refused, as the services' sources.max_source_id_length does")
      ->check(CLI::Range(std::size_t{1}, std::size_t{4096}))
      ->capture_default_str();
  app.add_option("--max-wait", o.max_wait_s, "Seconds a frame waits for its graph, forecasts and labels before it is shown without them")
      ->check(CLI::Range(0.01, 10.0))
      ->capture_default_str();
  app.add_option("--allow-origin", o.server.origins.allowed_origins,
                 "Web pages whose scripts may connect, as origins (scheme://host[:port]; * for any), in place of the default; the view's "
                 "own page is "
                 "always allowed, programs that send no Origin too")
      ->capture_default_str();
  app.add_option("--allow-host", o.server.origins.allowed_hosts,
                 "Host names the view answers to besides IP addresses and localhost (a name it is reached by; others are "
                 "refused, against DNS rebinding)");
  app.add_option("--map", o.map_path, "A lanelet2 map (.osm) to draw under the agents, sent on /roadcast/map")->check(CLI::ExistingFile);
  app.add_option("--projector-info", o.projector_info_path,
                 "The map's projector as Autoware's map_projector_info.yaml names it (MGRS, LocalCartesianUTM, TransverseMercator, "
                 "Local); without it UTM about latitude and longitude 0 (INTERACTION's maps)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  dds::setup_logging("roadcast-view", common);
  runtime::install_stop_signal_handlers();

  return runtime::exit_code_of([&] {
    o.server.max_buffered_bytes = static_cast<std::size_t>(o.max_buffered_mb * 1e6);
    o.limits.max_sources = o.max_sources;
    o.limits.max_wait_ns = core::seconds_to_ns(o.max_wait_s);
    if (!is_loopback(o.server.address)) spdlog::warn("serving on {}: reachable from other hosts, without authentication", o.server.address);
    // The map and listening first: a bad map or a port in use fails the start before anything
    // joins the domain.
    const std::optional<map::LaneletMap> lanelets = load_map(o);
    websocket::FoxgloveServer server(o.server, channels(lanelets.has_value()), page_files());
    if (lanelets) server.latch(kMapChannel, core::wall_clock_ns(), view::map_scene_update(*lanelets));
    Viewer viewer(o, server);

    dds::DdsParticipant participant = common.participant();
    ViewedTopic<rc::AgentFrame, rc::AgentFramePubSubType> agents(participant, core::kAgentsTopic,
                                                                 [&](const auto& s) { viewer.process(s); });
    ViewedTopic<rc::TrafficGraph, rc::TrafficGraphPubSubType> graph(participant, core::kGraphTopic,
                                                                    [&](const auto& s) { viewer.process(s); });
    ViewedTopic<rc::TrajectoryForecast, rc::TrajectoryForecastPubSubType> forecasts(participant, core::kTrajectoryForecastTopic,
                                                                                    [&](const auto& s) { viewer.process(s); });
    ViewedTopic<rc::BehaviorForecast, rc::BehaviorForecastPubSubType> behavior(participant, core::kBehaviorTopic,
                                                                               [&](const auto& s) { viewer.process(s); });
    ViewedTopic<rc::ServiceStatus, rc::ServiceStatusPubSubType> status(participant, core::kStatusTopic,
                                                                       [&](const auto& s) { viewer.status(s); });
    spdlog::info("roadcast-view on domain {} ({}): http://{}:{}/ and ws://{}:{} (foxglove.websocket.v1)", common.domain,
                 common.profile_path(), o.server.address, server.port(), o.server.address, server.port());

    auto last_progress = std::chrono::steady_clock::now();
    while (!runtime::stop_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      viewer.expire();
      if (const auto now = std::chrono::steady_clock::now(); now - last_progress >= std::chrono::seconds(10)) {
        last_progress = now;
        const auto c = viewer.counts();
        const auto s = server.stats();
        spdlog::info("{} frames shown, {} clients, {} messages sent, {} skipped (slow clients), {} samples refused, {} parts dropped",
                     c.frames_shown, s.clients, s.messages_sent, s.messages_skipped, c.samples_refused, c.assembly.parts_dropped);
      }
    }
    const auto c = viewer.counts();
    const auto s = server.stats();
    const std::uint64_t failures = agents.callback_failures() + graph.callback_failures() + forecasts.callback_failures() +
                                   behavior.callback_failures() + status.callback_failures();
    spdlog::info(
        "roadcast-view stopped: {} frames shown, {} samples refused, {} samples failed (internal_error), {} connections, {} refused "
        "(max clients), {} forbidden (host or origin), {} closed (not reading), {} messages sent, {} skipped, {} client messages refused",
        c.frames_shown, c.samples_refused, failures, s.connections, s.connections_refused, s.connections_forbidden, s.clients_closed,
        s.messages_sent, s.messages_skipped, s.client_messages_refused);
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }
