#include "ProxyDistributed.h"

#include "ProxyTracer.h"
#include "VolumeSampler.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtentTranslator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnsignedCharArray.h"

#include <cstring>
#include <new>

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

template <typename T, typename F>
void ForOwnedPoints(const DistributedVolume& dv, const T* values, const int e[6], F&& f)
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
      const T* row = values + ((k - e[4]) * ny + (j - e[2])) * nx - e[0];
      for (int i = lo[0]; i <= hi[0]; ++i)
      {
        f(VoxelValue(row[i]));
      }
    }
  }
}
}

namespace
{
constexpr int RedistributeTag = 720701;
constexpr int HeaderLength = 26;

/// Copies the point block `sub` (a point extent inside `e`) of a contiguous array with
/// `elementSize`-byte values laid out over extent `e` (x fastest) into `out`.
void CopyBlock(const char* values, const int e[6], const int sub[6], std::size_t elementSize, char* out)
{
  const long long nx = e[1] - e[0] + 1, ny = e[3] - e[2] + 1;
  const std::size_t row = static_cast<std::size_t>(sub[1] - sub[0] + 1) * elementSize;
  for (int k = sub[4]; k <= sub[5]; ++k)
  {
    for (int j = sub[2]; j <= sub[3]; ++j)
    {
      const long long at = ((k - e[4]) * ny + (j - e[2])) * nx + (sub[0] - e[0]);
      std::memcpy(out, values + at * static_cast<long long>(elementSize), row);
      out += row;
    }
  }
}

long long ExtentPoints(const int e[6])
{
  if (e[1] < e[0] || e[3] < e[2] || e[5] < e[4])
  {
    return 0;
  }
  return static_cast<long long>(e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1);
}

/// The holder's redistribution header (HeaderLength values: ok flag, VTK type of the values as
/// sent, extent, spacing, origin, direction, name length) and the array name; returns the array
/// to send (the scalars, or a float copy when they are not one contiguous block).
vtkSmartPointer<vtkDataArray> PrepareHolderHeader(vtkImageData* input, vtkDataArray* scalars,
  const int e[6], double* header, std::vector<char>& name)
{
  vtkSmartPointer<vtkDataArray> sendArray = scalars;
  header[0] = 1.0;
  if (!scalars->HasStandardMemoryLayout() || scalars->GetDataTypeSize() <= 0)
  {
    auto f = vtkSmartPointer<vtkFloatArray>::New();
    try
    {
      f->DeepCopy(scalars);
    }
    catch (const std::bad_alloc&)
    {
      header[0] = 0.0;
    }
    sendArray = f;
  }
  header[1] = sendArray->GetDataType();
  for (int i = 0; i < 6; ++i)
  {
    header[2 + i] = e[i];
  }
  input->GetSpacing(header + 8);
  input->GetOrigin(header + 11);
  vtkMatrix3x3* m = input->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      header[14 + 3 * r + c] = m ? m->GetElement(r, c) : (r == c ? 1.0 : 0.0);
    }
  }
  const char* n = scalars->GetName() ? scalars->GetName() : "";
  name.assign(n, n + std::strlen(n));
  header[23] = static_cast<double>(name.size());
  return sendArray;
}

