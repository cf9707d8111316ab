# Field for field the struct TrafficGraph of idl/roadcast.idl (module roadcast_msgs::msg), which says what each carries.
string source_id
int64 stamp_ns
uint64 sequence_number
float64 mu_m
uint64[] agent_ids  # row order
GraphEdge[] edges
uint32[] component_of_row  # components ordered by their smallest agent id
uint32 component_count
uint32 k  # eigenpairs per component
float64[] embedding
float64[] component_eigenvalues
float64[] theta
float64[] theta_rate_distinct
float64[] theta_rate_weighted
float64[] degree  # weighted degree D(i,i)
