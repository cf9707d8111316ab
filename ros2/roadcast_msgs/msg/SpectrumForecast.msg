# Field for field the struct SpectrumForecast of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string source_id
int64 stamp_ns
uint64 sequence_number
string method  # the configured method: a model id, or "persistence"
int64 step_ns
uint32 steps
uint32 k
uint64[] agent_ids
string[] agent_method  # per agent: the model, or the baseline that stood in
float64[] embedding  # steps x n x k, row-major
float64[] theta_rate  # steps x n: forecast theta' (1/s)
