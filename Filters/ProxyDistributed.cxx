#include "ProxyDistributed.h"

#include "vtkCommunicator.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace proxyimages
{

bool IsDistributedRequest(vtkMultiProcessController* controller, int numberOfPieces)
{
  return controller && controller->GetNumberOfProcesses() > 1 &&
    numberOfPieces == controller->GetNumberOfProcesses();
}

namespace
{
constexpr int InfoLength = 29;

void BoxToDoubles(const CellBox& b, double* v)
{
  for (int a = 0; a < 3; ++a)
  {
    v[a] = b.Lo[a];
    v[3 + a] = b.Hi[a];
  }
}

CellBox BoxFromDoubles(const double* v)
{
  CellBox b;
  for (int a = 0; a < 3; ++a)
  {
    b.Lo[a] = static_cast<int>(v[a]);
    b.Hi[a] = static_cast<int>(v[3 + a]);
  }
  return b;
}

/// Owned point index range of `dv.Mine` inside the local extent, per axis [lo, hi] (global
/// indices); false when empty. A point on a box's upper face belongs to the next box, except on
/// the whole volume's upper face.
bool OwnedPointRange(const DistributedVolume& dv, const int localExtent[6], int lo[3], int hi[3])
{
  if (dv.Mine.IsEmpty())
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const int top = dv.Mine.Hi[a] >= dv.Whole.Hi[a] ? dv.Mine.Hi[a] : dv.Mine.Hi[a] - 1;
    lo[a] = std::max(dv.Mine.Lo[a], localExtent[2 * a]);
    hi[a] = std::min(top, localExtent[2 * a + 1]);
    if (hi[a] < lo[a])
    {
      return false;
    }
  }
  return true;
}

template <typename F>
void ForOwnedPoints(const DistributedVolume& dv, const float* values, const int e[6], F&& f)
{
  int lo[3], hi[3];
  if (!values || !OwnedPointRange(dv, e, lo, hi))
  {
    return;
  }
  const long long nx = e[1] - e[0] + 1, ny = e[3] - e[2] + 1;
  for (int k = lo[2]; k <= hi[2]; ++k)
  {
    for (int j = lo[1]; j <= hi[1]; ++j)
    {
      const float* row = values + ((k - e[4]) * ny + (j - e[2])) * nx - e[0];
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        f(row[i]);
      }
    }
  }
}
}

