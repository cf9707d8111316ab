// The supported dataset formats, their names (for --format) and detection from a file's first line.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "data/row_format.h"

namespace roadcast::data {

enum class DatasetFormat {
  kApolloScape,
  kArgoverse1,
  kArgoverse2,
  kLyft,
  kInteraction,
  kNgsimTxt,
  kNgsimCsv,
  kEthUcy,
};

std::string_view dataset_format_name(DatasetFormat f);  // "apolloscape", "argoverse1", ...
std::optional<DatasetFormat> dataset_format_from_name(std::string_view name);
std::vector<std::string> dataset_format_names();

// From the first non-blank line of a file: a known header, or the field count of a numeric row
// (10 ApolloScape, 4 ETH/UCY, 18 or more NGSIM). nullopt when nothing fits.
std::optional<DatasetFormat> detect_format_from_line(std::string_view first_line);
// Reads the first non-blank line of `path`; nullopt when unreadable or unrecognised.
std::optional<DatasetFormat> detect_format(const std::string& path);

std::unique_ptr<RowFormat> make_row_format(DatasetFormat f);

}  // namespace roadcast::data
