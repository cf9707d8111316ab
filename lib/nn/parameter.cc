#include "nn/parameter.h"

namespace roadcast::nn {

void init_uniform(Parameter& p, double scale, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-scale, scale);
  for (Eigen::Index i = 0; i < p.value.size(); ++i) p.value.data()[i] = u(rng);
}

}  // namespace roadcast::nn
