/**
 * ColorModel fit on synthetic data with a known answer: two well-separated groups of
 * attenuation distributions whose colours follow exact per-group linear models
 * c = c_g + J_g (a - a_g). K = 2 recovers the Jacobians (1e-3) and reproduces the colours
 * (1e-4); the fit is deterministic for a seed; the packed model round-trips; the pruned
 * nearest-centroid search equals a full scan and evaluates fewer centroids as K grows.
 */
#include "ColorModel.h"
#include "KMeans.h"
#include "NearestCentroid.h"
#include "TestHelpers.h"

#include <cmath>
#include <random>
#include <vector>

using namespace proxyimages;

int main()
{
  const int L = 8;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Ground truth: group 0 near opacity 0.2 in the low intervals, group 1 near 0.7 high.
  double a0[2][L], c0[2][3], J[2][3][L];
  for (int g = 0; g < 2; ++g)
  {
    for (int k = 0; k < L; ++k)
    {
      a0[g][k] = g == 0 ? (k < 4 ? 0.05 : 0.0) : (k >= 4 ? 0.175 : 0.0);
      for (int r = 0; r < 3; ++r)
      {
        J[g][r][k] = 0.5 * u(rng);
      }
    }
    for (int r = 0; r < 3; ++r)
    {
      c0[g][r] = g == 0 ? 0.2 + 0.05 * r : 0.5 - 0.1 * r;
    }
  }
  const std::size_t n = 4000;
  std::vector<float> att(n * L), col(n * 4);
  for (std::size_t i = 0; i < n; ++i)
  {
    const int g = static_cast<int>(i % 2);
    for (int k = 0; k < L; ++k)
    {
      const double base = a0[g][k];
      att[i * L + k] = static_cast<float>(base > 0.0 ? base * (1.0 + 0.2 * u(rng)) : 0.0);
    }
    for (int r = 0; r < 3; ++r)
    {
      double c = c0[g][r];
      for (int k = 0; k < L; ++k)
      {
        c += J[g][r][k] * (att[i * L + k] - a0[g][k]);
      }
      col[i * 4 + r] = static_cast<float>(c);
    }
    col[i * 4 + 3] = 0.5f;
  }
  ColorModel model;
  ColorModel::FitOptions opt;
  opt.Clusters = 2;
  opt.Ridge = 1e-8;
  ColorModel::FitReport rep;
  CHECK(model.Fit(L, { { att.data(), col.data(), 4, n } }, opt, &rep));
  CHECK(rep.Clusters == 2);
  CHECK(rep.TrainingPixels == static_cast<long long>(n));
  for (int c = 0; c < model.Clusters(); ++c)
  {
    const int g = model.Centroid(c)[0] > 0.0f ? 0 : 1;
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < L; ++k)
      {
        if (a0[g][k] > 0.0)
        {
          CHECK_NEAR(model.Jacobian(c)[r * L + k], J[g][r][k], 1e-3);
        }
        else
        {
          CHECK_NEAR(model.Jacobian(c)[r * L + k], 0.0, 1e-9); // always-zero interval
        }
      }
    }
  }
  std::vector<float> pred(n * 4);
  ColorModel::PredictionStats st;
  model.Predict(att.data(), n, nullptr, pred.data(), &st);
  double maxErr = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int r = 0; r < 3; ++r)
    {
      maxErr = std::max(maxErr, std::fabs(double(pred[i * 4 + r]) - col[i * 4 + r]));
    }
  }
  std::cout << "known-answer fit: max colour error " << maxErr << std::endl;
  CHECK(maxErr < 1e-4);
  CHECK(st.Clamped == 0 && st.Background == 0);

  // Determinism and packing.
  ColorModel again;
  CHECK(again.Fit(L, { { att.data(), col.data(), 4, n } }, opt, nullptr));
  CHECK(again.Packed() == model.Packed());
  ColorModel unpacked;
  std::string err;
  CHECK(unpacked.SetPacked(L, model.Clusters(), model.Packed(), &err));
  std::vector<float> pred2(n * 4);
  unpacked.Predict(att.data(), n, nullptr, pred2.data(), nullptr);
  CHECK(pred2 == pred);
  CHECK(!unpacked.SetPacked(L, 3, model.Packed(), &err) && !err.empty());

  // Pruned search equals the scan; fewer evaluations as K grows (clustered data).
  for (int K : { 1, 2, 8, 24, 48, 96 })
  {
    const int dim = 16;
    std::vector<float> cent(K * dim);
    std::uniform_real_distribution<float> uf(0.0f, 1.0f);
    for (float& v : cent)
    {
      v = 0.1f * uf(rng);
    }
    NearestCentroid nc;
    nc.Build(cent.data(), K, dim);
    long long evals = 0;
    int mismatches = 0;
    const int queries = 5000;
    for (int q = 0; q < queries; ++q)
    {
      float a[dim];
      const int near = q % K;
      for (int d = 0; d < dim; ++d)
      {
        a[d] = cent[near * dim + d] + 0.01f * (uf(rng) - 0.5f);
      }
      float d1, d2;
      const int i1 = nc.Find(a, &d1, &evals), i2 = nc.FindByScan(a, &d2);
      mismatches += (i1 != i2 || d1 != d2) ? 1 : 0;
    }
    const double perQuery = double(evals) / queries;
    std::cout << "K = " << K << ": " << perQuery << " distance evaluations per query" << std::endl;
    CHECK(mismatches == 0);
    if (K >= 48)
    {
      CHECK(perQuery < 0.75 * K);
    }
  }
  return testing::Finish("TestCoreColorModelFit");
}
