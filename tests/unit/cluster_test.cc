#include <random>
#include <set>

#include <gtest/gtest.h>

#include "cluster/kmeans.h"

namespace roadcast::cluster {
namespace {

Eigen::MatrixXd blobs(int per_blob, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.3);
  const double centres[3][2] = {{0, 0}, {10, 0}, {0, 10}};
  Eigen::MatrixXd p(3 * per_blob, 2);
  for (int b = 0; b < 3; ++b) {
    for (int i = 0; i < per_blob; ++i) p.row(b * per_blob + i) << centres[b][0] + n(rng), centres[b][1] + n(rng);
  }
  return p;
}

// Same partition up to a renaming of the labels.
bool same_partition(const std::vector<int>& a, const std::vector<int>& b) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < a.size(); ++i) pairs.insert({a[i], b[i]});
  std::set<int> la(a.begin(), a.end()), lb(b.begin(), b.end());
  return pairs.size() == la.size() && la.size() == lb.size();
}

TEST(KMeans, RecoversSeparatedBlobs) {
  const Eigen::MatrixXd p = blobs(40, 1);
  const KMeansResult r = kmeans(p, 3);
  std::vector<int> truth;
  for (int b = 0; b < 3; ++b) truth.insert(truth.end(), 40, b);
  EXPECT_TRUE(same_partition(r.labels, truth));
  EXPECT_EQ(r.centres.rows(), 3);
  EXPECT_LT(r.inertia, 120 * 2 * 0.3 * 0.3 * 2);
}

TEST(KMeans, DeterministicForASeed) {
  const Eigen::MatrixXd p = blobs(30, 2);
  KMeansOptions o;
  o.seed = 42;
  const KMeansResult a = kmeans(p, 4, o), b = kmeans(p, 4, o);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.centres, b.centres);
}

TEST(KMeans, OneDimensionalAndDegenerateInputs) {
  Eigen::VectorXd v(6);
  v << -1.0, -1.1, -0.9, 2.0, 2.1, 1.9;
  const KMeansResult r = kmeans(v, 2);
  EXPECT_TRUE(same_partition(r.labels, {0, 0, 0, 1, 1, 1}));
  Eigen::VectorXd same = Eigen::VectorXd::Constant(5, 3.0);
  const KMeansResult one = kmeans(same, 3);
  EXPECT_EQ(one.centres.rows(), 1) << "k is clamped to the distinct points";
  EXPECT_TRUE(kmeans(Eigen::MatrixXd(0, 2), 3).labels.empty());
}

}  // namespace
}  // namespace roadcast::cluster
