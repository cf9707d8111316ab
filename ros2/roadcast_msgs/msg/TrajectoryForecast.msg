# Field for field the struct TrajectoryForecast of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string source_id
int64 stamp_ns
uint64 sequence_number
string method  # the configured method (each agent names its own)
int64 step_ns  # time between forecast steps; step 1 = stamp + step
uint32 shard_index
uint32 shard_count
AgentTrajectory[] agents
