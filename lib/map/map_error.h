// A lanelet2 map that cannot be used: its message names the file, the line, the element and why
// ("map.osm:12: way 10: node 5 is not in the map"). The services stop on it at start.
#pragma once

#include <stdexcept>

namespace roadcast::map {

class MapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace roadcast::map
