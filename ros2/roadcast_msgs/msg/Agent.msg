# Field for field the struct Agent of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
uint8 CAR=0
uint8 TRUCK=1
uint8 CYCLIST=2
uint8 PEDESTRIAN=3
uint8 OTHER=4

uint64 id  # unique within the source
uint8 agent_class  # one of the constants above
float64 x_m
float64 y_m
float64 heading_rad
bool has_velocity  # false: vx, vy are not measured (derived downstream from the track)
float64 vx_mps
float64 vy_mps
float64 length_m
float64 width_m