bool AgreeOnPieces(vtkMultiProcessController* controller, vtkImageData* input, bool localOk,
  double sampleDistance, DistributedVolume& dv, std::string& why)
{
  dv = DistributedVolume();
  dv.Rank = controller->GetLocalProcessId();
  dv.Size = controller->GetNumberOfProcesses();
  const int N = dv.Size;

  double mine[InfoLength] = { 0.0 };
  mine[1] = localOk ? 1.0 : 0.0;
  int e[6] = { 0, -1, 0, -1, 0, -1 };
  if (input)
  {
    input->GetExtent(e);
  }
  const bool hasCells = input && input->GetNumberOfPoints() > 0 && e[1] > e[0] && e[3] > e[2] &&
    e[5] > e[4];
  if (hasCells && localOk)
  {
    mine[0] = 1.0;
    const CellBox full = CellBox::FromPointExtent(e);
    CellBox nonGhost = full;
    if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
    {
      const int nx = e[1] - e[0], ny = e[3] - e[2], nz = e[5] - e[4];
      int lo[3] = { std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
        std::numeric_limits<int>::max() };
      int hi[3] = { std::numeric_limits<int>::min(), std::numeric_limits<int>::min(),
        std::numeric_limits<int>::min() };
      const unsigned char* g = ghosts->GetPointer(0);
      const bool sized = ghosts->GetNumberOfTuples() == static_cast<vtkIdType>(nx) * ny * nz;
      for (int k = 0; sized && k < nz; ++k)
      {
        for (int j = 0; j < ny; ++j)
        {
          for (int i = 0; i < nx; ++i)
          {
            if (g[(static_cast<vtkIdType>(k) * ny + j) * nx + i] & vtkDataSetAttributes::DUPLICATECELL)
            {
              continue;
            }
            const int c[3] = { i, j, k };
            for (int a = 0; a < 3; ++a)
            {
              lo[a] = std::min(lo[a], c[a]);
              hi[a] = std::max(hi[a], c[a]);
            }
          }
        }
      }
      if (sized)
      {
        for (int a = 0; a < 3; ++a)
        {
          nonGhost.Lo[a] = hi[a] >= lo[a] ? e[2 * a] + lo[a] : 0;
          nonGhost.Hi[a] = hi[a] >= lo[a] ? e[2 * a] + hi[a] + 1 : 0;
        }
      }
    }
    BoxToDoubles(nonGhost, mine + 2);
    BoxToDoubles(full, mine + 8);
    input->GetSpacing(mine + 14);
    input->GetOrigin(mine + 17);
    vtkMatrix3x3* m = input->GetDirectionMatrix();
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        mine[20 + 3 * r + c] = m ? m->GetElement(r, c) : (r == c ? 1.0 : 0.0);
      }
    }
  }
  std::vector<double> all(static_cast<std::size_t>(InfoLength) * N);
  controller->AllGather(mine, all.data(), InfoLength);

  int reference = -1;
  for (int r = 0; r < N; ++r)
  {
    const double* v = all.data() + InfoLength * r;
    if (v[1] == 0.0)
    {
      std::ostringstream s;
      s << "rank " << r << " could not use its piece of the volume (see its error)";
      why = s.str();
      return false;
    }
    if (v[0] != 0.0 && reference < 0)
    {
      reference = r;
    }
  }
  if (reference < 0)
  {
    why = "no rank holds any cell of the input volume (it is empty, or thinner than 2 points "
          "along an axis)";
    return false;
  }
  const double* ref = all.data() + InfoLength * reference;
  std::copy(ref + 14, ref + 17, dv.Spacing);
  std::copy(ref + 17, ref + 20, dv.Origin);
  std::copy(ref + 20, ref + 29, dv.Direction);
  double scale = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    scale = std::max(scale, std::fabs(dv.Spacing[a]) + std::fabs(dv.Origin[a]));
  }
  std::vector<CellBox> nonGhost(N), full(N);
  bool first = true;
  for (int r = 0; r < N; ++r)
  {
    const double* v = all.data() + InfoLength * r;
    if (v[0] == 0.0)
    {
      continue;
    }
    for (int i = 14; i < 29; ++i)
    {
      const double tol = 1e-9 * (i < 20 ? std::max(scale, 1.0) : 1.0);
      if (!(std::fabs(v[i] - ref[i]) <= tol))
      {
        std::ostringstream s;
        s << "the pieces of ranks " << reference << " and " << r
          << " are not parts of one image (their spacing, origin or direction differ)";
        why = s.str();
        return false;
      }
    }
    nonGhost[r] = BoxFromDoubles(v + 2);
    full[r] = BoxFromDoubles(v + 8);
    for (int a = 0; a < 3; ++a)
    {
      dv.Whole.Lo[a] = first ? full[r].Lo[a] : std::min(dv.Whole.Lo[a], full[r].Lo[a]);
      dv.Whole.Hi[a] = first ? full[r].Hi[a] : std::max(dv.Whole.Hi[a], full[r].Hi[a]);
    }
    first = false;
  }
  for (int a = 0; a < 3; ++a)
  {
    dv.WholeExtent[2 * a] = dv.Whole.Lo[a];
    dv.WholeExtent[2 * a + 1] = dv.Whole.Hi[a];
  }
  if (!ResolveOwnership(nonGhost, full, dv.Whole, dv.Owned, &why))
  {
    std::ostringstream s;
    s << why << "; cells [lo, hi) per rank, non-ghost / all:";
    for (int r = 0; r < N; ++r)
    {
      s << " rank " << r << " ";
      for (const CellBox* b : { &nonGhost[r], &full[r] })
      {
        s << "[" << b->Lo[0] << "," << b->Hi[0] << ")x[" << b->Lo[1] << "," << b->Hi[1] << ")x["
          << b->Lo[2] << "," << b->Hi[2] << ")" << (b == &nonGhost[r] ? " / " : "");
      }
    }
    why = s.str();
    return false;
  }
  dv.Mine = dv.Owned[dv.Rank];
  const double minSpacing = std::min(
    std::fabs(dv.Spacing[0]), std::min(std::fabs(dv.Spacing[1]), std::fabs(dv.Spacing[2])));
  const double ds = EffectiveSampleDistance(sampleDistance, dv.Spacing);
  dv.GhostLevels = GhostLevelsForSampling(ds, minSpacing);
  for (int r = 0; r < N; ++r)
  {
    if (!HasGhostLayers(dv.Owned[r], full[r], dv.Whole, dv.GhostLevels))
    {
      std::ostringstream s;
      s << "the piece of rank " << r << " has fewer than the " << dv.GhostLevels
        << " ghost layer(s) that sample distance " << ds << " needs around the cells it owns "
        << "(the input does not honour ghost-level requests)";
      why = s.str();
      return false;
    }
  }
  return true;
}