/// Allocates this rank's block (`points` values of VTK type `type` over the point extent
/// `ghost`) and its ghost-cell array (cells outside `owned` marked DUPLICATECELL); false when
/// out of memory.
bool AllocateBlock(int type, long long points, const int ghost[6], const int owned[6],
  vtkSmartPointer<vtkDataArray>& block, vtkSmartPointer<vtkUnsignedCharArray>& ghostCells)
{
  block.TakeReference(vtkDataArray::CreateDataArray(type));
  try
  {
    if (!block)
    {
      throw std::bad_alloc();
    }
    block->SetNumberOfComponents(1);
    if (!block->SetNumberOfValues(static_cast<vtkIdType>(points)))
    {
      throw std::bad_alloc();
    }
    ghostCells = vtkSmartPointer<vtkUnsignedCharArray>::New();
    const int cx = ghost[1] - ghost[0], cy = ghost[3] - ghost[2], cz = ghost[5] - ghost[4];
    if (!ghostCells->SetNumberOfValues(static_cast<vtkIdType>(cx) * cy * cz))
    {
      throw std::bad_alloc();
    }
    unsigned char* gc = ghostCells->GetPointer(0);
    for (int k = 0; k < cz; ++k)
    {
      for (int j = 0; j < cy; ++j)
      {
        for (int i = 0; i < cx; ++i)
        {
          const int c[3] = { ghost[0] + i, ghost[2] + j, ghost[4] + k };
          bool isOwned = true;
          for (int a = 0; a < 3; ++a)
          {
            isOwned = isOwned && c[a] >= owned[2 * a] && c[a] < owned[2 * a + 1];
          }
          *gc++ = isOwned ? 0 : vtkDataSetAttributes::DUPLICATECELL;
        }
      }
    }
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  return true;
}

/// The holder: sends every other rank its block (ghostExt: 6 per rank) of `sendArray` (laid out
/// over extent `e`) and copies its own into `block`. A receiver whose buffer could not be made
/// still gets a 1-byte message (it is waiting); returns false then.
bool SendBlocks(vtkMultiProcessController* controller, vtkDataArray* sendArray, const int e[6],
  const std::vector<int>& ghostExt, std::size_t elementSize, vtkDataArray* block)
{
  const int N = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  const char* values = static_cast<const char*>(sendArray->GetVoidPointer(0));
  std::vector<char> buffer;
  bool ok = true;
  for (int r = 0; r < N; ++r)
  {
    const long long n = ExtentPoints(ghostExt.data() + 6 * r);
    if (n == 0)
    {
      continue;
    }
    if (r == rank)
    {
      CopyBlock(values, e, ghostExt.data() + 6 * r, elementSize,
        static_cast<char*>(block->GetVoidPointer(0)));
      continue;
    }
    try
    {
      buffer.resize(static_cast<std::size_t>(n) * elementSize);
    }
    catch (const std::bad_alloc&)
    {
      ok = false;
    }
    if (ok)
    {
      CopyBlock(values, e, ghostExt.data() + 6 * r, elementSize, buffer.data());
      controller->Send(buffer.data(), static_cast<vtkIdType>(buffer.size()), r, RedistributeTag);
    }
    else
    {
      // Still release the receiver (it is waiting): an empty message, then fail everywhere.
      char none = 0;
      controller->Send(&none, 1, r, RedistributeTag);
    }
  }
  return ok;
}
}

