#include "map/osm_document.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_set>

#include <pugixml.hpp>

#include "map/map_error.h"

namespace roadcast::map {

namespace {

// Line numbers of byte offsets, from the text's newlines.
class LineIndex {
 public:
  explicit LineIndex(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  std::size_t line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return static_cast<std::size_t>(std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<std::size_t>(offset)) -
                                    newlines_.begin()) +
           1;
  }

 private:
  std::vector<std::size_t> newlines_;
};

template <typename Number>
bool parse_number(const char* text, Number& out) {
  const char* end = text + std::char_traits<char>::length(text);
  const auto [ptr, ec] = std::from_chars(text, end, out);
  return ec == std::errc() && ptr == end && ptr != text;
}

struct Reader {
  const OsmDocument& doc;
  const LineIndex& lines;

  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& element, const std::string& why) const {
    throw MapError(doc.where(lines.line_of(n.offset_debug()), element) + why);
  }
  OsmId id_of(const pugi::xml_node& n) const {
    OsmId id = 0;
    if (!parse_number(n.attribute("id").value(), id))
      fail(n, n.name(), "no id, or not an integer: '" + std::string(n.attribute("id").value()) + "'");
    return id;
  }
  OsmTags tags_of(const pugi::xml_node& n) const {
    OsmTags tags;
    for (const pugi::xml_node& t : n.children("tag")) tags[t.attribute("k").value()] = t.attribute("v").value();
    return tags;
  }
  double coordinate(const pugi::xml_node& n, const char* name, const std::string& element) const {
    const pugi::xml_attribute a = n.attribute(name);
    if (!a) return std::numeric_limits<double>::quiet_NaN();
    double v = 0.0;
    if (!parse_number(a.value(), v) || !std::isfinite(v)) fail(n, element, std::string(name) + " '" + a.value() + "' is not a number");
    return v;
  }
};

}  // namespace

std::string OsmDocument::where(std::size_t line, const std::string& element) const {
  return origin + ":" + std::to_string(line) + ": " + element + ": ";
}

const std::string& tag_of(const OsmTags& tags, const std::string& key) {
  static const std::string none;
  const auto it = tags.find(key);
  return it == tags.end() ? none : it->second;
}

OsmDocument parse_osm(const std::string& text, const std::string& origin) {
  OsmDocument doc;
  doc.origin = origin;
  const LineIndex lines(text);
  pugi::xml_document xml;
  const pugi::xml_parse_result parsed = xml.load_buffer(text.data(), text.size());
  if (!parsed) throw MapError(origin + ":" + std::to_string(lines.line_of(parsed.offset)) + ": not XML: " + parsed.description());
  const pugi::xml_node osm = xml.child("osm");
  if (!osm) throw MapError(origin + ":1: no <osm> element: not an OSM file");
  const Reader r{doc, lines};
  std::unordered_set<OsmId> relation_ids;
  for (const pugi::xml_node& n : osm.children()) {
    const std::string kind = n.name();
    if (kind == "node") {
      OsmNode node;
      node.id = r.id_of(n);
      const std::string element = "node " + std::to_string(node.id);
      node.lat_deg = r.coordinate(n, "lat", element);
      node.lon_deg = r.coordinate(n, "lon", element);
      node.tags = r.tags_of(n);
      node.line = lines.line_of(n.offset_debug());
      if (!doc.nodes.emplace(node.id, std::move(node)).second) r.fail(n, element, "a second node of this id");
    } else if (kind == "way") {
      OsmWay way;
      way.id = r.id_of(n);
      const std::string element = "way " + std::to_string(way.id);
      for (const pugi::xml_node& nd : n.children("nd")) {
        OsmId ref = 0;
        if (!parse_number(nd.attribute("ref").value(), ref)) r.fail(nd, element, "a node reference that is not an integer");
        way.nodes.push_back(ref);
      }
      way.tags = r.tags_of(n);
      way.line = lines.line_of(n.offset_debug());
      if (!doc.ways.emplace(way.id, std::move(way)).second) r.fail(n, element, "a second way of this id");
    } else if (kind == "relation") {
      OsmRelation rel;
      rel.id = r.id_of(n);
      const std::string element = "relation " + std::to_string(rel.id);
      for (const pugi::xml_node& m : n.children("member")) {
        OsmMember member{m.attribute("type").value(), 0, m.attribute("role").value()};
        if (!parse_number(m.attribute("ref").value(), member.ref)) r.fail(m, element, "a member reference that is not an integer");
        rel.members.push_back(std::move(member));
      }
      rel.tags = r.tags_of(n);
      rel.line = lines.line_of(n.offset_debug());
      if (!relation_ids.insert(rel.id).second) r.fail(n, element, "a second relation of this id");
      doc.relations.push_back(std::move(rel));
    }
  }
  return doc;
}

OsmDocument read_osm_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_osm(text.str(), path);
}

}  // namespace roadcast::map
