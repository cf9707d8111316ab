# Field for field the struct GraphEdge of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
uint32 row_i  # rows index agent_ids; row_i < row_j
uint32 row_j
float64 weight  # exp(-distance / 1 m)
