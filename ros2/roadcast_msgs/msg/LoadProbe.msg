# Field for field the struct LoadProbe of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
int64 stamp_ns
uint64 sequence_number
byte[] payload
