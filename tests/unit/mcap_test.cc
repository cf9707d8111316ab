// lib/mcap: the writer's files read back by the reader (both compressions, across chunks), files
// cut short or corrupted refused with the byte and the reason, the ros2msg schemas of the message
// package, rosbag2's QoS YAML, the recording's channels, sequences and chunks closed by age, an
// existing file kept, and a full disk (a small tmpfs) cutting the file back to its whole chunks.
// Foxglove's own reader checks the same files in tests/interop/mcap_record_test.sh.
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "mcap/mcap_reader.h"
#include "mcap/mcap_writer.h"
#include "mcap/offered_qos.h"
#include "mcap/ros2msg_schema.h"
#include "mcap/topic_recording.h"
#include "schema_texts.h"

namespace roadcast::mcap {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("roadcast-mcap-test-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::vector<std::uint8_t> payload(std::size_t n, std::uint8_t seed) {
  std::vector<std::uint8_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(seed + i * 7);
  return p;
}

// A tmpfs of `size_kib` mounted on a folder of its own for the test's life (root only).
class SmallDisk {
 public:
  explicit SmallDisk(int size_kib) : dir_(temp_path("disk")) {
    std::filesystem::create_directories(dir_);
    const std::string options = "size=" + std::to_string(size_kib) + "k";
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
      error_ = std::strerror(errno);
    }
  }
  ~SmallDisk() {
    if (error_.empty()) ::umount(dir_.c_str());
    std::filesystem::remove_all(dir_);
  }
  const std::string& error() const { return error_; }
  std::string file(const std::string& name) const { return dir_ + "/" + name; }

 private:
  std::string dir_;
  std::string error_;
};

struct Written {
  std::uint16_t channel;
  std::uint64_t log_time_ns;
  std::vector<std::uint8_t> data;
};

// 40 messages on three channels of two schemas, in chunks of at most 2 KiB.
std::vector<Written> write_sample_file(const std::string& path, Compression compression) {
  McapWriter w(path, {"ros2", "mcap_test", 2048, compression});
  const std::uint16_t a = w.add_schema({"pkg/msg/A", "ros2msg", "int32 x\n"});
  const std::uint16_t b = w.add_schema({"pkg/msg/B", "ros2msg", "string s\n"});
  EXPECT_EQ(w.add_schema({"pkg/msg/A", "ros2msg", "int32 x\n"}), a);  // the same schema once
  std::vector<std::uint16_t> channels = {w.add_channel({"/one", "cdr", a, {{"offered_qos_profiles", "[]"}}}),
                                         w.add_channel({"/two", "cdr", b, {}}), w.add_channel({"/three", "cdr", a, {}})};
  std::vector<Written> written;
  for (int i = 0; i < 40; ++i) {
    Written m{channels[static_cast<std::size_t>(i % 3)], 1000u + static_cast<std::uint64_t>(i),
              payload(100 + static_cast<std::size_t>(i) * 10, static_cast<std::uint8_t>(i))};
    w.write_message(m.channel, static_cast<std::uint32_t>(i), m.log_time_ns, m.log_time_ns - 1, m.data.data(), m.data.size());
    written.push_back(m);
  }
  w.close();
  EXPECT_GT(w.statistics().chunk_count, 3u);
  EXPECT_EQ(w.statistics().message_count, 40u);
  return written;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes, std::size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}

class McapFiles : public ::testing::TestWithParam<Compression> {};

TEST_P(McapFiles, WhatIsWrittenReadsBackInOrderAcrossChunks) {
  if (!compression_available(GetParam())) GTEST_SKIP() << "built without libzstd";
  const std::string path = temp_path("roundtrip.mcap");
  const std::vector<Written> written = write_sample_file(path, GetParam());
  McapReader r(path);
  EXPECT_EQ(r.profile(), "ros2");
  EXPECT_EQ(r.library(), "mcap_test");
  McapMessage m;
  std::size_t i = 0;
  while (r.next(m)) {
    ASSERT_LT(i, written.size());
    EXPECT_EQ(m.channel_id, written[i].channel);
    EXPECT_EQ(m.sequence, i);
    EXPECT_EQ(m.log_time_ns, written[i].log_time_ns);
    EXPECT_EQ(m.publish_time_ns, written[i].log_time_ns - 1);
    EXPECT_EQ(m.data, written[i].data);
    ++i;
  }
  EXPECT_EQ(i, written.size());
  ASSERT_EQ(r.channels().size(), 3u);
  EXPECT_EQ(r.channels().at(1).topic, "/one");
  EXPECT_EQ(r.channels().at(1).metadata.at("offered_qos_profiles"), "[]");
  EXPECT_EQ(r.schemas().at(r.channels().at(2).schema_id).name, "pkg/msg/B");
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapFiles, ::testing::Values(Compression::kNone, Compression::kZstd));

