#include "nn/lstm_encoder_decoder.h"

#include <stdexcept>

namespace roadcast::nn {

const char* decoder_name(DecoderKind decoder) { return decoder == DecoderKind::kDirect ? "direct" : "recurrent"; }

std::optional<DecoderKind> decoder_of_name(const std::string& name) {
  for (const DecoderKind d : {DecoderKind::kRecurrent, DecoderKind::kDirect}) {
    if (name == decoder_name(d)) return d;
  }
  return std::nullopt;
}
namespace {

int head_inputs(const EncoderDecoderShape& s) { return s.hidden_size + (s.context_size > 0 ? s.context_hidden_size : 0); }

int head_outputs(const EncoderDecoderShape& s) {
  return s.decoder == DecoderKind::kDirect ? s.predicted_steps * s.output_size : s.output_size;
}

}  // namespace

LstmEncoderDecoder::LstmEncoderDecoder(const EncoderDecoderShape& shape, std::mt19937_64& rng)
    : shape_(shape),
      encoder_(shape.input_size, shape.hidden_size, rng, "encoder"),
      decoder_(shape.decoder == DecoderKind::kRecurrent
                   ? std::optional<LstmLayer>(std::in_place, shape.hidden_size, shape.hidden_size, rng, "decoder")
                   : std::nullopt),
      head_(head_inputs(shape), head_outputs(shape), rng, shape.decoder == DecoderKind::kDirect ? "direct_head" : "head") {
  if (shape.predicted_steps < 1 || shape.output_size < 1 || shape.summary_size < 0) {
    throw std::invalid_argument("LstmEncoderDecoder: predicted_steps and output_size must be positive");
  }
  if (shape.context_size < 0 || (shape.context_size > 0 && (shape.context_hidden_size < 1 || shape.decoder != DecoderKind::kDirect))) {
    throw std::invalid_argument("LstmEncoderDecoder: a context needs a direct decoder and a positive hidden size");
  }
  if (shape.summary_size > 0) summary_head_.emplace(head_inputs(shape), shape.summary_size, rng, "summary_head");
  if (shape.context_size > 0) {
    context_encoder_.emplace(shape.context_size, shape.context_hidden_size, rng, "context_encoder");
    // The heads start blind to the context: every output is first what h alone gives, as without
    // one. Drawn at random, the context's weights move some of the modes far from the others at
    // the start, which then never win a sample and never learn (stream 1's winner takes all).
    const Eigen::Index from = shape.hidden_size, width = shape.context_hidden_size;
    head_.parameters()[0]->value.middleCols(from, width).setZero();
    if (summary_head_) summary_head_->parameters()[0]->value.middleCols(from, width).setZero();
  }
}

int LstmEncoderDecoder::head_input_size() const { return head_inputs(shape_); }

std::vector<Eigen::MatrixXd> LstmEncoderDecoder::forward(const std::vector<Eigen::MatrixXd>& observed, const Eigen::MatrixXd& context) {
  if (observed.empty()) throw std::invalid_argument("LstmEncoderDecoder: no observed steps");
  batch_ = observed.front().cols();
  encoder_.forward(observed, encoder_.zero_state(batch_));
  if (context_encoder_) {
    if (context.rows() != shape_.context_size || context.cols() != batch_) {
      throw std::invalid_argument("LstmEncoderDecoder: the context is not context_size x batch");
    }
    const Eigen::Index H = shape_.hidden_size, E = shape_.context_hidden_size;
    side_ = context;
    context_.resize(head_input_size(), batch_);
    context_.topRows(H) = encoder_.final_state().h;
    context_.bottomRows(E) = context_encoder_->forward(context).cwiseMax(0.0);
  } else {
    context_ = encoder_.final_state().h;
  }
  summary_ = summary_head_ ? summary_head_->forward(context_) : Eigen::MatrixXd();
  const auto S = static_cast<std::size_t>(shape_.predicted_steps);
  std::vector<Eigen::MatrixXd> raw;
  raw.reserve(S);
  if (decoder_) {
    decoded_ = decoder_->forward_repeated(context_, shape_.predicted_steps, decoder_->zero_state(batch_));
    for (const Eigen::MatrixXd& h : decoded_) raw.push_back(head_.forward(h));
    return raw;
  }
  const Eigen::MatrixXd all = head_.forward(context_);
  for (std::size_t s = 0; s < S; ++s) raw.push_back(all.middleRows(static_cast<Eigen::Index>(s) * shape_.output_size, shape_.output_size));
  return raw;
}

void LstmEncoderDecoder::backward(const std::vector<Eigen::MatrixXd>& draw, const Eigen::MatrixXd& dsummary) {
  LstmLayer::State dfinal = encoder_.zero_state(batch_);
  if (decoder_) {
    std::vector<Eigen::MatrixXd> dh(decoded_.size());
    for (std::size_t s = 0; s < decoded_.size(); ++s) dh[s] = head_.backward(decoded_[s], draw[s]);
    LstmLayer::State ddecoder_init;
    // The context is the decoder's input at every step: its gradient is their sum.
    for (const Eigen::MatrixXd& d : decoder_->backward(dh, decoder_->zero_state(batch_), ddecoder_init)) dfinal.h += d;
    if (summary_head_ && dsummary.size() > 0) dfinal.h += summary_head_->backward(context_, dsummary);
  } else {
    Eigen::MatrixXd dall(head_.output_size(), batch_);
    for (std::size_t s = 0; s < draw.size(); ++s)
      dall.middleRows(static_cast<Eigen::Index>(s) * shape_.output_size, shape_.output_size) = draw[s];
    Eigen::MatrixXd dheads = head_.backward(context_, dall);
    if (summary_head_ && dsummary.size() > 0) dheads += summary_head_->backward(context_, dsummary);
    const Eigen::Index H = shape_.hidden_size, E = shape_.context_hidden_size;
    dfinal.h += dheads.topRows(H);
    if (context_encoder_) {
      // Through the ReLU: its gradient passes where its output is positive. The context itself
      // is an input, not a parameter: its own gradient goes nowhere.
      const Eigen::MatrixXd drelu = (context_.bottomRows(E).array() > 0.0).select(dheads.bottomRows(E), 0.0);
      context_encoder_->backward(side_, drelu);
    }
  }
  LstmLayer::State dencoder_init;
  encoder_.backward({}, dfinal, dencoder_init);
}

std::vector<Parameter*> LstmEncoderDecoder::parameters() {
  std::vector<Parameter*> p = encoder_.parameters();
  if (decoder_)
    for (Parameter* q : decoder_->parameters()) p.push_back(q);
  for (Parameter* q : head_.parameters()) p.push_back(q);
  if (summary_head_)
    for (Parameter* q : summary_head_->parameters()) p.push_back(q);
  if (context_encoder_)
    for (Parameter* q : context_encoder_->parameters()) p.push_back(q);
  return p;
}

}  // namespace roadcast::nn
