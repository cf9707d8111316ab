#include "data/dataset_format.h"

#include <array>
#include <fstream>

namespace roadcast::data {
namespace {

constexpr std::array<std::pair<DatasetFormat, std::string_view>, 8> kNames = {{
    {DatasetFormat::kApolloScape, "apolloscape"},
    {DatasetFormat::kArgoverse1, "argoverse1"},
    {DatasetFormat::kArgoverse2, "argoverse2"},
    {DatasetFormat::kLyft, "lyft"},
    {DatasetFormat::kInteraction, "interaction"},
    {DatasetFormat::kNgsimTxt, "ngsim"},
    {DatasetFormat::kNgsimCsv, "ngsim-csv"},
    {DatasetFormat::kEthUcy, "ethucy"},
}};

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

bool all_numeric(const LineFields& f) {
  for (std::size_t i = 0; i < f.size(); ++i) {
    try {
      f.number(i);
    } catch (const FieldError&) {
      return false;
    }
  }
  return f.size() > 0;
}

}  // namespace

std::string_view dataset_format_name(DatasetFormat f) {
  for (const auto& [format, name] : kNames) {
    if (format == f) return name;
  }
  return "invalid";
}

std::optional<DatasetFormat> dataset_format_from_name(std::string_view name) {
  for (const auto& [format, n] : kNames) {
    if (n == name) return format;
  }
  return std::nullopt;
}

std::vector<std::string> dataset_format_names() {
  std::vector<std::string> out;
  for (const auto& entry : kNames) out.emplace_back(entry.second);
  return out;
}

std::optional<DatasetFormat> detect_format_from_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (starts_with(line, "TIMESTAMP,TRACK_ID,OBJECT_TYPE")) return DatasetFormat::kArgoverse1;
  if (starts_with(line, "timestep,track_id,object_type")) return DatasetFormat::kArgoverse2;
  if (starts_with(line, "frame_index,timestamp_ns,track_id")) return DatasetFormat::kLyft;
  if (starts_with(line, "track_id,frame_id,timestamp_ms")) return DatasetFormat::kInteraction;
  if (starts_with(line, "Vehicle_ID,")) return DatasetFormat::kNgsimCsv;
  const LineFields fields(line, ' ');
  if (!all_numeric(fields)) return std::nullopt;
  if (fields.size() == 10) return DatasetFormat::kApolloScape;
  if (fields.size() == 4) return DatasetFormat::kEthUcy;
  if (fields.size() >= 18) return DatasetFormat::kNgsimTxt;
  return std::nullopt;
}

std::optional<DatasetFormat> detect_format(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) return detect_format_from_line(line);
  }
  return std::nullopt;
}

std::unique_ptr<RowFormat> make_row_format(DatasetFormat f) {
  switch (f) {
    case DatasetFormat::kApolloScape:
      return make_apolloscape_format();
    case DatasetFormat::kArgoverse1:
      return make_argoverse1_format();
    case DatasetFormat::kArgoverse2:
      return make_argoverse2_format();
    case DatasetFormat::kLyft:
      return make_lyft_format();
    case DatasetFormat::kInteraction:
      return make_interaction_format();
    case DatasetFormat::kNgsimTxt:
      return make_ngsim_format(false);
    case DatasetFormat::kNgsimCsv:
      return make_ngsim_format(true);
    case DatasetFormat::kEthUcy:
      return make_ethucy_format();
  }
  return nullptr;
}

}  // namespace roadcast::data
