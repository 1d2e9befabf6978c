/**
 * AttenuationPropagation: all methods are the identity when the map does not change; the
 * layered form is exact for nested layers and the mixed form exact for a well-mixed medium
 * (closed forms computed independently here); guards at A = 0, A = 1 (saturation) and a_k = 0;
 * ratios from tables (constant maps give the exact extinction ratio); an interval transparent
 * in the old map is flagged unknown; bad tables are refused with an error.
 */
#include "AttenuationPropagation.h"
#include "TestHelpers.h"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace proxyimages;

int main()
{
  const int L = 6;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // ---- identity --------------------------------------------------------------------------
  {
    AttenuationPropagation p;
    p.SetRatios(std::vector<double>(L, 1.0), std::vector<double>(L, 1.0));
    CHECK(p.IsIdentity());
    float a[L] = { 0.1f, 0.05f, 0.0f, 0.3f, 0.2f, 0.1f }, out[L];
    for (auto m : { PropagationMethod::Linear, PropagationMethod::Layered, PropagationMethod::Mixed })
    {
      p.SetMethod(m);
      p.Propagate(a, out);
      for (int k = 0; k < L; ++k)
      {
        CHECK_NEAR(out[k], a[k], 2e-6);
      }
    }
  }
  // ---- layered: exact for nested layers in index order -------------------------------------
  for (int trial = 0; trial < 20; ++trial)
  {
    double b[L], s[L];
    for (int k = 0; k < L; ++k)
    {
      b[k] = (k % 3 == 2) ? 0.0 : 0.6 * u(rng);
      s[k] = 3.0 * u(rng);
    }
    float a[L], out[L];
    double T = 1.0, Tn = 1.0, expect[L];
    for (int k = 0; k < L; ++k)
    {
      a[k] = static_cast<float>(b[k] * T);
      T *= 1.0 - b[k];
      const double bn = 1.0 - std::pow(1.0 - b[k], s[k]);
      expect[k] = bn * Tn;
      Tn *= 1.0 - bn;
    }
    AttenuationPropagation p;
    p.SetRatios(std::vector<double>(s, s + L), std::vector<double>(L, 1.0));
    p.SetMethod(PropagationMethod::Layered);
    p.Propagate(a, out);
    for (int k = 0; k < L; ++k)
    {
      CHECK_NEAR(out[k], expect[k], 2e-6);
    }
    // Descending order: the same layers reversed.
    float ar[L], outr[L];
    for (int k = 0; k < L; ++k)
    {
      ar[L - 1 - k] = a[k];
    }
    std::vector<double> sr(L);
    for (int k = 0; k < L; ++k)
    {
      sr[L - 1 - k] = s[k];
    }
    p.SetRatios(sr, std::vector<double>(L, 1.0));
    std::vector<int> order(L);
    for (int k = 0; k < L; ++k)
    {
      order[k] = L - 1 - k;
    }
    p.SetLayerOrder(order);
    p.Propagate(ar, outr);
    for (int k = 0; k < L; ++k)
    {
      CHECK_NEAR(outr[L - 1 - k], expect[k], 2e-6);
    }
  }
  // ---- mixed: exact for a well-mixed medium ------------------------------------------------
  for (int trial = 0; trial < 20; ++trial)
  {
    double tau[L], s[L], sum = 0.0, sumN = 0.0;
    for (int k = 0; k < L; ++k)
    {
      tau[k] = (k == 1) ? 0.0 : 2.0 * u(rng);
      s[k] = 2.5 * u(rng);
      sum += tau[k];
      sumN += s[k] * tau[k];
    }
    float a[L], out[L];
    for (int k = 0; k < L; ++k)
    {
      a[k] = static_cast<float>(tau[k] / sum * (1.0 - std::exp(-sum)));
    }
    AttenuationPropagation p;
    p.SetRatios(std::vector<double>(s, s + L), std::vector<double>(L, 1.0));
    p.SetMethod(PropagationMethod::Mixed);
    p.Propagate(a, out);
    for (int k = 0; k < L; ++k)
    {
      CHECK_NEAR(out[k], s[k] * tau[k] / sumN * (1.0 - std::exp(-sumN)), 5e-6);
    }
  }
  // ---- guards ------------------------------------------------------------------------------
  {
    AttenuationPropagation p;
    p.SetRatios(std::vector<double>(L, 2.0), std::vector<double>(L, 2.0));
    const float zero[L] = { 0, 0, 0, 0, 0, 0 };
    const float saturated[L] = { 0.5f, 0.25f, 0.25f, 0.0f, 0.0f, 0.0f }; // sums to 1
    for (auto m : { PropagationMethod::Linear, PropagationMethod::Layered, PropagationMethod::Mixed })
    {
      p.SetMethod(m);
      float out[L];
      p.Propagate(zero, out);
      for (int k = 0; k < L; ++k)
      {
        CHECK(out[k] == 0.0f);
      }
      p.Propagate(saturated, out);
      double sum = 0.0;
      for (int k = 0; k < L; ++k)
      {
        CHECK(std::isfinite(out[k]) && out[k] >= 0.0f);
        sum += out[k];
      }
      CHECK(sum <= 1.0 + 1e-6);
      CHECK(sum >= 0.999); // a saturated pixel made twice as opaque stays saturated
      CHECK(out[3] == 0.0f && out[4] == 0.0f); // a_k = 0 stays 0
    }
  }
  // ---- ratios from tables ------------------------------------------------------------------
  {
    std::vector<double> edges = { 0.0, 0.25, 0.5, 0.75, 1.0 };
    std::vector<float> oldT(256, 0.1f), newT(256, 0.2f);
    for (int i = 0; i < 64; ++i)
    {
      oldT[i] = 0.0f; // interval 0 transparent in the old map (the first quarter of the table)
    }
    oldT[64] = 0.0f;
    AttenuationPropagation p;
    std::string err;
    CHECK(p.SetMaps(edges, 0.0, 1.0, oldT, newT, &err));
    CHECK(p.UnknownIntervals().size() == 1 && p.UnknownIntervals()[0] == 0);
    // the tables are float: 0.1f and 0.2f, not 0.1 and 0.2
    CHECK_NEAR(p.ExtinctionRatios()[2], std::log(1.0 - 0.2f) / std::log(1.0 - 0.1f), 1e-9);
    CHECK_NEAR(p.OpacityRatios()[3], 2.0, 1e-6);
    CHECK(!p.IsIdentity());
    CHECK(p.SetMaps(edges, 0.0, 1.0, newT, newT, &err));
    CHECK(p.IsIdentity());
    std::vector<float> bad = newT;
    bad[10] = std::numeric_limits<float>::quiet_NaN();
    CHECK(!p.SetMaps(edges, 0.0, 1.0, oldT, bad, &err) && !err.empty());
    CHECK(!p.SetMaps({ 0.0, 0.5, 0.4 }, 0.0, 1.0, oldT, newT, &err));
    CHECK(!p.SetMaps(edges, 1.0, 1.0, oldT, newT, &err));
  }
  return testing::Finish("TestCoreColorModelPropagation");
}
