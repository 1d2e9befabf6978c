/**
 * ColorModel hard cases: every pixel sharing one attenuation vector (fewer distinct
 * distributions than K: one cluster, zero Jacobian, no NaN); L larger than the pixel count;
 * K larger than the number of distinct distributions; empty clusters during k-means (re-seeded,
 * the path is exercised and no centroid is NaN); background pixels (predicted exactly 0) and
 * saturated ones (finite, alpha 1); training colours outside [0, 1] or NaN (clear error);
 * predicted colours clamped to [0, 1] and counted.
 */
#include "ColorModel.h"
#include "KMeans.h"
#include "TestHelpers.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
bool AllFinite(const std::vector<float>& v)
{
  for (float x : v)
  {
    if (!std::isfinite(x))
    {
      return false;
    }
  }
  return true;
}
}

int main()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uf(0.0f, 1.0f);
  // ---- one repeated vector ------------------------------------------------------------------
  {
    const int L = 16;
    const std::size_t n = 500;
    std::vector<float> att(n * L, 0.0f), col(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i)
    {
      att[i * L + 3] = 0.4f;
      att[i * L + 9] = 0.2f;
      col[i * 4 + 0] = 0.3f;
      col[i * 4 + 1] = 0.2f;
      col[i * 4 + 2] = 0.1f;
    }
    ColorModel m;
    ColorModel::FitOptions opt;
    opt.Clusters = 8;
    ColorModel::FitReport rep;
    CHECK(m.Fit(L, { { att.data(), col.data(), 4, n } }, opt, &rep));
    CHECK(rep.Clusters == 1);
    CHECK(AllFinite(m.Packed()));
    for (int k = 0; k < 3 * L; ++k)
    {
      CHECK(m.Jacobian(0)[k] == 0.0f);
    }
    float out[4];
    std::vector<float> q(L, 0.0f);
    q[3] = 0.5f;
    m.PredictPixel(q.data(), out);
    CHECK_NEAR(out[0], 0.3, 1e-6);
    CHECK_NEAR(out[3], 0.5, 1e-6);
  }
  // ---- L > pixel count, and always-zero intervals ------------------------------------------
  {
    const int L = 32;
    const std::size_t n = 5;
    std::vector<float> att(n * L, 0.0f), col(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int k = 0; k < L; k += 2) // odd intervals always zero
      {
        att[i * L + k] = 0.02f * uf(rng);
      }
      for (int r = 0; r < 3; ++r)
      {
        col[i * 4 + r] = 0.5f * uf(rng);
      }
    }
    ColorModel m;
    ColorModel::FitOptions opt;
    opt.Clusters = 1;
    CHECK(m.Fit(L, { { att.data(), col.data(), 4, n } }, opt, nullptr));
    CHECK(AllFinite(m.Packed()));
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 1; k < L; k += 2)
      {
        CHECK(std::fabs(m.Jacobian(0)[r * L + k]) < 1e-9);
      }
    }
    // Five points in 16 free dimensions: the (ridge) fit interpolates them closely.
    std::vector<float> pred(n * 4);
    m.Predict(att.data(), n, nullptr, pred.data(), nullptr);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (int r = 0; r < 3; ++r)
      {
        CHECK_NEAR(pred[i * 4 + r], col[i * 4 + r], 2e-2);
      }
    }
  }
  // ---- K > distinct distributions ----------------------------------------------------------
  {
    const int L = 4;
    const std::size_t n = 300;
    std::vector<float> att(n * L, 0.0f), col(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i)
    {
      const int g = static_cast<int>(i % 3);
      att[i * L + g] = 0.1f * (g + 1);
      col[i * 4 + g] = 0.2f;
    }
    ColorModel m;
    ColorModel::FitOptions opt;
    opt.Clusters = 10;
    ColorModel::FitReport rep;
    CHECK(m.Fit(L, { { att.data(), col.data(), 4, n } }, opt, &rep));
    CHECK(rep.Clusters == 3);
    CHECK(AllFinite(m.Packed()));
  }
  // ---- empty clusters during k-means: re-seeded, never NaN ---------------------------------
  {
    // Two tight clumps and a sparse line of points: with many clusters some seeds lose every
    // point after the first update.
    const int dim = 2;
    std::vector<float> pts;
    for (int i = 0; i < 200; ++i)
    {
      pts.push_back(0.0f + 0.001f * uf(rng));
      pts.push_back(0.0f + 0.001f * uf(rng));
      pts.push_back(1.0f + 0.001f * uf(rng));
      pts.push_back(1.0f + 0.001f * uf(rng));
    }
    for (int i = 0; i < 6; ++i)
    {
      pts.push_back(0.45f + 0.02f * i);
      pts.push_back(0.5f);
    }
    int reseededTotal = 0;
    for (std::uint32_t seed = 1; seed <= 100; ++seed)
    {
      KMeans km;
      km.Seed = seed;
      KMeans::Result r = km.Run(pts.data(), pts.size() / dim, dim, 12);
      reseededTotal += r.Reseeded;
      CHECK(AllFinite(r.Centroids));
      CHECK(static_cast<int>(r.Counts.size()) == r.K);
      for (long long c : r.Counts)
      {
        CHECK(c > 0);
      }
    }
    std::cout << "empty clusters re-seeded over 100 seeds: " << reseededTotal << std::endl;
    // k-means++ rarely leaves a cluster empty; start from centroids that must: one far from
    // every point and two identical ones (the tie leaves the second empty).
    KMeans km;
    km.InitialCentroids = { 0.0f, 0.0f, 100.0f, 100.0f, 1.0f, 1.0f, 1.0f, 1.0f, 0.5f, 0.5f };
    KMeans::Result r = km.Run(pts.data(), pts.size() / dim, dim, 5);
    std::cout << "forced: re-seeded " << r.Reseeded << ", clusters " << r.K << std::endl;
    CHECK(r.Reseeded >= 2);
    CHECK(r.K == 5);
    CHECK(AllFinite(r.Centroids));
    for (long long c : r.Counts)
    {
      CHECK(c > 0);
    }
  }
  // ---- background, saturated, clamping -----------------------------------------------------
  {
    const int L = 4;
    const std::size_t n = 400;
    std::vector<float> att(n * L, 0.0f), col(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (i % 4 == 0)
      {
        continue; // background
      }
      const float x = uf(rng);
      att[i * L + 0] = 0.5f * x;
      att[i * L + 1] = 0.5f * (1.0f - x); // saturated: sums to 0.5, then the rest below
      att[i * L + 2] = (i % 4 == 1) ? 0.5f : 0.0f;
      const float A = att[i * L] + att[i * L + 1] + att[i * L + 2];
      col[i * 4 + 0] = 0.9f * att[i * L];
      col[i * 4 + 1] = 0.9f * att[i * L + 1];
      col[i * 4 + 2] = 0.9f * att[i * L + 2];
      col[i * 4 + 3] = A;
    }
    ColorModel m;
    ColorModel::FitOptions opt;
    opt.Clusters = 4;
    ColorModel::FitReport rep;
    CHECK(m.Fit(L, { { att.data(), col.data(), 4, n } }, opt, &rep));
    CHECK(rep.BackgroundPixels == static_cast<long long>(n / 4));
    std::vector<float> pred(n * 4);
    ColorModel::PredictionStats st;
    m.Predict(att.data(), n, nullptr, pred.data(), &st);
    CHECK(st.Background == static_cast<long long>(n / 4));
    for (std::size_t i = 0; i < n; ++i)
    {
      if (i % 4 == 0)
      {
        CHECK(pred[i * 4] == 0.0f && pred[i * 4 + 1] == 0.0f && pred[i * 4 + 2] == 0.0f &&
          pred[i * 4 + 3] == 0.0f);
      }
      else if (i % 4 == 1)
      {
        CHECK_NEAR(pred[i * 4 + 3], 1.0, 1e-6);
        for (int r = 0; r < 3; ++r)
        {
          CHECK_NEAR(pred[i * 4 + r], col[i * 4 + r], 1e-3);
        }
      }
    }
    CHECK(st.Clamped == 0);
    // Far outside the training data the linear model extrapolates past 1: clamped, counted.
    std::vector<float> far(L, 0.0f);
    far[0] = 1.0f;
    std::vector<float> farMany(10 * L);
    for (int i = 0; i < 10; ++i)
    {
      std::copy(far.begin(), far.end(), farMany.begin() + i * L);
    }
    AttenuationPropagation boost;
    boost.SetRatios({ 40.0, 1.0, 1.0, 1.0 }, { 40.0, 1.0, 1.0, 1.0 });
    boost.SetMethod(PropagationMethod::Linear);
    std::vector<float> small(10 * L, 0.0f);
    for (int i = 0; i < 10; ++i)
    {
      small[i * L] = 0.02f + 0.002f * i;
      small[i * L + 1] = 0.001f;
    }
    // Make a model whose slope pushes colour above 1 for large a_0.
    std::vector<float> packed(4 * L + 3, 0.0f);
    packed[L + 0] = 0.5f;
    packed[L + 3 + 0] = 3.0f; // dR/da_0
    packed[L + 3 + L + 0] = -3.0f; // dG/da_0
    ColorModel steep;
    CHECK(steep.SetPacked(L, 1, packed));
    std::vector<float> out(10 * 4);
    steep.Predict(small.data(), 10, &boost, out.data(), &st);
    CHECK(st.Clamped == 10);
    CHECK_NEAR(st.ClampedFraction(), 1.0, 1e-12);
    for (int i = 0; i < 10; ++i)
    {
      CHECK(out[i * 4] == 1.0f && out[i * 4 + 1] == 0.0f);
    }
  }
  // ---- bad training colours ----------------------------------------------------------------
  {
    const int L = 2;
    std::vector<float> att = { 0.1f, 0.2f, 0.3f, 0.1f }, col = { 0.1f, 0.1f, 0.1f, 0.3f, 0.2f, 1.5f, 0.1f, 0.4f };
    ColorModel m;
    ColorModel::FitReport rep;
    CHECK(!m.Fit(L, { { att.data(), col.data(), 4, 2 } }, ColorModel::FitOptions(), &rep));
    std::cout << "error: " << rep.Error << std::endl;
    CHECK(rep.Error.find("outside [0, 1]") != std::string::npos);
    col[5] = std::numeric_limits<float>::quiet_NaN();
    CHECK(!m.Fit(L, { { att.data(), col.data(), 4, 2 } }, ColorModel::FitOptions(), &rep));
    CHECK(rep.Error.find("nan") != std::string::npos || rep.Error.find("NaN") != std::string::npos);
    std::vector<float> zeros(4, 0.0f);
    CHECK(!m.Fit(L, { { zeros.data(), col.data(), 4, 2 } }, ColorModel::FitOptions(), &rep));
    CHECK(!m.Fit(L, {}, ColorModel::FitOptions(), &rep) && !rep.Error.empty());
  }
  return testing::Finish("TestCoreColorModelHardCases");
}
