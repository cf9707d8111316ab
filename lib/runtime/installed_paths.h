// Where a RoadCast program finds its read-only data (DDS profiles, models, the training yardstick)
// and its sibling programs: relative to its own executable, so that an installed tree runs from any
// prefix and the build tree, laid out the same way (build/bin, build/share/roadcast), runs without
// installing. No path into the source or build tree is compiled in.
#pragma once

#include <filesystem>
#include <string>

namespace roadcast::runtime {

// The folder of the running executable (/proc/self/exe's).
std::filesystem::path program_dir();

// $ROADCAST_DATA_DIR when set and not empty; else the program's folder joined with the
// install's relative path from bin to data (../share/roadcast for GNU's layout).
std::filesystem::path data_dir();

// data_dir() / relative, as a string (the file need not exist: its reader says what is missing).
std::string data_file(const std::string& relative);

}  // namespace roadcast::runtime
