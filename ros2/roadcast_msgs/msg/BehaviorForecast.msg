# Field for field the struct BehaviorForecast of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string source_id
int64 stamp_ns
uint64 sequence_number
string method  # the learned model's id, or theta-rule-<reading>
float64 horizon_s  # the rule: the forecast's horizon; learned: 0 (labels the driver)
AgentBehavior[] agents
