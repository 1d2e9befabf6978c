#include "AttenuationPropagation.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{

namespace
{
double Lerp(const std::vector<float>& t, double lo, double hi, double s)
{
  const int last = static_cast<int>(t.size()) - 1;
  const double x = (s - lo) / (hi - lo) * last;
  if (!(x > 0.0))
  {
    return t[0];
  }
  if (x >= last)
  {
    return t[last];
  }
  const int i = static_cast<int>(x);
  const double f = x - i;
  return t[i] + f * (t[i + 1] - t[i]);
}

double Sigma(double o)
{
  o = std::min(std::max(o, 0.0), 1.0 - 1e-7);
  return -std::log1p(-o);
}
}

bool AttenuationPropagation::SetMaps(const std::vector<double>& edges, double lo, double hi,
  const std::vector<float>& oldOpacity, const std::vector<float>& newOpacity, std::string* error)
{
  auto fail = [error](const std::string& m) {
    if (error)
    {
      *error = m;
    }
    return false;
  };
  if (edges.size() < 2)
  {
    return fail("need at least two interval edges");
  }
  if (!(std::isfinite(lo) && std::isfinite(hi) && hi > lo))
  {
    return fail("the opacity table range must be finite with hi > lo");
  }
  if (oldOpacity.size() < 2 || newOpacity.size() < 2)
  {
    return fail("opacity tables need at least two entries");
  }
  for (const auto* t : { &oldOpacity, &newOpacity })
  {
    for (float v : *t)
    {
      if (!std::isfinite(v))
      {
        return fail("opacity table holds a non-finite value");
      }
    }
  }
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    if (!std::isfinite(edges[k]) || (k > 0 && !(edges[k] > edges[k - 1])))
    {
      return fail("interval edges must be finite and strictly increasing");
    }
  }
  const int L = static_cast<int>(edges.size()) - 1;
  this->Extinction.assign(L, 1.0);
  this->OpacityRatio.assign(L, 1.0);
  this->Unknown.clear();
  this->OldTransparent.assign(L, 0);
  const int M = 64; // samples per interval (the tables have 256 entries over the whole range)
  for (int k = 0; k < L; ++k)
  {
    double so = 0.0, sn = 0.0, oo = 0.0, on = 0.0;
    for (int m = 0; m < M; ++m)
    {
      const double s = edges[k] + (edges[k + 1] - edges[k]) * (m + 0.5) / M;
      const double a = std::min(1.0, std::max(0.0, Lerp(oldOpacity, lo, hi, s)));
      const double b = std::min(1.0, std::max(0.0, Lerp(newOpacity, lo, hi, s)));
      so += Sigma(a);
      sn += Sigma(b);
      oo += a;
      on += b;
    }
    if (so > 0.0)
    {
      this->Extinction[k] = sn / so;
      this->OpacityRatio[k] = on / oo;
    }
    else
    {
      this->Extinction[k] = 0.0;
      this->OpacityRatio[k] = 0.0;
      this->OldTransparent[k] = 1;
      if (sn > 0.0)
      {
        this->Unknown.push_back(k);
      }
    }
  }
  return true;
}

void AttenuationPropagation::SetRatios(
  const std::vector<double>& extinction, const std::vector<double>& opacity)
{
  this->Extinction = extinction;
  this->OpacityRatio = opacity;
  this->Unknown.clear();
  this->OldTransparent.assign(extinction.size(), 0);
}

bool AttenuationPropagation::IsIdentity() const
{
  for (std::size_t k = 0; k < this->Extinction.size(); ++k)
  {
    // An interval transparent in the old map has a_k = 0 whatever its ratio: it cannot make
    // the maps differ. A zero ratio where the old map is not transparent (the new map
    // transparent there) is a change like any other.
    if (k < this->OldTransparent.size() && this->OldTransparent[k])
    {
      continue;
    }
    if (this->Extinction[k] != 1.0)
    {
      return false;
    }
    if (this->Method == PropagationMethod::Linear && this->OpacityRatio[k] != 1.0)
    {
      return false;
    }
  }
  return true;
}

void AttenuationPropagation::Propagate(const float* a, float* out) const
{
  const int L = this->Intervals();
  double A = 0.0;
  for (int k = 0; k < L; ++k)
  {
    A += std::max(0.0f, a[k]);
  }
  if (!(A > 0.0))
  {
    std::fill(out, out + L, 0.0f);
    return;
  }
  switch (this->Method)
  {
    case PropagationMethod::Linear:
    {
      double sum = 0.0;
      for (int k = 0; k < L; ++k)
      {
        const double v = std::max(0.0f, a[k]) * this->OpacityRatio[k];
        out[k] = static_cast<float>(v);
        sum += v;
      }
      if (sum > 1.0)
      {
        const double inv = 1.0 / sum;
        for (int k = 0; k < L; ++k)
        {
          out[k] = static_cast<float>(out[k] * inv);
        }
      }
      return;
    }
    case PropagationMethod::Layered:
    {
      double T = 1.0, Tn = 1.0;
      for (int i = 0; i < L; ++i)
      {
        const int k = this->Order.empty() ? i : this->Order[i];
        const double ak = std::max(0.0f, a[k]);
        double b = T > 1e-12 ? ak / T : 1.0;
        b = std::min(1.0, b);
        T = std::max(0.0, T - ak);
        // b' = 1 - (1 - b)^s, with (1 - b) = 0 kept exact for s > 0.
        const double s = this->Extinction[k];
        double bn;
        if (ak <= 0.0 || s <= 0.0)
        {
          bn = 0.0;
        }
        else if (b >= 1.0)
        {
          bn = 1.0;
        }
        else
        {
          bn = -std::expm1(s * std::log1p(-b));
        }
        out[k] = static_cast<float>(bn * Tn);
        Tn *= 1.0 - bn;
      }
      return;
    }
    case PropagationMethod::Mixed:
    default:
    {
      // tau'_k = s_k tau a_k / A, so with S = sum s_k a_k: tau' = tau S / A and
      // a'_k = s_k a_k / S (1 - exp(-tau')). One log, one exp and one division a pixel.
      const double tau = std::min(MaxOpticalDepth, -std::log1p(-std::min(A, 1.0)));
      double S = 0.0;
      for (int k = 0; k < L; ++k)
      {
        S += this->Extinction[k] * std::max(0.0f, a[k]);
      }
      if (!(S > 0.0))
      {
        std::fill(out, out + L, 0.0f);
        return;
      }
      const double f = -std::expm1(-tau * S / A) / S;
      for (int k = 0; k < L; ++k)
      {
        out[k] = static_cast<float>(this->Extinction[k] * std::max(0.0f, a[k]) * f);
      }
      return;
    }
  }
}

} // namespace proxyimages
