// Reading recordings of any supported format into scenes: one file is one scene; a folder is every
// file in it (sorted by name, recursively) whose format is recognised.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "core/read_report.h"
#include "core/scene.h"
#include "data/dataset_format.h"

namespace roadcast::data {

// Malformed lines are skipped and reported (file and line); they never stop the read. Throws
// std::runtime_error when the file cannot be opened, its format cannot be detected, or its header
// lacks a needed column.
core::Scene read_scene_file(const std::string& path, std::optional<DatasetFormat> format, core::ReadReport& report);
// The same from a stream; `path` names it in errors and in the scene.
core::Scene read_scene_stream(std::istream& in, const std::string& path, DatasetFormat format, core::ReadReport& report);

// A file or a folder. With `format` unset each file's format is detected; files that are not
// recognised (READMEs, JSON, the Lyft ego file) are listed in report.skipped_files.
std::vector<core::Scene> read_dataset(const std::string& path, std::optional<DatasetFormat> format, core::ReadReport& report);

}  // namespace roadcast::data