int RedistributeSingleHolder(vtkMultiProcessController* controller, vtkImageData* input,
  vtkDataArray* scalars, bool localOk, double sampleDistance, int requestedGhosts,
  vtkImageData* piece, std::vector<double>& bytesReceived, std::string& why)
{
  const int N = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  bytesReceived.assign(N, 0.0);
  int e[6] = { 0, -1, 0, -1, 0, -1 };
  if (input)
  {
    input->GetExtent(e);
  }
  const bool hasCells = localOk && input && scalars && input->GetNumberOfPoints() > 0 &&
    e[1] > e[0] && e[3] > e[2] && e[5] > e[4];
  // 1. Who holds data, and is everyone ok?
  const int mine[2] = { localOk ? 1 : 0, hasCells ? 1 : 0 };
  std::vector<int> all(2 * static_cast<std::size_t>(N));
  controller->AllGather(mine, all.data(), 2);
  int holder = -1, holders = 0;
  for (int r = 0; r < N; ++r)
  {
    if (!all[2 * r])
    {
      return 0; // AgreeOnPieces fails on every rank with this rank's reason
    }
    if (all[2 * r + 1])
    {
      holder = holder < 0 ? r : holder;
      ++holders;
    }
  }
  if (N < 2 || holders != 1)
  {
    return 0;
  }
  // 2. The holder's header: its values as sent, the geometry, the array name.
  vtkSmartPointer<vtkDataArray> sendArray = scalars;
  double header[HeaderLength] = { 0.0 };
  std::vector<char> name;
  if (rank == holder)
  {
    sendArray = PrepareHolderHeader(input, scalars, e, header, name);
  }
  controller->Broadcast(header, HeaderLength, holder);
  if (header[0] == 0.0)
  {
    why = "the rank that holds the volume could not prepare it for redistribution (out of memory)";
    return -1;
  }
  name.resize(static_cast<std::size_t>(header[23]));
  if (!name.empty())
  {
    controller->Broadcast(name.data(), static_cast<vtkIdType>(name.size()), holder);
  }
  const int type = static_cast<int>(header[1]);
  int whole[6];
  for (int i = 0; i < 6; ++i)
  {
    whole[i] = static_cast<int>(header[2 + i]);
  }
  const double* spacing = header + 8;
  const double minSpacing = std::min(
    std::fabs(spacing[0]), std::min(std::fabs(spacing[1]), std::fabs(spacing[2])));
  const int ghosts = std::max(requestedGhosts,
    GhostLevelsForSampling(EffectiveSampleDistance(sampleDistance, spacing), minSpacing));
  // 3. Blocks: the owned point extents split the cells (neighbours share their boundary plane),
  // grown by the ghost layers and clamped to the whole volume.
  std::vector<int> ownedExt(6 * static_cast<std::size_t>(N)), ghostExt(6 * static_cast<std::size_t>(N));
  vtkNew<vtkExtentTranslator> translator;
  for (int r = 0; r < N; ++r)
  {
    int* o = ownedExt.data() + 6 * r;
    int* g = ghostExt.data() + 6 * r;
    if (!translator->PieceToExtentThreadSafe(
          r, N, 0, whole, o, vtkExtentTranslator::BLOCK_MODE, 0))
    {
      const int none[6] = { 0, -1, 0, -1, 0, -1 };
      std::copy(none, none + 6, o);
      std::copy(none, none + 6, g);
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      g[2 * a] = std::max(whole[2 * a], o[2 * a] - ghosts);
      g[2 * a + 1] = std::min(whole[2 * a + 1], o[2 * a + 1] + ghosts);
    }
  }
  // 4. Every rank allocates its block first; nothing is sent unless all could.
  vtkSmartPointer<vtkDataArray> block;
  const int* myGhost = ghostExt.data() + 6 * rank;
  const int* myOwned = ownedExt.data() + 6 * rank;
  const long long myPoints = ExtentPoints(myGhost);
  int ready = 1;
  vtkSmartPointer<vtkUnsignedCharArray> ghostCells;
  if (myPoints > 0)
  {
    ready = AllocateBlock(type, myPoints, myGhost, myOwned, block, ghostCells) ? 1 : 0;
  }
  std::vector<int> readyAll(N);
  controller->AllGather(&ready, readyAll.data(), 1);
  for (int r = 0; r < N; ++r)
  {
    if (!readyAll[r])
    {
      std::ostringstream s;
      s << "rank " << r << " could not allocate its block of the redistributed volume ("
        << ExtentPoints(ghostExt.data() + 6 * r) << " points)";
      why = s.str();
      return -1;
    }
  }
  // 5. The holder sends each rank its block (its own it copies).
  const std::size_t elementSize = static_cast<std::size_t>(block ? block->GetDataTypeSize()
                                                                  : sendArray ? sendArray->GetDataTypeSize() : 1);
  int ok = 1;
  double received = 0.0;
  if (rank == holder)
  {
    ok = SendBlocks(controller, sendArray, e, ghostExt, elementSize, block) ? 1 : 0;
  }
  else if (myPoints > 0)
  {
    // The length is known; a holder that failed sends 1 byte instead (and reports it below).
    const vtkIdType length = static_cast<vtkIdType>(myPoints * static_cast<long long>(elementSize));
    if (!controller->Receive(static_cast<char*>(block->GetVoidPointer(0)), length, holder, RedistributeTag))
    {
      ok = 0;
    }
    received = static_cast<double>(length);
  }
  int okAll = 0;
  controller->AllReduce(&ok, &okAll, 1, vtkCommunicator::MIN_OP);
  controller->AllGather(&received, bytesReceived.data(), 1);
  if (!okAll)
  {
    why = "the volume could not be redistributed from rank " + std::to_string(holder) +
      " (a block could not be sent or received)";
    bytesReceived.assign(N, 0.0);
    return -1;
  }
  // 6. This rank's piece.
  piece->Initialize();
  if (myPoints > 0)
  {
    piece->SetExtent(const_cast<int*>(myGhost));
    piece->SetSpacing(header[8], header[9], header[10]);
    piece->SetOrigin(header[11], header[12], header[13]);
    piece->SetDirectionMatrix(header + 14);
    block->SetName(std::string(name.begin(), name.end()).c_str());
    piece->GetPointData()->SetScalars(block);
    ghostCells->SetName(vtkDataSetAttributes::GhostArrayName());
    piece->GetCellData()->AddArray(ghostCells);
  }
  return 1;
}

