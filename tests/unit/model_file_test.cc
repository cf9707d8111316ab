#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "nn/linear_layer.h"
#include "nn/lstm_layer.h"
#include "nn/model_file.h"

namespace roadcast::nn {
namespace {

struct TinyModel {
  explicit TinyModel(std::uint64_t seed, int hidden = 4) : rng(seed), lstm(2, hidden, rng, "encoder"), head(hidden, 5, rng, "head") {}
  std::vector<Parameter*> parameters() {
    auto p = lstm.parameters();
    for (Parameter* q : head.parameters()) p.push_back(q);
    return p;
  }
  std::mt19937_64 rng;
  LstmLayer lstm;
  LinearLayer head;
};

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/" + name; }

std::string saved_model(const std::string& name) {
  TinyModel m(1);
  model::ModelFile f;
  f.set_model_id("tiny");
  f.mutable_architecture()->set_kind("test");
  f.set_dataset("synthetic default");
  store_parameters(m.parameters(), f);
  const std::string path = temp_path(name);
  write_model_file(path, f);
  return path;
}

TEST(ModelFile, RoundTripRestoresEveryWeight) {
  const std::string path = saved_model("tiny.rcm");
  const model::ModelFile f = read_model_file(path);
  EXPECT_EQ(f.model_id(), "tiny");
  EXPECT_EQ(f.dataset(), "synthetic default");
  TinyModel original(1), other(2);
  restore_parameters(f, other.parameters());
  const auto a = original.parameters(), b = other.parameters();
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i]->value, b[i]->value) << a[i]->name;
}

TEST(ModelFile, TruncatedCorruptAndForeignFilesFailWithAReason) {
  const std::string path = saved_model("whole.rcm");
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto expect_error = [](const std::string& p, const std::string& words) {
    try {
      read_model_file(p);
      ADD_FAILURE() << p << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  // Cut at many places: every cut must be refused, never half-loaded.
  for (const std::size_t keep : {bytes.size() - 1, bytes.size() - 9, bytes.size() / 2, bytes.size() / 5, std::size_t{3}}) {
    const std::string cut = temp_path("cut.rcm");
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
    try {
      read_model_file(cut);
      ADD_FAILURE() << "a file cut to " << keep << " of " << bytes.size() << " bytes was accepted";
    } catch (const std::runtime_error&) {
    }
  }
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;  // one bit in the weights
  const std::string corrupt = temp_path("corrupt.rcm");
  std::ofstream(corrupt, std::ios::binary) << flipped;
  try {
    read_model_file(corrupt);
    ADD_FAILURE() << "a flipped bit was accepted";
  } catch (const std::runtime_error&) {
  }
  const std::string text = temp_path("notes.txt");
  std::ofstream(text) << "just some text, not a model\n";
  expect_error(text, "not a RoadCast model file");
  expect_error(temp_path("absent.rcm"), "cannot open");

  model::ModelFile f = read_model_file(path);
  f.set_format_version(kModelFormatVersion + 1);
  const std::string future = temp_path("future.rcm");
  std::ofstream(future, std::ios::binary) << f.SerializeAsString();
  expect_error(future, "format version");
}

TEST(ModelFile, WeightsThatDoNotFitTheModelAreRefused) {
  const model::ModelFile f = read_model_file(saved_model("fit.rcm"));
  TinyModel wider(1, 6);
  try {
    restore_parameters(f, wider.parameters());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'encoder.W' is 16 x 2, the model needs 24 x 2"), std::string::npos) << e.what();
  }
  TinyModel m(1);
  auto fewer = m.parameters();
  fewer.pop_back();
  EXPECT_THROW(restore_parameters(f, fewer), std::runtime_error) << "a tensor no parameter takes";
  model::ModelFile missing = f;
  missing.mutable_weights()->RemoveLast();
  EXPECT_THROW(restore_parameters(missing, m.parameters()), std::runtime_error);
}

}  // namespace
}  // namespace roadcast::nn
