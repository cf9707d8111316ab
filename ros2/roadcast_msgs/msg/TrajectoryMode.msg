# Field for field the struct TrajectoryMode of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
float64 probability
float64[] mean_x_m
float64[] mean_y_m
float32[] sigma_x_m
float32[] sigma_y_m
float32[] rho  # correlation of x and y, in (-1, 1)
uint32 steps_past_lanes  # the last steps that go on past the end of the map's lanes
