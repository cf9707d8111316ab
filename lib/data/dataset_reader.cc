#include "data/dataset_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "data/scene_builder.h"

namespace roadcast::data {

core::Scene read_scene_file(const std::string& path, std::optional<DatasetFormat> format, core::ReadReport& report) {
  if (!format) format = detect_format(path);
  if (!format) throw std::runtime_error(path + ": not a supported dataset format (see --format)");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return read_scene_stream(in, path, *format, report);
}

core::Scene read_scene_stream(std::istream& in, const std::string& path, DatasetFormat format, core::ReadReport& report) {
  std::unique_ptr<RowFormat> rows = make_row_format(format);
  SceneBuilder builder(path, rows->nominal_step_ns());
  std::string line;
  std::int64_t number = 0;
  bool header_pending = rows->has_header();
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const LineFields fields(line, rows->delimiter());
    if (header_pending) {
      try {
        rows->read_header(fields);
      } catch (const FieldError& e) {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
      }
      header_pending = false;
      continue;
    }
    ++report.lines;
    try {
      ParsedRow row = rows->parse(fields);
      builder.add(row.stamp_ns, row.source_id, row.agent, number);
    } catch (const FieldError& e) {
      report.error(path, number, e.what());
      if (e.reason()) report.rejected.add(*e.reason());
    }
  }
  core::Scene scene = builder.build(report);
  RowFormat::Origin origin = rows->origin_of(path);
  scene.recording = std::move(origin.recording);
  scene.place = std::move(origin.place);
  return scene;
}

std::vector<core::Scene> read_dataset(const std::string& path, std::optional<DatasetFormat> format, core::ReadReport& report) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file or folder");
  if (!fs::is_directory(path)) return {read_scene_file(path, format, report)};
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(path)) {
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  // Numeric names (Argoverse's 1.csv ... 1800.csv) sort by number, others by name.
  std::sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    const fs::path pa(a), pb(b);
    if (pa.parent_path() != pb.parent_path()) return a < b;
    const std::string sa = pa.stem().string(), sb = pb.stem().string();
    const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
    const bool na = !sa.empty() && std::all_of(sa.begin(), sa.end(), digit);
    const bool nb = !sb.empty() && std::all_of(sb.begin(), sb.end(), digit);
    if (na && nb && sa.size() != sb.size()) return sa.size() < sb.size();
    return a < b;
  });
  std::vector<core::Scene> scenes;
  for (const std::string& file : files) {
    const auto ext = fs::path(file).extension().string();
    const bool text = ext == ".csv" || ext == ".txt";
    const std::optional<DatasetFormat> f = !text ? std::nullopt : (format ? format : detect_format(file));
    if (!f) {
      report.skipped_files.push_back(file);
      continue;
    }
    scenes.push_back(read_scene_file(file, f, report));
  }
  return scenes;
}

}  // namespace roadcast::data
