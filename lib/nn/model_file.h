// Reading and writing model files (proto/model.proto) and moving parameters in and out of them.
// Every way a file can be wrong is an exception that says which: unreadable, not a RoadCast model,
// another format version, corrupt or truncated weights, or weights that do not fit the model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model.pb.h"
#include "nn/lstm_encoder_decoder.h"
#include "nn/parameter.h"

namespace roadcast::nn {

inline constexpr const char* kModelMagic = "roadcast-model";
inline constexpr unsigned kModelFormatVersion = 1;

// Sets magic, version and checksum, then writes. Throws std::runtime_error when it cannot.
void write_model_file(const std::string& path, model::ModelFile file);
model::ModelFile read_model_file(const std::string& path);
// The same from the file's bytes; `path` names it in errors.
model::ModelFile parse_model_file(const std::string& bytes, const std::string& path);

// Replaces file.weights with the parameters' values.
void store_parameters(const std::vector<Parameter*>& params, model::ModelFile& file);
// Copies the file's weights into the parameters, by name; every parameter must be present with
// its shape, and the file may hold no others.
void restore_parameters(const model::ModelFile& file, const std::vector<Parameter*>& params);

std::uint64_t weights_checksum(const model::ModelFile& file);

// The file's Architecture.decoder; a file that names none has `if_unnamed` (none: refused too).
// Throws std::runtime_error naming the model for a name that is neither decoder.
DecoderKind file_decoder(const model::ModelFile& file, std::optional<DecoderKind> if_unnamed);

}  // namespace roadcast::nn
