# The DDS services: each a thin shell (flags, config, endpoints) around a processor from lib/.
add_subdirectory(graph)
