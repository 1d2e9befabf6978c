/**
 * ColorModel's residual form (a correction to the interval-colour rebuild, shrunk towards the
 * global fit) and the issue-12 hard cases, on synthetic data with known answers:
 *  - colours that follow the rebuild exactly (c = B a) with two intervals transparent in every
 *    training image: the residual form predicts B a on unseen distributions that use those
 *    intervals (1e-4), the paper's form cannot (its slope there is 0);
 *  - colours with per-group deviations: on the training pixels the residual form is never worse
 *    than the rebuild (least squares contains the rebuild), and is better;
 *  - shrinkage: a huge Shrinkage gives every cluster the global slope; 0 gives the unshrunk fit;
 *  - training images identical to each other; K larger than the distinct distributions (empty
 *    clusters take the global slope); a new map all zero (prediction exactly 0); a map opaque
 *    everywhere (finite, alpha <= 1, colours in [0, 1]);
 *  - held-out validation of K (a candidate, finite PSNRs; one image: a clear error);
 *  - bad options: base colours of the wrong size or not finite, negative Shrinkage.
 */
#include "AttenuationPropagation.h"
#include "ColorModel.h"
#include "TestHelpers.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace proxyimages;

namespace
{
const int L = 8;

struct Data
{
  std::vector<float> Att, Col;
  std::size_t N = 0;
};

/// n pixels in 3 groups; intervals >= `used` are zero; colour = B a + deviation(group) * amount.
Data MakeData(std::size_t n, int used, const std::vector<float>& B, double deviation, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Data d;
  d.N = n;
  d.Att.assign(n * L, 0.0f);
  d.Col.assign(n * 4, 0.0f);
  for (std::size_t i = 0; i < n; ++i)
  {
    const int g = static_cast<int>(i % 3);
    double A = 0.0;
    for (int k = 0; k < used; ++k)
    {
      const double centre = (k % 3 == g) ? 0.15 : 0.03;
      const double v = centre * (0.6 + 0.8 * u(rng));
      d.Att[i * L + k] = static_cast<float>(v);
      A += v;
    }
    for (int r = 0; r < 3; ++r)
    {
      double c = 0.0;
      for (int k = 0; k < L; ++k)
      {
        c += d.Att[i * L + k] * B[3 * k + r];
      }
      // A smooth, group-dependent deviation from the rebuild (within-interval colour shifts).
      c += deviation * (g + 1) * 0.1 * A * A * (r == g ? 1.0 : -0.5);
      d.Col[i * 4 + r] = static_cast<float>(std::min(1.0, std::max(0.0, c)));
    }
    d.Col[i * 4 + 3] = static_cast<float>(A);
  }
  return d;
}

double SSE(const std::vector<float>& rgba, const Data& d)
{
  double s = 0.0;
  for (std::size_t i = 0; i < d.N; ++i)
  {
    for (int r = 0; r < 3; ++r)
    {
      const double e = rgba[4 * i + r] - d.Col[4 * i + r];
      s += e * e;
    }
  }
  return s;
}

std::vector<float> Rebuild(const Data& d, const std::vector<float>& B)
{
  std::vector<float> out(4 * d.N, 0.0f);
  for (std::size_t i = 0; i < d.N; ++i)
  {
    for (int r = 0; r < 3; ++r)
    {
      double c = 0.0;
      for (int k = 0; k < L; ++k)
      {
        c += d.Att[i * L + k] * B[3 * k + r];
      }
      out[4 * i + r] = static_cast<float>(std::min(1.0, std::max(0.0, c)));
    }
  }
  return out;
}

bool AllFinite(const std::vector<float>& v)
{
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

ColorModel::FitOptions Residual(const std::vector<float>& B, int K, double shrinkage)
{
  ColorModel::FitOptions o;
  o.Clusters = K;
  o.ModelForm = ColorModel::Form::Residual;
  o.BaseColors = B;
  o.Shrinkage = shrinkage;
  return o;
}
}

int main()
{
  std::vector<float> B(3 * L);
  {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.05, 0.95);
    for (float& b : B)
    {
      b = static_cast<float>(u(rng));
    }
  }

