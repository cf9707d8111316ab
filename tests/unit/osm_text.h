// A lanelet2 map as OSM text, of nodes placed by local_x / local_y (the LOCAL projector), for the
// tests of the map and of the map-based method.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "map/osm_document.h"

namespace roadcast::map {

// Written as lanelet2 writes a map.
class OsmText {
 public:
  OsmText& node(OsmId id, double x, double y) {
    nodes_ << "  <node id=\"" << id << "\" lat=\"0\" lon=\"0\">\n    <tag k=\"local_x\" v=\"" << x << "\"/>\n    <tag k=\"local_y\" v=\""
           << y << "\"/>\n  </node>\n";
    return *this;
  }
  OsmText& way(OsmId id, std::vector<OsmId> nodes, const std::string& type = "line_thin", const std::string& subtype = "solid",
               const std::string& extra = "") {
    ways_ << "  <way id=\"" << id << "\">\n";
    for (OsmId n : nodes) ways_ << "    <nd ref=\"" << n << "\"/>\n";
    ways_ << "    <tag k=\"type\" v=\"" << type << "\"/>\n    <tag k=\"subtype\" v=\"" << subtype << "\"/>\n" << extra << "  </way>\n";
    return *this;
  }
  OsmText& lanelet(OsmId id, OsmId left, OsmId right, const std::string& subtype = "road", const std::string& extra = "") {
    relations_ << "  <relation id=\"" << id << "\">\n    <member type=\"way\" ref=\"" << left
               << "\" role=\"left\"/>\n    <member type=\"way\" ref=\"" << right << "\" role=\"right\"/>\n"
               << extra << "    <tag k=\"type\" v=\"lanelet\"/>\n    <tag k=\"subtype\" v=\"" << subtype << "\"/>\n  </relation>\n";
    return *this;
  }
  OsmText& relation(const std::string& text) {
    relations_ << text;
    return *this;
  }
  std::string str() const {
    return "<?xml version=\"1.0\"?>\n<osm version=\"0.6\" generator=\"lanelet2\">\n" + nodes_.str() + ways_.str() + relations_.str() +
           "</osm>\n";
  }

 private:
  std::ostringstream nodes_, ways_, relations_;
};

}  // namespace roadcast::map
