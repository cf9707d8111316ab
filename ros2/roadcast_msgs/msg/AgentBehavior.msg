# Field for field the struct AgentBehavior of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
uint8 OVERSPEEDING=0
uint8 NEUTRAL=1
uint8 UNDERSPEEDING=2
uint8 UNKNOWN=3

uint64 agent_id
uint8 label  # one of the constants above
float64 theta_rate  # 1/s, the rule's input; NaN when UNKNOWN and under the learned method