  // ---- Physics-exact colours, two intervals transparent in every training image ------------
  {
    const Data train = MakeData(3000, L - 2, B, 0.0, 1);
    const Data unseen = MakeData(500, L, B, 0.0, 2); // uses intervals 6 and 7 too
    ColorModel res, paper;
    ColorModel::FitReport rep;
    CHECK(res.Fit(L, { { train.Att.data(), train.Col.data(), 4, train.N } }, Residual(B, 8, 0.2), &rep));
    ColorModel::FitOptions po;
    po.Clusters = 8;
    CHECK(paper.Fit(L, { { train.Att.data(), train.Col.data(), 4, train.N } }, po, nullptr));
    std::vector<float> pr(4 * unseen.N), pp(4 * unseen.N);
    res.Predict(unseen.Att.data(), unseen.N, nullptr, pr.data(), nullptr);
    paper.Predict(unseen.Att.data(), unseen.N, nullptr, pp.data(), nullptr);
    double maxRes = 0.0, maxPaper = 0.0;
    for (std::size_t i = 0; i < unseen.N; ++i)
    {
      for (int r = 0; r < 3; ++r)
      {
        maxRes = std::max(maxRes, static_cast<double>(std::fabs(pr[4 * i + r] - unseen.Col[4 * i + r])));
        maxPaper = std::max(maxPaper, static_cast<double>(std::fabs(pp[4 * i + r] - unseen.Col[4 * i + r])));
      }
    }
    std::cout << "physics-exact colours, unseen intervals: residual max error " << maxRes
              << ", paper " << maxPaper << std::endl;
    CHECK(maxRes < 1e-4);
    CHECK(maxPaper > 1e-2);
    // The fold: every cluster's stored slope over an interval no training pixel used is B_k.
    for (int c = 0; c < res.Clusters(); ++c)
    {
      for (int r = 0; r < 3; ++r)
      {
        CHECK(std::fabs(res.Jacobian(c)[r * L + L - 1] - B[3 * (L - 1) + r]) < 1e-5);
      }
    }
  }

  // ---- Deviations from the rebuild: never worse than it on the training pixels --------------
  {
    const Data train = MakeData(3000, L, B, 1.0, 3);
    const std::vector<float> rebuild = Rebuild(train, B);
    const double sseRebuild = SSE(rebuild, train);
    for (double shrink : { 0.0, 0.2, 5.0 })
    {
      ColorModel m;
      CHECK(m.Fit(L, { { train.Att.data(), train.Col.data(), 4, train.N } }, Residual(B, 6, shrink), nullptr));
      std::vector<float> p(4 * train.N);
      m.Predict(train.Att.data(), train.N, nullptr, p.data(), nullptr);
      const double sse = SSE(p, train);
      std::cout << "shrinkage " << shrink << ": training SSE " << sse << " (rebuild " << sseRebuild << ")"
                << std::endl;
      CHECK(sse <= sseRebuild * (1.0 + 1e-6));
      CHECK(sse < 0.5 * sseRebuild);
    }
  }

  // ---- Huge shrinkage: every cluster takes the global slope --------------------------------
  {
    const Data train = MakeData(3000, L, B, 1.0, 4);
    ColorModel g, big;
    CHECK(g.Fit(L, { { train.Att.data(), train.Col.data(), 4, train.N } }, Residual(B, 1, 0.0), nullptr));
    CHECK(big.Fit(L, { { train.Att.data(), train.Col.data(), 4, train.N } }, Residual(B, 6, 1e6), nullptr));
    double maxDiff = 0.0, maxJ = 0.0;
    for (int c = 0; c < big.Clusters(); ++c)
    {
      for (int j = 0; j < 3 * L; ++j)
      {
        maxDiff = std::max(maxDiff, static_cast<double>(std::fabs(big.Jacobian(c)[j] - g.Jacobian(0)[j])));
        maxJ = std::max(maxJ, static_cast<double>(std::fabs(g.Jacobian(0)[j])));
      }
    }
    std::cout << "shrinkage 1e6: largest slope difference to the global fit " << maxDiff << " (slopes up to "
              << maxJ << ")" << std::endl;
    CHECK(maxDiff < 1e-3 * std::max(1.0, maxJ));
  }

  // ---- Identical training images; K above the distinct distributions -----------------------
  {
    const Data one = MakeData(600, L, B, 1.0, 5);
    ColorModel a, b;
    const ColorModel::TrainingImage img{ one.Att.data(), one.Col.data(), 4, one.N };
    CHECK(a.Fit(L, { img }, Residual(B, 4, 0.2), nullptr));
    CHECK(b.Fit(L, { img, img, img }, Residual(B, 4, 0.2), nullptr));
    CHECK(AllFinite(b.Packed()));
    std::vector<float> pa(4 * one.N), pb(4 * one.N);
    a.Predict(one.Att.data(), one.N, nullptr, pa.data(), nullptr);
    b.Predict(one.Att.data(), one.N, nullptr, pb.data(), nullptr);
    double d = 0.0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
      d = std::max(d, static_cast<double>(std::fabs(pa[i] - pb[i])));
    }
    // k-means samples a different set from the tripled images, so the clusters differ a little:
    // the fits must be as good (SSE within 10 %), not equal.
    const double sseA = SSE(pa, one), sseB = SSE(pb, one);
    std::cout << "three identical images vs one: max prediction difference " << d << ", SSE " << sseB
              << " vs " << sseA << std::endl;
    CHECK(d < 1e-2);
    CHECK(sseB <= 1.1 * sseA + 1e-9);

