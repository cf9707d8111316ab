# Field for field the struct RejectionCount of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string reason
uint64 count