// This rank's piece as the gathered record: [0] has cells, [1] ok, [2..7] non-ghost cell box,
// [8..13] full cell box, [14..16] spacing, [17..19] origin, [20..28] direction.
void PackPieceInfo(vtkImageData* input, bool localOk, double mine[InfoLength])
{
  std::fill(mine, mine + InfoLength, 0.0);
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
}

// The first rank whose record says it failed (every rank then gathers the failing ranks' own
// errors, so that rank 0 can quote the reason) or has a non-finite geometry: false with `why`.
// Otherwise `reference` is the first rank with cells (-1: none).
bool CheckPieceInfos(vtkMultiProcessController* controller, const std::vector<double>& all,
  bool localOk, const std::string& localError, int& reference, std::string& why)
{
  const int N = controller->GetNumberOfProcesses();
  reference = -1;
  for (int r = 0; r < N; ++r)
  {
    const double* v = all.data() + InfoLength * r;
    if (v[1] == 0.0)
    {
      // Every rank sees the same failure here, so every rank takes part in this gather: the
      // failing ranks' own errors, so that the reason is known on rank 0 too.
      constexpr int TextLength = 400;
      std::vector<char> text(TextLength, '\0');
      if (!localOk)
      {
        std::copy_n(localError.begin(), std::min<std::size_t>(localError.size(), TextLength - 1),
          text.begin());
      }
      std::vector<char> texts(static_cast<std::size_t>(TextLength) * N, '\0');
      controller->AllGather(text.data(), texts.data(), TextLength);
      std::ostringstream s;
      s << "rank " << r << " could not use its piece of the volume";
      const char* reason = texts.data() + static_cast<std::size_t>(TextLength) * r;
      if (*reason)
      {
        s << ": " << std::string(reason, strnlen(reason, TextLength - 1));
      }
      else
      {
        s << " (see its error)";
      }
      why = s.str();
      return false;
    }
    for (int i = 14; v[0] != 0.0 && i < 29; ++i)
    {
      if (!std::isfinite(v[i]))
      {
        std::ostringstream s;
        s << "the piece of rank " << r << " has a non-finite geometry: spacing " << v[14] << " "
          << v[15] << " " << v[16] << ", origin " << v[17] << " " << v[18] << " " << v[19]
          << " (NaN or infinite bounds)";
        why = s.str();
        return false;
      }
    }
    if (v[0] != 0.0 && reference < 0)
    {
      reference = r;
    }
  }
  return true;
}