    Data few = MakeData(300, L, B, 1.0, 6);
    for (std::size_t i = 0; i < few.N; ++i) // three distinct distributions only
    {
      std::copy(few.Att.begin() + (i % 3) * L, few.Att.begin() + (i % 3 + 1) * L, few.Att.begin() + i * L);
      std::copy(few.Col.begin() + (i % 3) * 4, few.Col.begin() + (i % 3 + 1) * 4, few.Col.begin() + i * 4);
    }
    ColorModel m;
    ColorModel::FitReport rep;
    CHECK(m.Fit(L, { { few.Att.data(), few.Col.data(), 4, few.N } }, Residual(B, 24, 0.2), &rep));
    std::cout << "K = 24 on 3 distinct distributions: " << rep.Clusters << " clusters" << std::endl;
    CHECK(rep.Clusters >= 1 && rep.Clusters <= 3);
    CHECK(AllFinite(m.Packed()));
    std::vector<float> p(4 * few.N);
    m.Predict(few.Att.data(), few.N, nullptr, p.data(), nullptr);
    CHECK(AllFinite(p));
    CHECK(SSE(p, few) < 1e-6 * few.N);
  }

  // ---- A new map all zero; a map opaque everywhere -------------------------------------------
  {
    const Data train = MakeData(2000, L, B, 1.0, 7);
    ColorModel m;
    CHECK(m.Fit(L, { { train.Att.data(), train.Col.data(), 4, train.N } }, Residual(B, 8, 0.2), nullptr));
    std::vector<double> edges(L + 1);
    for (int k = 0; k <= L; ++k)
    {
      edges[k] = k;
    }
    const std::vector<float> old(256, 0.05f), zero(256, 0.0f), opaque(256, 1.0f);
    AttenuationPropagation toZero, toOpaque;
    CHECK(toZero.SetMaps(edges, 0.0, L, old, zero));
    CHECK(toOpaque.SetMaps(edges, 0.0, L, old, opaque));
    std::vector<float> p(4 * train.N);
    ColorModel::PredictionStats st;
    m.Predict(train.Att.data(), train.N, &toZero, p.data(), &st);
    CHECK(std::all_of(p.begin(), p.end(), [](float v) { return v == 0.0f; }));
    CHECK(st.Background == static_cast<long long>(train.N));
    m.Predict(train.Att.data(), train.N, &toOpaque, p.data(), &st);
    CHECK(AllFinite(p));
    bool inRange = true;
    double minAlpha = 1.0;
    for (std::size_t i = 0; i < train.N; ++i)
    {
      for (int r = 0; r < 4; ++r)
      {
        inRange = inRange && p[4 * i + r] >= 0.0f && p[4 * i + r] <= 1.0f;
      }
      minAlpha = std::min(minAlpha, static_cast<double>(p[4 * i + 3]));
    }
    std::cout << "opaque map: smallest predicted alpha " << minAlpha << ", clamped fraction "
              << st.ClampedFraction() << std::endl;
    CHECK(inRange);
    CHECK(minAlpha > 0.99);
  }

  // ---- Held-out validation of K ------------------------------------------------------------
  {
    const Data d0 = MakeData(900, L, B, 1.0, 8), d1 = MakeData(900, L, B, 1.0, 9),
               d2 = MakeData(900, L, B, 1.0, 10);
    const std::vector<ColorModel::TrainingImage> imgs = { { d0.Att.data(), d0.Col.data(), 4, d0.N },
      { d1.Att.data(), d1.Col.data(), 4, d1.N }, { d2.Att.data(), d2.Col.data(), 4, d2.N } };
    std::vector<double> psnr;
    ColorModel::FitReport rep;
    const std::vector<int> cands = { 1, 2, 4, 8 };
    const int k = ColorModel::ValidateClusters(L, imgs, Residual(B, 8, 0.2), cands, &psnr, &rep);
    std::cout << "validated K = " << k << " (held-out PSNR";
    for (double v : psnr)
    {
      std::cout << " " << v;
    }
    std::cout << ")" << std::endl;
    CHECK(std::find(cands.begin(), cands.end(), k) != cands.end());
    CHECK(psnr.size() == cands.size());
    CHECK(std::all_of(psnr.begin(), psnr.end(), [](double v) { return std::isfinite(v) && v > 20.0; }));
    const int best = static_cast<int>(std::max_element(psnr.begin(), psnr.end()) - psnr.begin());
    CHECK(cands[best] == k);
    CHECK(ColorModel::ValidateClusters(L, { imgs[0] }, Residual(B, 8, 0.2), cands, &psnr, &rep) == 0);
    CHECK(!rep.Error.empty());
  }

  // ---- Bad options ---------------------------------------------------------------------------
  {
    const Data d = MakeData(100, L, B, 0.0, 12);
    const ColorModel::TrainingImage img{ d.Att.data(), d.Col.data(), 4, d.N };
    ColorModel m;
    ColorModel::FitReport rep;
    std::vector<float> shortB(B.begin(), B.end() - 1), nanB = B;
    nanB[4] = std::nanf("");
    CHECK(!m.Fit(L, { img }, Residual(shortB, 2, 0.2), &rep) && !rep.Error.empty());
    CHECK(!m.Fit(L, { img }, Residual(nanB, 2, 0.2), &rep) && !rep.Error.empty());
    CHECK(!m.Fit(L, { img }, Residual(B, 2, -1.0), &rep) && !rep.Error.empty());
    std::cout << "bad shrinkage: " << rep.Error << std::endl;
  }
  return testing::Finish("TestCoreColorModelResidual");
}
