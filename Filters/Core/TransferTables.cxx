#include "TransferTables.h"

#include <algorithm>
#include <cmath>

namespace proxyimages
{

void TransferTables::Set(double lo, double hi, const std::vector<float>& opacity,
  const std::vector<float>& rgb, double unitDistance, double sampleDistance)
{
  this->Lo_ = lo;
  this->Hi_ = hi;
  this->UnitDistance = unitDistance;
  const std::size_t n = std::max<std::size_t>(2, opacity.size());
  this->Opacity_.assign(n, 0.0f);
  this->Alpha_.assign(n, 0.0f);
  this->Rgb_.assign(3 * n, 0.0f);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float a = i < opacity.size() ? opacity[i] : (opacity.empty() ? 0.0f : opacity.back());
    const float clamped = std::isfinite(a) ? std::min(1.0f, std::max(0.0f, a)) : 0.0f;
    this->Opacity_[i] = clamped;
    this->Alpha_[i] = static_cast<float>(
      1.0 - std::pow(1.0 - static_cast<double>(clamped), sampleDistance / unitDistance));
    for (int c = 0; c < 3; ++c)
    {
      const std::size_t j = 3 * std::min(i, rgb.size() / 3 - (rgb.size() >= 3 ? 1 : 0)) + c;
      const float v = j < rgb.size() ? rgb[j] : 1.0f;
      this->Rgb_[3 * i + c] = std::isfinite(v) ? std::min(1.0f, std::max(0.0f, v)) : 0.0f;
    }
  }
  this->Scale = (hi > lo) ? (n - 1) / (hi - lo) : 0.0;
  this->NonZero_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const bool visible = this->Opacity_[i] != 0.0f || this->Alpha_[i] != 0.0f;
    this->NonZero_[i + 1] = this->NonZero_[i] + (visible ? 1 : 0);
  }
  // Pre-integration tables (see the class comment): tau at the entries, and its integrals.
  this->Tau_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double a = this->Opacity_[i];
    this->Tau_[i] = a >= 1.0 ? TauMax : std::min(TauMax, -std::log1p(-a));
  }
  this->TauCum_.assign(n, 0.0);
  this->ColorTauCum_.assign(3 * n, 0.0);
  const double h = this->Scale > 0.0 ? 1.0 / this->Scale : 0.0;
  this->Step = h;
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const double t0 = this->Tau_[i], dt = this->Tau_[i + 1] - t0;
    this->TauCum_[i + 1] = this->TauCum_[i] + h * (t0 + 0.5 * dt);
    for (int c = 0; c < 3; ++c)
    {
      const double c0 = this->Rgb_[3 * i + c], dc = this->Rgb_[3 * (i + 1) + c] - c0;
      this->ColorTauCum_[3 * (i + 1) + c] =
        this->ColorTauCum_[3 * i + c] + h * (c0 * t0 + 0.5 * (c0 * dt + t0 * dc) + dc * dt / 3.0);
    }
  }
}

int TransferTables::Cell(double s, double& f) const
{
  const double x = (s - this->Lo_) * this->Scale;
  const int last = static_cast<int>(this->Opacity_.size()) - 1;
  f = 0.0;
  if (!(x > 0.0))
  {
    return -1;
  }
  if (x >= last)
  {
    return last;
  }
  const int i = static_cast<int>(x);
  f = x - i;
  return i;
}

double TransferTables::Tau(double s) const
{
  double f;
  const int i = this->Cell(s, f);
  if (i < 0)
  {
    return this->Tau_.front();
  }
  if (i >= this->Size() - 1)
  {
    return this->Tau_.back();
  }
  return this->Tau_[i] + f * (this->Tau_[i + 1] - this->Tau_[i]);
}

double TransferTables::TauIntegral(double s) const
{
  double f;
  const int i = this->Cell(s, f);
  if (i < 0)
  {
    return (s - this->Lo_) * this->Tau_.front();
  }
  if (i >= this->Size() - 1)
  {
    return this->TauCum_.back() + (s - this->Hi_) * this->Tau_.back();
  }
  const double t0 = this->Tau_[i], dt = this->Tau_[i + 1] - t0;
  return this->TauCum_[i] + f * (t0 + 0.5 * f * dt) * this->Step;
}

void TransferTables::ColorTauIntegral(double s, double out[3]) const
{
  double f;
  const int i = this->Cell(s, f);
  const int last = this->Size() - 1;
  if (i < 0 || i >= last)
  {
    const int e = i < 0 ? 0 : last;
    const double dx = i < 0 ? s - this->Lo_ : s - this->Hi_;
    for (int c = 0; c < 3; ++c)
    {
      out[c] = this->ColorTauCum_[3 * e + c] + dx * this->Rgb_[3 * e + c] * this->Tau_[e];
    }
    return;
  }
  const double t0 = this->Tau_[i], dt = this->Tau_[i + 1] - t0;
  for (int c = 0; c < 3; ++c)
  {
    const double c0 = this->Rgb_[3 * i + c], dc = this->Rgb_[3 * (i + 1) + c] - c0;
    out[c] = this->ColorTauCum_[3 * i + c] +
      f * (c0 * t0 + f * (0.5 * (c0 * dt + t0 * dc) + f * dc * dt * (1.0 / 3.0))) * this->Step;
  }
}

bool TransferTables::IsTransparent(double lo, double hi) const
{
  if (!(lo <= hi))
  {
    return false;
  }
  // Lerp touches entries floor(x) and floor(x) + 1 (clamped); one more on each side for rounding.
  const int last = static_cast<int>(this->Opacity_.size()) - 1;
  auto index = [&](double s) {
    const double x = (s - this->Lo_) * this->Scale;
    if (!(x > 0.0))
    {
      return 0;
    }
    return x >= last ? last : static_cast<int>(x);
  };
  const int i0 = std::max(0, index(lo) - 1);
  const int i1 = std::min(last, index(hi) + 2);
  return this->NonZero_[i1 + 1] - this->NonZero_[i0] == 0;
}

double TransferTables::Alpha(double s, double length) const
{
  const double a = this->Opacity(s);
  if (a >= 1.0)
  {
    return 1.0;
  }
  return 1.0 - std::pow(1.0 - a, length / this->UnitDistance);
}

void TransferTables::Color(double s, float rgb[3]) const
{
  double x = (s - this->Lo_) * this->Scale;
  const int last = static_cast<int>(this->Opacity_.size()) - 1;
  int i = 0;
  float f = 0.0f;
  if (x >= last)
  {
    i = last - 1;
    f = 1.0f;
  }
  else if (x > 0.0)
  {
    i = static_cast<int>(x);
    f = static_cast<float>(x - i);
  }
  const float* a = &this->Rgb_[3 * i];
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = a[c] + f * (a[c + 3] - a[c]);
  }
}

} // namespace proxyimages