TEST(McapReader, RefusesAFileCutShortAtAnyByteWithWhere) {
  const std::string path = temp_path("whole.mcap"), cut = temp_path("cut.mcap");
  write_sample_file(path, Compression::kNone);
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  for (std::size_t size = 0; size < bytes.size(); size += 37) {
    write_bytes(cut, bytes, size);
    try {
      McapReader r(cut);
      ADD_FAILURE() << "a file cut to " << size << " of " << bytes.size() << " bytes was opened";
    } catch (const McapError& e) {
      EXPECT_NE(std::string(e.what()).find(cut + ": at byte "), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(path);
  std::filesystem::remove(cut);
}

TEST(McapReader, RefusesAChunkOrASummaryWhoseBytesChanged) {
  const std::string path = temp_path("whole.mcap"), bad = temp_path("bad.mcap");
  write_sample_file(path, Compression::kNone);
  std::vector<std::uint8_t> bytes = file_bytes(path);
  // A byte inside the first chunk's records (after magic, header and the chunk's own fields).
  std::vector<std::uint8_t> chunk_changed = bytes;
  chunk_changed[200] ^= 0x40;
  write_bytes(bad, chunk_changed, chunk_changed.size());
  McapReader r(bad);
  McapMessage m;
  EXPECT_THROW(
      {
        try {
          while (r.next(m)) {
          }
        } catch (const McapError& e) {
          EXPECT_NE(std::string(e.what()).find("CRC is wrong"), std::string::npos) << e.what();
          throw;
        }
      },
      McapError);
  // A byte of the summary (just before the footer record and the closing magic).
  std::vector<std::uint8_t> summary_changed = bytes;
  summary_changed[bytes.size() - 8 - 29 - 3] ^= 0x01;
  write_bytes(bad, summary_changed, summary_changed.size());
  EXPECT_THROW(McapReader{bad}, McapError);
  std::filesystem::remove(path);
  std::filesystem::remove(bad);
}

TEST(McapWriter, AClosedChunkIsOnDiskBeforeTheFileIsFinished) {
  const std::string path = temp_path("open.mcap");
  McapWriter w(path, {"", "mcap_test", 1 << 20, Compression::kNone});
  const std::uint16_t c = w.add_channel({"/t", "cdr", w.add_schema({"pkg/msg/A", "ros2msg", "int32 x\n"}), {}});
  const auto data = payload(64, 1);
  w.write_message(c, 1, 10, 10, data.data(), data.size());
  EXPECT_TRUE(w.chunk_open());
  w.close_chunk();
  EXPECT_FALSE(w.chunk_open());
  EXPECT_EQ(std::filesystem::file_size(path), w.statistics().file_bytes);  // flushed: a kill now loses nothing written
  EXPECT_EQ(w.statistics().chunk_count, 1u);
  w.close();
  std::filesystem::remove(path);
}

TEST(McapWriter, AnExistingFileIsKeptUnlessReplacingIsAsked) {
  const std::string path = temp_path("existing.mcap");
  std::ofstream(path) << "kept";
  try {
    McapWriter w(path, {"", "mcap_test", 1 << 20, Compression::kNone});
    ADD_FAILURE() << "an existing file was opened for writing";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create " + path + ": File exists"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::file_size(path), 4u);
  { McapWriter w(path, {"", "mcap_test", 1 << 20, Compression::kNone, true}); }
  EXPECT_NO_THROW(McapReader{path});
  std::filesystem::remove(path);
}

TEST(McapWriter, AFullDiskCutsTheFileBackToItsWholeChunksAndFinishesItOverThem) {
  const SmallDisk disk(256);
  if (!disk.error().empty()) GTEST_SKIP() << "cannot mount a tmpfs here (it needs root): " << disk.error();
  const std::string path = disk.file("full.mcap");
  McapWriter w(path, {"", "mcap_test", 32 << 10, Compression::kNone});
  const std::uint16_t c = w.add_channel({"/t", "cdr", w.add_schema({"pkg/msg/A", "ros2msg", "uint8[] x\n"}), {}});
  const auto data = payload(1000, 5);
  std::uint32_t sent = 0;
  try {
    while (sent < 1000) {
      w.write_message(c, sent + 1, 100 + sent, 100 + sent, data.data(), data.size());
      ++sent;
    }
    ADD_FAILURE() << "1 MB went onto a 256 KiB disk";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(w.failure());
  const WriterStatistics on_disk = w.statistics();
  EXPECT_GE(on_disk.chunk_count, 5u);
  EXPECT_LE(on_disk.message_count + 30, sent);                      // the ~31 of the chunk cut off are not counted
  EXPECT_EQ(std::filesystem::file_size(path), on_disk.file_bytes);  // the chunk that failed is cut off
  EXPECT_THROW(w.write_message(c, sent + 2, 1, 1, data.data(), data.size()), std::runtime_error);
  w.close();
  EXPECT_TRUE(w.finished());
  // The finished file: every message of the whole chunks, in order, and nothing of the one cut.
  McapReader r(path);
  McapMessage m;
  std::uint32_t read = 0;
  while (r.next(m)) {
    ++read;
    EXPECT_EQ(m.sequence, read);
    EXPECT_EQ(m.data.size(), data.size());
  }
  EXPECT_EQ(read, on_disk.message_count);
}

TEST(TopicRecording, AFullDiskEndsTheRecordingWithoutThrowingAtTheReceiver) {
  const SmallDisk disk(128);
  if (!disk.error().empty()) GTEST_SKIP() << "cannot mount a tmpfs here (it needs root): " << disk.error();
  TopicRecording rec(disk.file("rec.mcap"), {"", "mcap_test", 16 << 10, Compression::kNone}, std::chrono::hours(1));
  const Schema schema{"pkg/msg/A", "ros2msg", "uint8[] x\n"};
  const auto data = payload(1000, 9);
  int tried = 0;
  while (!rec.failure() && tried < 1000) {
    EXPECT_NO_THROW(rec.record("/a", schema, 1, 1, data.data(), data.size()));
    ++tried;
  }
  ASSERT_TRUE(rec.failure());
  EXPECT_LT(tried, 1000);
  const std::uint64_t held = rec.statistics().message_count;
  rec.record("/a", schema, 2, 2, data.data(), data.size());  // after the failure: not recorded
  EXPECT_EQ(rec.statistics().message_count, held);
  EXPECT_TRUE(rec.close());
  McapReader r(disk.file("rec.mcap"));
  McapMessage m;
  std::uint64_t read = 0;
  while (r.next(m)) ++read;
  EXPECT_EQ(read, held);
}

TEST(Ros2msgSchema, TheTypeFirstThenEveryTypeItUsesOnceEachAfterItsDelimiter) {
  const MsgDefinitions defs = {
      {"p/msg/Top", "Mid[] mids\nLeaf leaf  # a comment naming Other\nuint8 K=1\nstring<=8 name\n"},
      {"p/msg/Mid", "Leaf[<=4] leaves\nq/Far far\n"},
      {"p/msg/Leaf", "float64 x\n"},
      {"q/msg/Far", "int8[3] v\n"},
  };
  EXPECT_EQ(used_message_types(defs.at("p/msg/Top"), "p"), (std::vector<std::string>{"p/msg/Mid", "p/msg/Leaf"}));
  const std::string delimiter = std::string(80, '=') + "\nMSG: ";
  EXPECT_EQ(ros2msg_schema("p/msg/Top", defs), defs.at("p/msg/Top") + delimiter + "p/Mid\n" + defs.at("p/msg/Mid") + delimiter +
                                                   "p/Leaf\n" + defs.at("p/msg/Leaf") + delimiter + "q/Far\n" + defs.at("q/msg/Far"));
  EXPECT_THROW(ros2msg_schema("p/msg/None", defs), std::invalid_argument);
  MsgDefinitions missing = defs;
  missing.erase("q/msg/Far");
  try {
    ros2msg_schema("p/msg/Top", missing);
    ADD_FAILURE() << "a missing dependency was not noticed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q/msg/Far (used by p/msg/Mid)"), std::string::npos) << e.what();
  }
}

TEST(Ros2msgSchema, EveryTopicTypeOfTheMessagePackageResolves) {
  const auto& defs = schemas::ros2_message_definitions();
  EXPECT_EQ(defs.size(), 14u + 24u);  // roadcast_msgs, and ros2/interfaces for PredictedObjects and TrackedObjects
  const std::string forecast = ros2msg_schema("roadcast_msgs/msg/TrajectoryForecast", defs);
  EXPECT_NE(forecast.find("MSG: roadcast_msgs/AgentTrajectory\n"), std::string::npos);
  EXPECT_NE(forecast.find("MSG: roadcast_msgs/TrajectoryMode\n"), std::string::npos);
  // Across packages: every type PredictedObjects uses, from four packages, once each.
  const std::string objects = ros2msg_schema("autoware_perception_msgs/msg/PredictedObjects", defs);
  for (const char* used : {"std_msgs/Header", "builtin_interfaces/Time", "builtin_interfaces/Duration", "unique_identifier_msgs/UUID",
                           "geometry_msgs/PoseWithCovariance", "geometry_msgs/Point32", "autoware_perception_msgs/PredictedPath",
                           "autoware_perception_msgs/Shape"}) {
    const std::string line = std::string("\nMSG: ") + used + "\n";
    const auto at = objects.find(line);
    EXPECT_NE(at, std::string::npos) << used;
    EXPECT_EQ(objects.find(line, at + 1), std::string::npos) << used << " twice";
  }
  EXPECT_NE(schemas::autoware_perception_idl().find("module autoware_perception_msgs"), std::string::npos);
  for (const char* type : {"AgentFrame", "TrafficGraph", "SpectrumForecast", "BehaviorForecast", "ServiceStatus", "LoadProbe"}) {
    EXPECT_NO_THROW(ros2msg_schema(std::string("roadcast_msgs/msg/") + type, defs)) << type;
  }
  EXPECT_NE(schemas::roadcast_idl().find("module roadcast_msgs"), std::string::npos);
}

TEST(OfferedQos, Rosbag2sYamlWithInfiniteAndFiniteDurations) {
  OfferedQos q;
  q.transient_local = true;
  q.liveliness_lease_s = 0.5;
  q.deadline_s = 2.25;
  const std::string yaml = offered_qos_profiles_yaml({q});
  EXPECT_NE(yaml.find("- history: 3\n  depth: 0\n  reliability: 1\n  durability: 1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  deadline:\n    sec: 2\n    nsec: 250000000\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  liveliness: 1\n  liveliness_lease_duration:\n    sec: 0\n    nsec: 500000000\n"), std::string::npos) << yaml;
  OfferedQos best_effort;
  best_effort.reliable = false;
  EXPECT_NE(offered_qos_profiles_yaml({q, best_effort}).find("reliability: 2\n  durability: 2\n"), std::string::npos);
  EXPECT_EQ(offered_qos_profiles_yaml({}), "[]");
}

TEST(TopicRecording, AChannelPerTopicWithItsWritersQosNumberedAndChunksClosedByAge) {
  const std::string path = temp_path("recording.mcap");
  const auto age = std::chrono::milliseconds(200);
  {
    TopicRecording rec(path, {"ros2", "mcap_test", 1 << 20, Compression::kNone}, age);
    OfferedQos q;
    q.liveliness_lease_s = 0.5;
    rec.offer("/a", "writer-1", q);
    rec.offer("/a", "writer-2", q);
    rec.forget_writer("/a", "writer-2");
    // Writers without end on /b: the first kMaxWritersPerTopic are kept, no more.
    for (int i = 0; i < 1000; ++i) rec.offer("/b", "flood-" + std::to_string(i), OfferedQos{});
    const Schema schema{"pkg/msg/A", "ros2msg", "int32 x\n"};
    const auto data = payload(16, 3);
    for (int i = 0; i < 3; ++i) rec.record("/a", schema, 100u + static_cast<std::uint64_t>(i), 90, data.data(), data.size());
    rec.record("/b", schema, 200, 190, data.data(), data.size());
    rec.close_chunk_if_old(std::chrono::steady_clock::now());  // younger than the age: stays open
    EXPECT_EQ(rec.statistics().chunk_count, 0u);
    rec.close_chunk_if_old(std::chrono::steady_clock::now() + age);
    EXPECT_EQ(rec.statistics().chunk_count, 1u);
    rec.close();
    rec.record("/a", schema, 300, 300, data.data(), data.size());  // after close: not recorded
    EXPECT_EQ(rec.statistics().message_count, 4u);
  }
  McapReader r(path);
  McapMessage m;
  std::vector<std::pair<std::uint16_t, std::uint32_t>> seen;
  while (r.next(m)) seen.emplace_back(m.channel_id, m.sequence);
  EXPECT_EQ(seen, (std::vector<std::pair<std::uint16_t, std::uint32_t>>{{1, 1}, {1, 2}, {1, 3}, {2, 1}}));
  ASSERT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.channels().at(1).topic, "/a");
  EXPECT_EQ(r.channels().at(1).schema_id, r.channels().at(2).schema_id);
  const std::string& qos = r.channels().at(1).metadata.at("offered_qos_profiles");
  EXPECT_EQ(qos, offered_qos_profiles_yaml({OfferedQos{true, false, false, std::numeric_limits<double>::infinity(),
                                                       std::numeric_limits<double>::infinity(), 0.5}}));
  const std::string& flood = r.channels().at(2).metadata.at("offered_qos_profiles");
  std::size_t listed = 0;
  for (auto at = flood.find("- history"); at != std::string::npos; at = flood.find("- history", at + 1)) ++listed;
  EXPECT_EQ(listed, TopicRecording::kMaxWritersPerTopic);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace roadcast::mcap
