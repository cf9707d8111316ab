#include "nn/model_file.h"

#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace roadcast::nn {
namespace {

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
}

}  // namespace

std::uint64_t weights_checksum(const model::ModelFile& file) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const model::Tensor& t : file.weights()) {
    fnv(h, t.name().data(), t.name().size());
    const std::uint32_t shape[2] = {t.rows(), t.cols()};
    fnv(h, shape, sizeof(shape));
    fnv(h, t.values().data(), static_cast<std::size_t>(t.values_size()) * sizeof(double));
  }
  return h;
}

void write_model_file(const std::string& path, model::ModelFile file) {
  file.set_magic(kModelMagic);
  file.set_format_version(kModelFormatVersion);
  file.set_weights_checksum(weights_checksum(file));
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !file.SerializeToOstream(&out)) throw std::runtime_error(path + ": cannot write the model file");
}

model::ModelFile read_model_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the model file");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return parse_model_file(bytes.str(), path);
}

model::ModelFile parse_model_file(const std::string& bytes, const std::string& path) {
  model::ModelFile file;
  if (!file.ParseFromString(bytes) || file.magic() != kModelMagic) {
    throw std::runtime_error(path + ": not a RoadCast model file (or corrupt beyond reading)");
  }
  if (file.format_version() != kModelFormatVersion) {
    throw std::runtime_error(path + ": model format version " + std::to_string(file.format_version()) + ", this build reads version " +
                             std::to_string(kModelFormatVersion));
  }
  for (const model::Tensor& t : file.weights()) {
    if (static_cast<std::uint64_t>(t.values_size()) != static_cast<std::uint64_t>(t.rows()) * t.cols()) {
      throw std::runtime_error(path + ": tensor '" + t.name() + "' holds " + std::to_string(t.values_size()) + " values for a " +
                               std::to_string(t.rows()) + " x " + std::to_string(t.cols()) + " shape");
    }
  }
  if (weights_checksum(file) != file.weights_checksum()) {
    throw std::runtime_error(path + ": the weights do not match their checksum: the file is corrupt or truncated");
  }
  return file;
}

void store_parameters(const std::vector<Parameter*>& params, model::ModelFile& file) {
  file.clear_weights();
  for (const Parameter* p : params) {
    model::Tensor* t = file.add_weights();
    t->set_name(p->name);
    t->set_rows(static_cast<std::uint32_t>(p->value.rows()));
    t->set_cols(static_cast<std::uint32_t>(p->value.cols()));
    t->mutable_values()->Add(p->value.data(), p->value.data() + p->value.size());
  }
}

void restore_parameters(const model::ModelFile& file, const std::vector<Parameter*>& params) {
  std::map<std::string, const model::Tensor*> by_name;
  for (const model::Tensor& t : file.weights()) {
    if (!by_name.emplace(t.name(), &t).second) throw std::runtime_error("model file: tensor '" + t.name() + "' twice");
  }
  for (Parameter* p : params) {
    const auto it = by_name.find(p->name);
    if (it == by_name.end()) throw std::runtime_error("model file: no tensor '" + p->name + "' for this model");
    const model::Tensor& t = *it->second;
    if (t.rows() != p->value.rows() || t.cols() != p->value.cols()) {
      throw std::runtime_error("model file: tensor '" + p->name + "' is " + std::to_string(t.rows()) + " x " + std::to_string(t.cols()) +
                               ", the model needs " + std::to_string(p->value.rows()) + " x " + std::to_string(p->value.cols()));
    }
    std::memcpy(p->value.data(), t.values().data(), sizeof(double) * static_cast<std::size_t>(p->value.size()));
    by_name.erase(it);
  }
  if (!by_name.empty())
    throw std::runtime_error("model file: tensor '" + by_name.begin()->first + "' belongs to no parameter of this model");
}

DecoderKind file_decoder(const model::ModelFile& file, std::optional<DecoderKind> if_unnamed) {
  const std::string& name = file.architecture().decoder();
  const std::optional<DecoderKind> d = name.empty() ? if_unnamed : decoder_of_name(name);
  if (!d) throw std::runtime_error("model '" + file.model_id() + "' has decoder '" + name + "', neither 'direct' nor 'recurrent'");
  return *d;
}

}  // namespace roadcast::nn
