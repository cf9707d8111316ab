/* A consumer built with another vendor's DDS (Cyclone DDS, C API) from the IDL RoadCast installs for
 * other vendors (share/roadcast/idl/roadcast.idl, made by idl/vendor_idl.cmake): it subscribes to the agents, behavior
 * or trajectory forecast topic under either naming (rc/agents, rt/roadcast/agents, ...), prints one
 * line per sample and exits 0 after `count` samples, 1 on timeout.
 * Usage: cyclone_subscriber TOPIC DOMAIN COUNT TIMEOUT_S */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "roadcast.h"

static int ends_with(const char* s, const char* suffix) {
  const size_t n = strlen(s), m = strlen(suffix);
  return n >= m && strcmp(s + n - m, suffix) == 0;
}

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: %s TOPIC DOMAIN COUNT TIMEOUT_S (TOPIC: rc/ or rt/roadcast/ agents, behavior, trajectory_forecast)\n", argv[0]);
    return 2;
  }
  const char* topic_name = argv[1];
  const int agents_topic = ends_with(topic_name, "/agents");
  const int trajectory_topic = ends_with(topic_name, "/trajectory_forecast");
  if (!agents_topic && !trajectory_topic && !ends_with(topic_name, "/behavior")) {
    fprintf(stderr, "no such topic: %s\n", topic_name);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[2]);
  const int count = atoi(argv[3]);
  const dds_time_t deadline = dds_time() + DDS_SECS(atoi(argv[4]));

  dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cannot create a participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_topic_descriptor_t* desc = agents_topic       ? &roadcast_msgs_msg_dds__AgentFrame__desc
                                       : trajectory_topic ? &roadcast_msgs_msg_dds__TrajectoryForecast__desc
                                                          : &roadcast_msgs_msg_dds__BehaviorForecast__desc;
  dds_entity_t topic = dds_create_topic(participant, desc, topic_name, NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 32);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (topic < 0 || reader < 0) {
    fprintf(stderr, "cannot create the reader\n");
    return 1;
  }

  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  int seen = 0;
  while (seen < count && dds_time() < deadline) {
    const int n = dds_take(reader, samples, info, 1, 1);
    if (n <= 0) {
      dds_sleepfor(DDS_MSECS(10));
      continue;
    }
    if (!info[0].valid_data) continue;
    if (agents_topic) {
      const roadcast_msgs_msg_dds__AgentFrame_* f = samples[0];
      printf("%s source %s seq %llu agents %u\n", topic_name, f->source_id, (unsigned long long)f->sequence_number,
             (unsigned)f->agents._length);
    } else if (trajectory_topic) {
      const roadcast_msgs_msg_dds__TrajectoryForecast_* t = samples[0];
      const unsigned modes = t->agents._length > 0 ? (unsigned)t->agents._buffer[0].modes._length : 0;
      const unsigned steps = modes > 0 ? (unsigned)t->agents._buffer[0].modes._buffer[0].mean_x_m._length : 0;
      printf("%s source %s seq %llu method %s agents %u modes %u steps %u\n", topic_name, t->source_id,
             (unsigned long long)t->sequence_number, t->method, (unsigned)t->agents._length, modes, steps);
    } else {
      const roadcast_msgs_msg_dds__BehaviorForecast_* b = samples[0];
      printf("%s source %s seq %llu method %s agents %u\n", topic_name, b->source_id, (unsigned long long)b->sequence_number,
             b->method, (unsigned)b->agents._length);
    }
    fflush(stdout);
    ++seen;
  }
  dds_return_loan(reader, samples, 1);
  dds_delete(participant);
  return seen >= count ? 0 : 1;
}
