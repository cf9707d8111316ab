# Field for field the struct AgentFrame of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string source_id  # a perception pipeline, a replayed file, a scene
int64 stamp_ns  # time of the observation, ns since the epoch of the source
uint64 sequence_number
Agent[] agents
