# The DDS services (graph, trajectory, spectral, behavior) land with issue 3; each will be a thin
# shell around a processor from lib/.
