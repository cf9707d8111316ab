// How one dataset format's lines map to agents. Each format is a RowFormat; dataset_reader.cc
// drives them all the same way (lines, header, errors, scene building).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>

#include "core/agent.h"
#include "data/line_fields.h"

namespace roadcast::data {

struct ParsedRow {
  std::int64_t stamp_ns = 0;
  std::string source_id;  // the dataset's own agent id, unique within the file
  core::Agent agent;      // id left 0: SceneBuilder interns source_id
};

class RowFormat {
 public:
  virtual ~RowFormat() = default;
  virtual char delimiter() const = 0;                // ',' or ' ' for runs of whitespace
  virtual bool has_header() const = 0;               // the first non-blank line names the columns
  virtual std::int64_t nominal_step_ns() const = 0;  // the dataset's sampling step; 0 = infer
  // Reads the header (when has_header); throws FieldError when a needed column is absent.
  virtual void read_header(const LineFields& header) { (void)header; }
  // Throws FieldError for a malformed row.
  virtual ParsedRow parse(const LineFields& fields) const = 0;
  // The recording and the place a file at `path` is of (core::Scene::recording, ::place): by
  // default its file name and no place.
  struct Origin {
    std::string recording;
    std::string place;
  };
  virtual Origin origin_of(const std::string& path) const;
};

std::unique_ptr<RowFormat> make_apolloscape_format();
std::unique_ptr<RowFormat> make_argoverse1_format();
std::unique_ptr<RowFormat> make_argoverse2_format();
std::unique_ptr<RowFormat> make_lyft_format();
std::unique_ptr<RowFormat> make_interaction_format();
std::unique_ptr<RowFormat> make_ngsim_format(bool csv_with_header);
std::unique_ptr<RowFormat> make_ethucy_format();

// A format's class vocabulary: the dataset's class value and the RoadCast class it maps to.
struct ClassName {
  std::string_view value;
  core::AgentClass cls;
};
// Looks `value` up in `vocabulary`; a value it lacks is a refused agent (FieldError with reason
// kUnknownClass), never a guess.
core::AgentClass class_from_vocabulary(std::string_view value, std::initializer_list<ClassName> vocabulary);

// Header names of the agent fields a CSV format carries; an empty name: the format lacks the field.
struct AgentColumns {
  std::string_view x, y;
  std::string_view heading = {}, length = {}, width = {}, vx = {}, vy = {};
};
// Reads the named fields of one row into `agent`. Position and velocity must be numbers; heading and
// size may be empty (read as 0: unknown). Velocity is set only when the format names vx and vy.
void read_agent_columns(const LineFields& fields, const ColumnIndex& columns, const AgentColumns& names, core::Agent& agent);

}  // namespace roadcast::data
