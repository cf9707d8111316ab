<?xml version="1.0" encoding="UTF-8" ?>
<!-- RoadCast's endpoint QoS: every RoadCast program loads this file beside its transport profile
     (its qos-profile option, else $ROADCAST_QOS_PROFILE, else this one from the data folder) and stops
     if it cannot be loaded. Edit a copy to tune a deployment without a rebuild.

     Which profile an endpoint takes: the data_writer (data_reader) profile named after its topic
     (rc/graph, ... : the native name, under either topic naming) when the file has one, else its
     kind's: roadcast_status_writer/_reader for rc/status, roadcast_data_writer/_reader for every
     other topic. A kind profile the file leaves out is RoadCast's built-in one, which equals this
     file's (QosProfiles.TheShippedFileIsTheBuiltInQos).

     A profile is whole: what it leaves out is Fast DDS's default, not the kind profile's (a reader's
     reliability is then best effort, and a writer's history keeps 1). Copy a kind profile to start
     a topic's. Writers keep historyMemoryPolicy PREALLOCATED_WITH_REALLOC (Fast DDS's default):
     samples are of unbounded size; readers are PREALLOCATED at their sample limit (below).

     A reader matches a writer only if the writer offers at least what the reader requests: a
     deadline at most as long, a liveliness lease at most as long, reliable for a reliable reader,
     transient local for a transient local one. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Data topics (rc/agents, rc/graph, rc/spectrum_forecast, rc/trajectory_forecast,
         rc/behavior, rc/loadtest/probe, Autoware's predicted objects): reliable, volatile, keep last
         32 (a reader slower than its input loses the oldest frames, counted as dropped, and never
         blocks the writer). Each writer offers AUTOMATIC liveliness with a 0.5 s lease, asserted
         three times a lease (a consumer learns within the lease that a stage died, however it
         died), and a 1 s deadline: at most that between two samples of the topic from any source (a
         source slower than 1 Hz needs a longer one). -->
    <data_writer profile_name="roadcast_data_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>32</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
          <announcement_period>
            <sec>0</sec>
            <nanosec>166666666</nanosec>
          </announcement_period>
        </liveliness>
        <deadline>
          <period>
            <sec>1</sec>
            <nanosec>0</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- Readers request no deadline and no liveliness (they match every writer); a reader that
         requests a lease hears within it that a matched writer died (roadcast-echo's liveliness option).

         Each reader drops a sample larger than its profile's roadcast.max_sample_mb (10^6 bytes)
         before assembling it: Fast DDS refuses it at its first fragment, as its PREALLOCATED history
         has payloads of that size only, and RoadCast counts it (oversized_sample on rc/status). A
         data reader allows 64 MB: the largest sample of the defaults is a trajectory forecast or
         Autoware's objects of 5,000 agents (about 26 and 55 MB); status readers allow 1 MB (a
         status is about 2 KB). A payload is reserved at that size as a sample comes (allocated_samples
         1), resident only as far as samples fill it. Without the property a PREALLOCATED history
         would take fastddsgen's size (each sequence of 100 elements) and drop legal samples, so
         RoadCast refuses that profile, and the property under any other memory policy. -->
    <data_reader profile_name="roadcast_data_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>32</depth>
        </historyQos>
        <resourceLimitsQos>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
      <propertiesPolicy>
        <properties>
          <property>
            <name>roadcast.max_sample_mb</name>
            <value>64</value>
          </property>
        </properties>
      </propertiesPolicy>
    </data_reader>

    <!-- The services' inputs take tighter limits: rc/agents 8 MB (a frame of 5,000 agents, the
         default ValidationConfig.max_agents, is 0.4 MB: 80 bytes an agent), rc/graph 16 MB (a graph
         of 5,000 agents with k 64 and max_edges 20,000 is about 3 MB). A deployment that raises
         max_agents raises these with it. -->
    <data_reader profile_name="rc/agents">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>32</depth>
        </historyQos>
        <resourceLimitsQos>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
      <propertiesPolicy>
        <properties>
          <property>
            <name>roadcast.max_sample_mb</name>
            <value>8</value>
          </property>
        </properties>
      </propertiesPolicy>
    </data_reader>

    <data_reader profile_name="rc/graph">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>32</depth>
        </historyQos>
        <resourceLimitsQos>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
      <propertiesPolicy>
        <properties>
          <property>
            <name>roadcast.max_sample_mb</name>
            <value>16</value>
          </property>
        </properties>
      </propertiesPolicy>
    </data_reader>

    <!-- Autoware's tracker's output (roadcast-autoware-input's and roadcast-autoware's
         tracker.topic; this is the default), under the QoS Autoware's tracker publishes it with:
         reliable, volatile, keep last 1 (the services take each sample as it arrives, so depth 1
         loses nothing a deeper history would keep). 8 MB: a message of 5,000 objects is about 5 MB
         (three 6 x 6 covariances an object). -->
    <data_reader profile_name="rt/perception/object_recognition/tracking/objects">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
        <resourceLimitsQos>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
      <propertiesPolicy>
        <properties>
          <property>
            <name>roadcast.max_sample_mb</name>
            <value>8</value>
          </property>
        </properties>
      </propertiesPolicy>
    </data_reader>

    <!-- rc/trajectory_forecast's writer keeps the last 2: a forecast of 270 agents with 6 modes of
         30 steps is about 1.4 MB, and a reader that stops reading has the writer resend its whole
         history to it, over and over (measured beside one: p50 latency to a prompt reader 6.4 ms
         alone, 7.1 ms at depth 2, 8.8 to 10.3 ms at 4, 11 to 14 ms at 8), held in the service's
         memory. A reader whose transport lags longer than this many frames loses the oldest. -->
    <data_writer profile_name="rc/trajectory_forecast">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>2</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
          <announcement_period>
            <sec>0</sec>
            <nanosec>166666666</nanosec>
          </announcement_period>
        </liveliness>
        <deadline>
          <period>
            <sec>1</sec>
            <nanosec>0</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- roadcast-autoware's output (its output_topic; this is the default): 270 agents with 6 paths
         of 31 poses is about 3 MB a sample, so its writer keeps the last 2 as well. -->
    <data_writer profile_name="rt/perception/object_recognition/objects">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>2</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
          <announcement_period>
            <sec>0</sec>
            <nanosec>166666666</nanosec>
          </announcement_period>
        </liveliness>
        <deadline>
          <period>
            <sec>1</sec>
            <nanosec>0</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- rc/graph and rc/spectrum_forecast keep their last 2 too: a graph of 5,000 agents with k 4 is
         about 1.5 MB (edges, ids, theta', the n x k embedding), its spectrum forecast up to
         max_forecast_mb (16 MB by default: the embedding once per horizon step), and a writer keeps
         each sample of its history for every reader that has not acknowledged it. -->
    <data_writer profile_name="rc/graph">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>2</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
          <announcement_period>
            <sec>0</sec>
            <nanosec>166666666</nanosec>
          </announcement_period>
        </liveliness>
        <deadline>
          <period>
            <sec>1</sec>
            <nanosec>0</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <data_writer profile_name="rc/spectrum_forecast">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>2</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
          <announcement_period>
            <sec>0</sec>
            <nanosec>166666666</nanosec>
          </announcement_period>
        </liveliness>
        <deadline>
          <period>
            <sec>1</sec>
            <nanosec>0</nanosec>
          </period>
        </deadline>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- rc/status: reliable, transient local; each service instance's writer keeps its last status
         (the topic is keyed by service and instance), so a monitor that starts late sees every
         service's latest status at once; with the data writers' liveliness and no deadline. -->
    <data_writer profile_name="roadcast_status_writer">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
          <announcement_period>
            <sec>0</sec>
            <nanosec>166666666</nanosec>
          </announcement_period>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>

    <!-- Status readers keep the last 16 per instance: under ROS 2's naming the topic is unkeyed, one
         instance for all services, and that many keeps the statuses of several services that arrive
         together (as at a monitor's start) until they are taken. They keep up to 256 instances
         (services): Fast DDS's default of 10 left the eleventh service of a stack unheard. -->
    <data_reader profile_name="roadcast_status_reader">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>16</depth>
        </historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>256</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
      <propertiesPolicy>
        <properties>
          <property>
            <name>roadcast.max_sample_mb</name>
            <value>1</value>
          </property>
        </properties>
      </propertiesPolicy>
    </data_reader>
  </profiles>
</dds>