bool AgreeOnPieces(vtkMultiProcessController* controller, vtkImageData* input, bool localOk,
  double sampleDistance, DistributedVolume& dv, std::string& why, const std::string& localError)
{
  dv = DistributedVolume();
  dv.Rank = controller->GetLocalProcessId();
  dv.Size = controller->GetNumberOfProcesses();
  const int N = dv.Size;

  double mine[InfoLength];
  PackPieceInfo(input, localOk, mine);
  std::vector<double> all(static_cast<std::size_t>(InfoLength) * N);
  controller->AllGather(mine, all.data(), InfoLength);

  int reference = -1;
  if (!CheckPieceInfos(controller, all, localOk, localError, reference, why))
  {
    return false;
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

namespace
{
/// Calls f(const T* values) with the values in their own VTK scalar type (nothing for null or an
/// unsupported type).
template <typename F>
void DispatchValues(const void* values, int valueType, F&& f)
{
  if (!values)
  {
    return;
  }
  switch (valueType)
  {
    vtkTemplateMacro(f(static_cast<const VTK_TT*>(values)));
    default:
      break;
  }
}
}

void ReduceOwnedStatistics(vtkMultiProcessController* controller, const void* values,
  int valueType, const int localExtent[6], DistributedVolume& dv)
{
  double counts[2] = { 0.0, 0.0 }; // points, non-finite
  double range[2] = { std::numeric_limits<double>::max(), -std::numeric_limits<double>::max() };
  DispatchValues(values, valueType, [&](const auto* typed) {
    ForOwnedPoints(dv, typed, localExtent, [&](float v) {
      counts[0] += 1.0;
      if (!std::isfinite(v))
      {
        counts[1] += 1.0;
        return;
      }
      range[0] = std::min(range[0], static_cast<double>(v));
      range[1] = std::max(range[1], static_cast<double>(v));
    });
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

void ReduceHistogram(vtkMultiProcessController* controller, const void* values, int valueType,
  const int localExtent[6], const DistributedVolume& dv, IntervalBinning::Histogram& histogram)
{
  DispatchValues(values, valueType, [&](const auto* typed) {
    ForOwnedPoints(dv, typed, localExtent, [&](float v) { histogram.Add(v); });
  });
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

void RefineBoundaryCrossings(vtkMultiProcessController* controller,
  const std::vector<BoundaryCrossing>& crossings, const std::vector<double>& isoValues,
  const std::function<int(std::int32_t, double)>& owner,
  const std::function<bool(std::int32_t, double, float&)>& field, std::vector<double>& depth,
  double& bytes, int& rounds)
{
  constexpr int RequestTag = 720702, ReplyTag = 720703;
  const int N = controller->GetNumberOfProcesses();
  const int rank = controller->GetLocalProcessId();
  bytes = 0.0;
  rounds = 0;
  std::vector<CrossingRefinement> work;
  if (rank == 0)
  {
    work.reserve(crossings.size());
    for (const BoundaryCrossing& c : crossings)
    {
      work.emplace_back(isoValues[c.Layer], c.Ta, c.Fa, c.Tb, c.Fb);
    }
  }
  struct Request
  {
    std::int32_t Pixel;
    double T;
  };
  for (;;)
  {
    // Rank 0: who owns each open refinement's next point; its own it samples at once.
    std::vector<std::vector<Request>> requests(N);
    std::vector<std::vector<std::size_t>> which(N);
    std::vector<int> counts(N, 0);
    if (rank == 0)
    {
      for (std::size_t i = 0; i < work.size(); ++i)
      {
        if (work[i].Done())
        {
          continue;
        }
        const int r = std::min(std::max(owner(crossings[i].Pixel, work[i].Point()), 0), N - 1);
        requests[r].push_back(Request{ crossings[i].Pixel, work[i].Point() });
        which[r].push_back(i);
      }
      for (int r = 0; r < N; ++r)
      {
        counts[r] = static_cast<int>(requests[r].size());
      }
    }
    controller->Broadcast(counts.data(), N, 0);
    long long total = 0;
    for (int c : counts)
    {
      total += c;
    }
    if (total == 0)
    {
      break;
    }
    ++rounds;
    for (int r = 1; r < N; ++r)
    {
      bytes += counts[r] * (12.0 + 4.0);
    }
    if (rank == 0)
    {
      for (std::size_t k = 0; k < requests[0].size(); ++k)
      {
        float v = 0.0f;
        const bool ok = field(requests[0][k].Pixel, requests[0][k].T, v);
        work[which[0][k]].Give(ok, v);
      }
      for (int r = 1; r < N; ++r)
      {
        if (!counts[r])
        {
          continue;
        }
        std::vector<char> out(12 * static_cast<std::size_t>(counts[r]));
        for (int k = 0; k < counts[r]; ++k)
        {
          std::memcpy(out.data() + 12 * k, &requests[r][k].Pixel, 4);
          std::memcpy(out.data() + 12 * k + 4, &requests[r][k].T, 8);
        }
        controller->Send(out.data(), static_cast<vtkIdType>(out.size()), r, RequestTag);
        std::vector<float> values(counts[r]);
        controller->Receive(values.data(), counts[r], r, ReplyTag);
        for (int k = 0; k < counts[r]; ++k)
        {
          work[which[r][k]].Give(std::isfinite(values[k]), values[k]);
        }
      }
    }
    else if (counts[rank])
    {
      const int n = counts[rank];
      std::vector<char> in(12 * static_cast<std::size_t>(n));
      controller->Receive(in.data(), static_cast<vtkIdType>(in.size()), 0, RequestTag);
      std::vector<float> values(n);
      for (int k = 0; k < n; ++k)
      {
        std::int32_t pixel;
        double t;
        std::memcpy(&pixel, in.data() + 12 * k, 4);
        std::memcpy(&t, in.data() + 12 * k + 4, 8);
        float v = 0.0f;
        values[k] = field(pixel, t, v) && std::isfinite(v) ? v : std::numeric_limits<float>::quiet_NaN();
      }
      controller->Send(values.data(), n, 0, ReplyTag);
    }
  }
  depth.clear();
  for (const CrossingRefinement& w : work)
  {
    depth.push_back(w.Result());
  }
}

PartialProxyImage PackPartialImage(const ProxyLayout& layout, const ProxyImageBuffers& buffers,
  std::size_t numberOfPixels, const std::vector<double>& entry,
  const std::vector<PieceBoundary>* boundaries)
{
  const int nIso = layout.IsoValues;
  const int L = layout.Intervals;
  const int comps = layout.Components();
  const float* depthPtr = buffers.Depth;
  const float* distPtr = buffers.Distortion;
  const float* attPtr = buffers.Attenuation;
  const float* opPtr = buffers.Opacity;
  const float* refPtr = buffers.Reference;
  PartialProxyImage part;
  for (std::size_t id = 0; id < numberOfPixels; ++id)
  {
    if (!std::isfinite(entry[id]))
    {
      continue;
    }
    // A partial proxy with no opacity and no hit is the identity of the composition: not sent.
    bool identity = !(opPtr && opPtr[id] > 0.0f);
    for (int l = 0; l < nIso && identity; ++l)
    {
      identity = depthPtr[id * nIso + l] < 0.0f;
    }
    const PieceBoundary* pb = boundaries ? &(*boundaries)[id] : nullptr;
    const bool record = pb && (pb->HasFirst || pb->HasLast);
    // Depth segments: a pixel with runs is sent even when its opacity rounds to 0 in float.
    const std::vector<DepthSegment>* runs =
      layout.Segments.Enabled() && buffers.PieceRuns ? &(*buffers.PieceRuns)[id] : nullptr;
    identity = identity && !(runs && !runs->empty());
    if (identity && !record)
    {
      continue;
    }
    if (record)
    {
      BoundaryRecord r;
      r.Index = static_cast<std::int32_t>(part.Pixels.size());
      r.Flags =
        (pb->HasFirst ? BoundaryRecord::First : 0) | (pb->HasLast ? BoundaryRecord::Last : 0);
      r.FirstT = pb->FirstT;
      r.FirstV = pb->FirstV;
      r.LastT = pb->LastT;
      r.LastV = pb->LastV;
      part.Boundaries.push_back(r);
    }
    part.Pixels.push_back(static_cast<std::int32_t>(id));
    part.Entry.push_back(entry[id]);
    const std::size_t at = part.Values.size();
    part.Values.resize(at + comps);
    float* v = part.Values.data() + at;
    for (int l = 0; l < nIso; ++l)
    {
      *v++ = depthPtr[id * nIso + l];
    }
    for (int l = 0; distPtr && l < nIso; ++l)
    {
      *v++ = distPtr[id * nIso + l];
    }
    for (int k = 0; attPtr && k < L; ++k)
    {
      *v++ = attPtr[id * L + k];
    }
    if (opPtr)
    {
      *v++ = opPtr[id];
    }
    for (int c = 0; refPtr && c < 4; ++c)
    {
      *v++ = refPtr[id * 4 + c];
    }
    if (layout.Segments.Enabled())
    {
      part.SegmentCounts.push_back(runs ? static_cast<std::int32_t>(runs->size()) : 0);
      if (runs)
      {
        part.SegmentRuns.insert(part.SegmentRuns.end(), runs->begin(), runs->end());
      }
    }
  }
  return part;
}

namespace
{
/// Collective: the refinement of the crossings the composition found across non-finite runs
/// between pieces, written into the depth (and distortion) buffers on rank 0.
void RefineBoundaryDepths(vtkMultiProcessController* controller, const DistributedVolume& dv,
  const std::vector<BoundaryCrossing>& crossings, const std::vector<double>& isoValues,
  const ProxyTracer& tracer, const ProxyCamera& camera, const GridGeometry& whole,
  const ProxyImageBuffers& buffers, int nIso, CompositionReport& report)
{
  // Crossings across non-finite runs between pieces: refined as the serial ray would, with the
  // field sampled by the rank that owns each point (collective, at most 8 rounds).
  const int W = camera.Spec().Width;
  auto owner = [&](std::int32_t pixel, double t) {
    const Ray ray = camera.PixelRay((pixel % W) + 0.5, (pixel / W) + 0.5);
    const glm::dvec3 o = whole.WorldToIndex * (ray.Origin - whole.Origin);
    const glm::dvec3 d = whole.WorldToIndex * ray.Direction;
    int best = 0;
    double bestGap = std::numeric_limits<double>::infinity();
    for (int r = 0; r < dv.Size; ++r)
    {
      double a, b;
      if (!OwnedInterval(o, d, dv.Owned[r], dv.Whole, a, b))
      {
        continue;
      }
      const double gap = t < a ? a - t : (t >= b ? t - b : 0.0);
      if (gap < bestGap)
      {
        best = r;
        bestGap = gap;
      }
    }
    return best;
  };
  auto field = [&](std::int32_t pixel, double t, float& v) { return tracer.FieldAt(pixel, t, v); };
  std::vector<double> refined;
  RefineBoundaryCrossings(controller, crossings, isoValues, owner, field, refined,
    report.BoundaryStatistics[1], report.BoundaryRounds);
  report.BoundaryStatistics[0] = static_cast<double>(crossings.size());
  for (std::size_t c = 0; c < crossings.size(); ++c)
  {
    const std::size_t id = static_cast<std::size_t>(crossings[c].Pixel);
    const int l = crossings[c].Layer;
    const double t = refined[c];
    buffers.Depth[id * nIso + l] = static_cast<float>(t);
    if (buffers.Distortion)
    {
      // As the tracer writes it: the distortion of the hit.
      buffers.Distortion[id * nIso + l] = tracer.HitDistortion(crossings[c].Pixel, t);
    }
  }
}
}

bool ComposeDistributedProxies(vtkMultiProcessController* controller, const DistributedVolume& dv,
  const ProxyLayout& layout, const ProxyImageBuffers& buffers, std::size_t numberOfPixels,
  const std::vector<double>& entry, const std::vector<PieceBoundary>* boundaries,
  const std::vector<double>& isoValues, const ProxyTracer& tracer, const ProxyCamera& camera,
  const GridGeometry& whole, CompositionReport& report, std::string& why)
{
  const PartialProxyImage part =
    PackPartialImage(layout, buffers, numberOfPixels, entry, boundaries);
  std::vector<PartialProxyImage> parts;
  if (!GatherPartialImages(
        controller, part, layout, numberOfPixels, parts, report.PieceBytes, why))
  {
    return false;
  }
  std::vector<BoundaryCrossing> crossings;
  if (dv.Rank == 0)
  {
    std::size_t multi = 0, reordered = 0;
    ComposePartialImages(parts, layout, numberOfPixels, buffers, &multi, &reordered, &isoValues,
      boundaries ? &crossings : nullptr);
    report.ComposedPixelCounts[0] = static_cast<double>(multi);
    report.ComposedPixelCounts[1] = static_cast<double>(reordered);
  }
  if (boundaries)
  {
    RefineBoundaryDepths(controller, dv, crossings, isoValues, tracer, camera, whole, buffers,
      layout.IsoValues, report);
  }
  report.PiecePixels.clear();
  for (const auto& p : parts)
  {
    report.PiecePixels.push_back(static_cast<double>(p.Pixels.size()));
  }
  return true;
}

} // namespace proxyimages
