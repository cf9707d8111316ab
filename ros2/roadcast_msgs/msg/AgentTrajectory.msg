# Field for field the struct AgentTrajectory of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
uint64 agent_id
string method  # the model, or the baseline that stood in for it
TrajectoryMode[] modes
