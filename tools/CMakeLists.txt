add_subdirectory(inspect)
add_subdirectory(replay)
add_subdirectory(echo)
