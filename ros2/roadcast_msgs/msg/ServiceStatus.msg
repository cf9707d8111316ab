# Field for field the struct ServiceStatus of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
uint8 STARTING=0
uint8 RUNNING=1
uint8 STOPPING=2

string service  # roadcast-graph, ...
string instance  # host:pid unless configured
int64 stamp_ns
uint8 state  # one of the constants above
string method  # the processor or model serving
uint64 frames_in
uint64 frames_out
uint64 dropped
RejectionCount[] rejected
EventCount[] events
uint64 sources  # sources in state now
uint64 tracked_agents  # agents in state now, over all sources
float64 processing_p50_us
float64 processing_p99_us
