// A trainable tensor and its gradient (double precision: training here is small, and gradient
// checks need it).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace roadcast::nn {

struct Parameter {
  std::string name;
  Eigen::MatrixXd value;
  Eigen::MatrixXd grad;

  Parameter(std::string n, Eigen::Index rows, Eigen::Index cols)
      : name(std::move(n)), value(Eigen::MatrixXd::Zero(rows, cols)), grad(Eigen::MatrixXd::Zero(rows, cols)) {}
  void zero_grad() { grad.setZero(); }
};

// Uniform in [-scale, scale], from the given generator (a fixed seed makes training reproducible).
void init_uniform(Parameter& p, double scale, std::mt19937_64& rng);

}  // namespace roadcast::nn
