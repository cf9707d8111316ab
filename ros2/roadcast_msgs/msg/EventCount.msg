# Field for field the struct EventCount of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string event
uint64 count