void ReduceOwnedStatistics(vtkMultiProcessController* controller, const float* values,
  const int localExtent[6], DistributedVolume& dv)
{
  double counts[2] = { 0.0, 0.0 }; // points, non-finite
  double range[2] = { std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };
  ForOwnedPoints(dv, values, localExtent, [&](float v) {
    counts[0] += 1.0;
    if (!std::isfinite(v))
    {
      counts[1] += 1.0;
      return;
    }
    range[0] = std::min(range[0], static_cast<double>(v));
    range[1] = std::max(range[1], static_cast<double>(v));
  });
  double gcounts[2], gmin, gmax;
  controller->AllReduce(counts, gcounts, 2, vtkCommunicator::SUM_OP);
  controller->AllReduce(range, &gmin, 1, vtkCommunicator::MIN_OP);
  controller->AllReduce(range + 1, &gmax, 1, vtkCommunicator::MAX_OP);
  dv.Points = static_cast<long long>(gcounts[0]);
  dv.NonFinite = static_cast<long long>(gcounts[1]);
  dv.Range[0] = gmin;
  dv.Range[1] = gmax;
}

void ReduceHistogram(vtkMultiProcessController* controller, const float* values,
  const int localExtent[6], const DistributedVolume& dv, IntervalBinning::Histogram& histogram)
{
  ForOwnedPoints(dv, values, localExtent, [&](float v) { histogram.Add(v); });
  std::vector<double> sums(histogram.Counts.size() + 1);
  std::vector<double> local(histogram.Counts);
  local.push_back(histogram.Total);
  controller->AllReduce(local.data(), sums.data(), static_cast<vtkIdType>(local.size()),
    vtkCommunicator::SUM_OP);
  double gmin, gmax;
  controller->AllReduce(&histogram.Min, &gmin, 1, vtkCommunicator::MIN_OP);
  controller->AllReduce(&histogram.Max, &gmax, 1, vtkCommunicator::MAX_OP);
  histogram.Total = sums.back();
  sums.pop_back();
  histogram.Counts = sums;
  histogram.Min = gmin;
  histogram.Max = gmax;
}

bool GatherPartialImages(vtkMultiProcessController* controller, const PartialProxyImage& mine,
  const ProxyLayout& layout, std::size_t numberOfPixels, std::vector<PartialProxyImage>& all,
  std::vector<double>& bytesPerRank, std::string& why)
{
  const int N = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  std::vector<char> bytes;
  mine.Serialize(layout, bytes);
  const double length = static_cast<double>(bytes.size());
  bytesPerRank.assign(N, 0.0);
  controller->AllGather(&length, bytesPerRank.data(), 1);
  std::vector<vtkIdType> lengths(N), offsets(N);
  vtkIdType total = 0;
  for (int r = 0; r < N; ++r)
  {
    lengths[r] = static_cast<vtkIdType>(bytesPerRank[r]);
    offsets[r] = total;
    total += lengths[r];
  }
  std::vector<char> received(rank == 0 ? static_cast<std::size_t>(std::max<vtkIdType>(total, 1)) : 1);
  controller->GatherV(bytes.data(), received.data(), static_cast<vtkIdType>(bytes.size()),
    lengths.data(), offsets.data(), 0);
  int ok = 1;
  all.clear();
  if (rank == 0)
  {
    all.resize(N);
    for (int r = 0; r < N && ok; ++r)
    {
      std::string reason;
      if (!all[r].Deserialize(layout, received.data() + offsets[r],
            static_cast<std::size_t>(lengths[r]), numberOfPixels, &reason))
      {
        std::ostringstream s;
        s << "the partial proxy image of rank " << r << " is unreadable: " << reason;
        why = s.str();
        ok = 0;
      }
    }
  }
  controller->Broadcast(&ok, 1, 0);
  if (!ok && rank != 0)
  {
    why = "rank 0 could not read the partial proxy images (see its error)";
  }
  return ok != 0;
}

} // namespace proxyimages
