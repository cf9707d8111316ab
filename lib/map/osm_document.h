// A lanelet2 map file as OSM XML holds it (parsed by pugixml): nodes with their latitude and
// longitude, ways as lists of nodes, relations as lists of members, each with its tags and the line
// it starts on. No meaning is given here: map/lanelet_map.h builds the lanes from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace roadcast::map {

using OsmId = std::int64_t;
using OsmTags = std::map<std::string, std::string>;

struct OsmNode {
  OsmId id = 0;
  double lat_deg = 0.0, lon_deg = 0.0;  // NaN where the file gives none
  OsmTags tags;
  std::size_t line = 0;
};

struct OsmWay {
  OsmId id = 0;
  std::vector<OsmId> nodes;
  OsmTags tags;
  std::size_t line = 0;
};

struct OsmMember {
  std::string type;  // node, way or relation
  OsmId ref = 0;
  std::string role;
};

struct OsmRelation {
  OsmId id = 0;
  std::vector<OsmMember> members;
  OsmTags tags;
  std::size_t line = 0;
};

struct OsmDocument {
  std::string origin;  // the file, for what is said of its elements
  std::unordered_map<OsmId, OsmNode> nodes;
  std::unordered_map<OsmId, OsmWay> ways;
  std::vector<OsmRelation> relations;  // in the file's order

  // "FILE:LINE: ELEMENT: " for a message about an element.
  std::string where(std::size_t line, const std::string& element) const;
};

// The tag's value, or "" when the element has none.
const std::string& tag_of(const OsmTags& tags, const std::string& key);

// Throws MapError naming the file and line: a file that cannot be read or is not XML, an element
// without its id (or a node without lat and lon as numbers), an id twice.
OsmDocument read_osm_file(const std::string& path);
OsmDocument parse_osm(const std::string& text, const std::string& origin);

}  // namespace roadcast::map
