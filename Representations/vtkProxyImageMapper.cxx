#include "vtkProxyImageMapper.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "ProxyCamera.h"

#include "ProxyAmbientOcclusion_fs.h"
#include "ProxyCommon.h"
#include "ProxyComposite_fs.h"
#include "ProxyEnhancement_fs.h"
#include "ProxyLighting_fs.h"
#include "ProxyNormals_fs.h"
#include "ProxySynthesisLayers_fs.h"
#include "ProxySynthesisLayers_vs.h"
#include "ProxySynthesisVolume_fs.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using proxyimages::CameraModelType;
using proxyimages::CameraSpec;
using proxyimages::ProxyCamera;

namespace
{
constexpr int MaxLayers = 4;

struct PassState
{
  std::vector<double> Key;
  bool Valid = false;
  double Version = 0.0;
  int Runs = 0;
};

std::string WithCommon(const char* source)
{
  std::string s = source;
  vtkShaderProgram::Substitute(s, "//PROXY::Common::Dec", ProxyCommon);
  return s;
}

void SetCameraUniforms(vtkShaderProgram* prog, char which, const ProxyCamera& cam)
{
  auto name = [which](const char* suffix) { return std::string("u") + which + suffix; };
  auto vec3 = [](const glm::dvec3& v) {
    return std::array<float, 3>{ static_cast<float>(v.x), static_cast<float>(v.y),
      static_cast<float>(v.z) };
  };
  const CameraSpec& s = cam.Spec();
  prog->SetUniformi(name("Model").c_str(), static_cast<int>(s.Model));
  prog->SetUniform3f(name("Pos").c_str(), vec3(s.Position).data());
  prog->SetUniform3f(name("Right").c_str(), vec3(cam.Right()).data());
  prog->SetUniform3f(name("Up").c_str(), vec3(cam.Up()).data());
  prog->SetUniform3f(name("Fwd").c_str(), vec3(cam.Forward()).data());
  prog->SetUniformf(name("Scale").c_str(), static_cast<float>(cam.PixelsPerPlaneUnit()));
  const float pole[2] = { static_cast<float>(cam.Pole().x), static_cast<float>(cam.Pole().y) };
  prog->SetUniform2f(name("Pole").c_str(), pole);
  prog->SetUniformf(name("K").c_str(), static_cast<float>(s.DistortionStrength));
  prog->SetUniformf(name("Z0").c_str(), static_cast<float>(s.DistortionNearDepth));
}

bool GetField(vtkFieldData* fd, const char* name, double* out, int n)
{
  vtkDataArray* a = fd ? vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray(name)) : nullptr;
  if (!a || a->GetNumberOfValues() < n)
  {
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    out[i] = a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents());
  }
  return true;
}

vtkSmartPointer<vtkTextureObject> MakeTarget(vtkOpenGLRenderWindow* win, int w, int h)
{
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(win);
  tex->SetMinificationFilter(vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(vtkTextureObject::Nearest);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->Allocate2D(w, h, 4, VTK_FLOAT);
  return tex;
}

vtkSmartPointer<vtkTextureObject> MakeRaw(
  vtkOpenGLRenderWindow* win, int w, int h, std::vector<float>& data, bool linear)
{
  auto tex = vtkSmartPointer<vtkTextureObject>::New();
  tex->SetContext(win);
  tex->SetMinificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  tex->SetMagnificationFilter(linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->Create2DFromRaw(w, h, 4, VTK_FLOAT, data.data());
  return tex;
}

// Radiality of the front depth layer: per pixel with a hit, the angle (degrees) between the
// surface normal and the proxy ray, 90 at silhouettes (a depth jump steeper than `threshold`
// pixel footprints, or no neighbour with a hit on an axis). Sorted.
std::vector<double> Radiality(
  vtkDataArray* depth, int layers, int w, int h, const ProxyCamera& cam, double threshold)
{
  std::vector<double> angles;
  if (!depth || layers < 1)
  {
    return angles;
  }
  std::vector<double> t(static_cast<size_t>(w) * h, -1.0);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(t.size()); ++i)
  {
    for (int l = 0; l < layers; ++l)
    {
      const double v = depth->GetComponent(i, l);
      if (v >= 0.0 && (t[i] < 0.0 || v < t[i]))
      {
        t[i] = v;
      }
    }
  }
  auto at = [&](int i, int j) { return (i < 0 || j < 0 || i >= w || j >= h) ? -1.0 : t[j * w + i]; };
  auto point = [&](int i, int j) {
    const proxyimages::Ray r = cam.PixelRay(i + 0.5, j + 0.5);
    return r.Origin + at(i, j) * r.Direction;
  };
  const bool ortho = cam.Spec().Model == CameraModelType::Orthographic;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double ti = at(i, j);
      if (ti < 0.0)
      {
        continue;
      }
      const double footprint = (ortho ? 1.0 : ti) / cam.PixelsPerPlaneUnit();
      const glm::dvec3 x = point(i, j);
      glm::dvec3 tan[2];
      bool ok = true;
      for (int axis = 0; axis < 2 && ok; ++axis)
      {
        const int di = axis == 0 ? 1 : 0, dj = axis == 0 ? 0 : 1;
        const double tp = at(i + di, j + dj), tm = at(i - di, j - dj);
        const bool usePlus = tp >= 0.0 && (tm < 0.0 || std::abs(tp - ti) <= std::abs(tm - ti));
        const double tn = usePlus ? tp : tm;
        if (tn < 0.0 || std::abs(tn - ti) > threshold * footprint)
        {
          ok = false;
          break;
        }
        tan[axis] = usePlus ? point(i + di, j + dj) - x : x - point(i - di, j - dj);
      }
      double angle = 90.0;
      if (ok)
      {
        const glm::dvec3 n = glm::cross(tan[0], tan[1]);
        const double len = glm::length(n);
        const glm::dvec3 d = cam.PixelRay(i + 0.5, j + 0.5).Direction;
        if (len > 0.0)
        {
          angle = vtkMath::DegreesFromRadians(
            std::acos(std::min(1.0, std::abs(glm::dot(n, d)) / len)));
        }
      }
      angles.push_back(angle);
    }
  }
  std::sort(angles.begin(), angles.end());
  return angles;
}

bool SameCamera(const ProxyCamera& a, const ProxyCamera& b)
{
  const CameraSpec& s = a.Spec();
  const CameraSpec& t = b.Spec();
  if (s.Model != t.Model || s.Width != t.Width || s.Height != t.Height)
  {
    return false;
  }
  const double dist = glm::length(s.FocalPoint - s.Position);
  const double eps = 1e-6;
  if (glm::length(s.Position - t.Position) > eps * dist ||
    glm::length(a.Forward() - b.Forward()) > eps || glm::length(a.Up() - b.Up()) > eps)
  {
    return false;
  }
  if (s.Model == CameraModelType::Orthographic)
  {
    return std::abs(s.ParallelScale - t.ParallelScale) <= eps * s.ParallelScale;
  }
  return std::abs(s.ViewAngle - t.ViewAngle) <= eps * s.ViewAngle;
}
} // namespace

class vtkProxyImageMapper::vtkInternals
{
public:
  PassState Passes[NumberOfPasses];

  // The proxies as uploaded.
  vtkImageData* Uploaded = nullptr;
  vtkMTimeType UploadedMTime = 0;
  double ProxyVersion = 0.0;
  bool Valid = false;
  CameraSpec ProxySpec;
  int Width = 0, Height = 0;
  int NumLayers = 0;
  bool HasDistortion = false;
  bool HasReference = false;
  bool HasBounds = false;
  double VolumeBounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::vector<double> IsoValues;
  std::vector<double> GenColors; // 256 x 3
  double GenRange[2] = { 0.0, 1.0 };
  std::vector<double> LayerColors;
  std::vector<double> LayerOpacities;

  vtkSmartPointer<vtkTextureObject> ProxyDepth, ProxyDistortion, ProxyReference;
  // Front surface in the proxy's pinhole image (volume synthesis): xy proxy pixel, z distance,
  // w 1 hit / -1 none. Made on upload for pinhole proxies, by the mesh pass for distortion ones.
  vtkSmartPointer<vtkTextureObject> PinholeMap;
  double PinholeVersion = -1.0;
  vtkSmartPointer<vtkOpenGLFramebufferObject> PinholeFBO;
  vtkSmartPointer<vtkTextureObject> VolumeColor, VolumeDepth;
  std::unique_ptr<vtkOpenGLQuadHelper> VolumeQuad;
  int ViewW = 0, ViewH = 0;
  vtkSmartPointer<vtkTextureObject> SynthDepth, SynthSource, Normals[MaxLayers], AO, Diffuse,
    Specular, Enhance;
  vtkSmartPointer<vtkOpenGLFramebufferObject> FBO;
  vtkShaderProgram* SynthProgram = nullptr;
  vtkNew<vtkOpenGLVertexArrayObject> SynthVAO;
  // Two triangles per 2x2 block of proxy pixels, indices of pixels (one vertex per pixel).
  vtkSmartPointer<vtkOpenGLBufferObject> SynthIndices;
  int SynthIndicesW = 0, SynthIndicesH = 0;
  std::unique_ptr<vtkOpenGLQuadHelper> NormalsQuad, AOQuad, LightingQuad, EnhanceQuad,
    CompositeQuad;
  bool WarnedNoSynthesis = false;

  void ReleaseViewTargets()
  {
    this->SynthDepth = nullptr;
    this->SynthSource = nullptr;
    for (auto& n : this->Normals)
    {
      n = nullptr;
    }
    this->AO = this->Diffuse = this->Specular = this->Enhance = nullptr;
    this->VolumeColor = this->VolumeDepth = nullptr;
    for (auto& p : this->Passes)
    {
      p.Valid = false;
    }
  }
};

vtkStandardNewMacro(vtkProxyImageMapper);

vtkProxyImageMapper::vtkProxyImageMapper()
  : Internals(new vtkInternals)
{
}

vtkProxyImageMapper::~vtkProxyImageMapper() = default;

int vtkProxyImageMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkProxyImageMapper::SetNumberOfLayerColors(int n)
{
  this->Internals->LayerColors.assign(3 * std::max(n, 0), -1.0);
  this->Modified();
}

void vtkProxyImageMapper::SetLayerColor(int i, double r, double g, double b)
{
  auto& c = this->Internals->LayerColors;
  if (i < 0)
  {
    return;
  }
  if (static_cast<int>(c.size()) < 3 * (i + 1))
  {
    c.resize(3 * (i + 1), -1.0);
  }
  c[3 * i] = r;
  c[3 * i + 1] = g;
  c[3 * i + 2] = b;
  this->Modified();
}

void vtkProxyImageMapper::SetNumberOfLayerOpacities(int n)
{
  this->Internals->LayerOpacities.assign(std::max(n, 0), -1.0);
  this->Modified();
}

void vtkProxyImageMapper::SetLayerOpacity(int i, double a)
{
  auto& o = this->Internals->LayerOpacities;
  if (i < 0)
  {
    return;
  }
  if (static_cast<int>(o.size()) < i + 1)
  {
    o.resize(i + 1, -1.0);
  }
  o[i] = a;
  this->Modified();
}

int vtkProxyImageMapper::GetPassRuns(int pass) const
{
  return (pass >= 0 && pass < NumberOfPasses) ? this->Internals->Passes[pass].Runs : 0;
}

int vtkProxyImageMapper::GetPassesRun() const
{
  int n = 0;
  for (const auto& p : this->Internals->Passes)
  {
    n += p.Runs;
  }
  return n;
}

void vtkProxyImageMapper::ResetCounters()
{
  for (auto& p : this->Internals->Passes)
  {
    p.Runs = 0;
  }
  this->ShadersCompiled = 0;
}

double* vtkProxyImageMapper::GetBounds()
{
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  double b[6];
  if (input && GetField(input->GetFieldData(), "VolumeBounds", b, 6))
  {
    std::copy(b, b + 6, this->Bounds);
  }
  else
  {
    vtkMath::UninitializeBounds(this->Bounds);
  }
  return this->Bounds;
}

void vtkProxyImageMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  auto& in = *this->Internals;
  auto release = [win](vtkSmartPointer<vtkTextureObject>& t) {
    if (t)
    {
      t->ReleaseGraphicsResources(win);
      t = nullptr;
    }
  };
  release(in.ProxyDepth);
  release(in.ProxyDistortion);
  release(in.ProxyReference);
  release(in.SynthDepth);
  release(in.SynthSource);
  for (auto& n : in.Normals)
  {
    release(n);
  }
  release(in.AO);
  release(in.Diffuse);
  release(in.Specular);
  release(in.Enhance);
  release(in.PinholeMap);
  release(in.VolumeColor);
  release(in.VolumeDepth);
  in.PinholeVersion = -1.0;
  if (in.PinholeFBO)
  {
    in.PinholeFBO->ReleaseGraphicsResources(win);
    in.PinholeFBO = nullptr;
  }
  if (in.FBO)
  {
    in.FBO->ReleaseGraphicsResources(win);
    in.FBO = nullptr;
  }
  in.SynthVAO->ReleaseGraphicsResources();
  if (in.SynthIndices)
  {
    in.SynthIndices->ReleaseGraphicsResources();
    in.SynthIndices = nullptr;
  }
  in.SynthIndicesW = in.SynthIndicesH = 0;
  in.SynthProgram = nullptr; // owned by the shader cache
  for (auto* q : { &in.NormalsQuad, &in.AOQuad, &in.LightingQuad, &in.EnhanceQuad,
         &in.CompositeQuad, &in.VolumeQuad })
  {
    if (*q)
    {
      (*q)->ReleaseGraphicsResources(win);
      q->reset();
    }
  }
  in.Uploaded = nullptr;
  in.ViewW = in.ViewH = 0;
  for (auto& p : in.Passes)
  {
    p.Valid = false;
  }
  this->Modified();
}

void vtkProxyImageMapper::Render(vtkRenderer* ren, vtkActor*)
{
  auto& in = *this->Internals;
  this->LastFramePasses = 0;
  this->LastFrameSynthesized = 0;
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!input || !renWin)
  {
    return;
  }
  vtkOpenGLState* ostate = renWin->GetState();

  // ---- upload the proxies (when they change) ----
  if (input != in.Uploaded || input->GetMTime() != in.UploadedMTime || !in.ProxyDepth)
  {
    in.Uploaded = input;
    in.UploadedMTime = input->GetMTime();
    in.ProxyVersion += 1.0;
    in.Valid = false;
    int dims[3];
    input->GetDimensions(dims);
    vtkFieldData* fd = input->GetFieldData();
    vtkStringArray* model =
      vtkArrayDownCast<vtkStringArray>(fd ? fd->GetAbstractArray("CameraModel") : nullptr);
    double pos[3], fp[3], up[3], angle = 30.0, scale = 1.0, k = 0.0, z0 = 1.0;
    if (!model || model->GetNumberOfValues() < 1 || !GetField(fd, "CameraPosition", pos, 3) ||
      !GetField(fd, "CameraFocalPoint", fp, 3) || !GetField(fd, "CameraViewUp", up, 3) ||
      dims[0] < 2 || dims[1] < 2)
    {
      vtkErrorMacro("input is not a proxy image data set (camera field data missing)");
      return;
    }
    GetField(fd, "CameraViewAngle", &angle, 1);
    GetField(fd, "CameraParallelScale", &scale, 1);
    GetField(fd, "DistortionStrength", &k, 1);
    GetField(fd, "DistortionNearDepth", &z0, 1);
    CameraSpec& s = in.ProxySpec;
    const std::string m = model->GetValue(0);
    s.Model = m == "Orthographic" ? CameraModelType::Orthographic
                                  : (m == "Volume Distortion" ? CameraModelType::VolumeDistortion
                                                              : CameraModelType::Perspective);
    s.Position = glm::dvec3(pos[0], pos[1], pos[2]);
    s.FocalPoint = glm::dvec3(fp[0], fp[1], fp[2]);
    s.ViewUp = glm::dvec3(up[0], up[1], up[2]);
    s.ViewAngle = angle;
    s.ParallelScale = scale;
    s.DistortionStrength = k;
    s.DistortionNearDepth = z0 > 0.0 ? z0 : 1.0;
    s.Width = in.Width = dims[0];
    s.Height = in.Height = dims[1];
    in.HasBounds = GetField(fd, "VolumeBounds", in.VolumeBounds, 6);

    const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1];
    vtkPointData* pd = input->GetPointData();
    vtkDataArray* depth = pd->GetArray("Depth");
    vtkDataArray* dist = pd->GetArray("Distortion");
    vtkDataArray* ref = pd->GetArray("Reference");
    in.NumLayers = depth ? std::min(depth->GetNumberOfComponents(), MaxLayers) : 0;
    in.HasDistortion = dist && in.NumLayers > 0 &&
      s.Model == CameraModelType::VolumeDistortion;
    in.HasReference = ref && ref->GetNumberOfComponents() == 4;
    std::vector<float> buf(4 * n);
    auto fill = [&](vtkDataArray* a, int comps, float pad) {
      for (vtkIdType i = 0; i < n; ++i)
      {
        for (int c = 0; c < 4; ++c)
        {
          buf[4 * i + c] = (a && c < comps) ? static_cast<float>(a->GetComponent(i, c)) : pad;
        }
      }
    };
    fill(depth, in.NumLayers, -1.0f);
    in.ProxyDepth = MakeRaw(renWin, dims[0], dims[1], buf, false);
    this->RadialityAngles = Radiality(
      depth, in.NumLayers, dims[0], dims[1], ProxyCamera(s), this->SilhouetteThreshold);
    std::fill(this->RadialityHistogram, this->RadialityHistogram + 18, 0.0);
    for (double a : this->RadialityAngles)
    {
      this->RadialityHistogram[std::min(17, static_cast<int>(a / 5.0))] +=
        1.0 / static_cast<double>(this->RadialityAngles.size());
    }
    fill(in.HasDistortion ? dist : nullptr, in.NumLayers, 0.0f);
    in.ProxyDistortion = MakeRaw(renWin, dims[0], dims[1], buf, false);
    fill(in.HasReference ? ref : nullptr, 4, 0.0f);
    in.ProxyReference = MakeRaw(renWin, dims[0], dims[1], buf, true);
    in.PinholeMap = nullptr;
    in.PinholeVersion = -1.0;
    if (!in.HasDistortion && in.NumLayers > 0)
    {
      // Pinhole proxies: the front depth is already a pinhole image.
      for (vtkIdType i = 0; i < n; ++i)
      {
        float best = -1.0f;
        for (int l = 0; l < in.NumLayers; ++l)
        {
          const float t = static_cast<float>(depth->GetComponent(i, l));
          if (t >= 0.0f && (best < 0.0f || t < best))
          {
            best = t;
          }
        }
        const bool hit = best >= 0.0f;
        buf[4 * i] = hit ? static_cast<float>(i % dims[0]) + 0.5f : -1.0f;
        buf[4 * i + 1] = hit ? static_cast<float>(i / dims[0]) + 0.5f : -1.0f;
        buf[4 * i + 2] = best;
        buf[4 * i + 3] = hit ? 1.0f : -1.0f;
      }
      in.PinholeMap = MakeRaw(renWin, dims[0], dims[1], buf, false);
      in.PinholeVersion = in.ProxyVersion;
    }

    in.IsoValues.clear();
    if (vtkDataArray* iso = vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray("IsoValues")))
    {
      for (vtkIdType i = 0; i < iso->GetNumberOfValues(); ++i)
      {
        in.IsoValues.push_back(iso->GetComponent(i, 0));
      }
    }
    in.GenColors.clear();
    if (vtkDataArray* gc =
          vtkArrayDownCast<vtkDataArray>(fd->GetAbstractArray("GenerationColorTable")))
    {
      for (vtkIdType i = 0; i < gc->GetNumberOfValues(); ++i)
      {
        in.GenColors.push_back(
          gc->GetComponent(i / gc->GetNumberOfComponents(), i % gc->GetNumberOfComponents()));
      }
    }
    if (!GetField(fd, "GenerationTableRange", in.GenRange, 2))
    {
      in.GenRange[0] = 0.0;
      in.GenRange[1] = 1.0;
    }
    in.Valid = true;
  }
  if (!in.Valid)
  {
    return;
  }

  // ---- the view camera ----
  int vw, vh, vx, vy;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &vx, &vy);
  if (vw < 2 || vh < 2)
  {
    return;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  CameraSpec vs;
  vs.Model = cam->GetParallelProjection() ? CameraModelType::Orthographic
                                          : CameraModelType::Perspective;
  double p[3], f[3], u[3], range[2];
  cam->GetPosition(p);
  cam->GetFocalPoint(f);
  cam->GetViewUp(u);
  cam->GetClippingRange(range);
  vs.Position = glm::dvec3(p[0], p[1], p[2]);
  vs.FocalPoint = glm::dvec3(f[0], f[1], f[2]);
  vs.ViewUp = glm::dvec3(u[0], u[1], u[2]);
  vs.ViewAngle = cam->GetViewAngle();
  vs.ParallelScale = cam->GetParallelScale();
  vs.Width = vw;
  vs.Height = vh;
  const ProxyCamera proxyCam(in.ProxySpec);
  const ProxyCamera viewCam(vs);
  const bool identity = in.ProxySpec.Model != CameraModelType::VolumeDistortion &&
    SameCamera(proxyCam, viewCam);
  const bool layers = in.NumLayers > 0;
  vtkDebugMacro(<< "proxy " << in.Width << "x" << in.Height << " view " << vw << "x" << vh
                << " at " << vx << "," << vy << " identity " << identity << " view position "
                << p[0] << " " << p[1] << " " << p[2] << " angle " << vs.ViewAngle);
  const bool reference = this->Coloring == ColorByReference && in.HasReference;

  // ---- rotation warning from the radiality histogram ----
  this->WarningAngle = 180.0;
  for (int a = 1; a <= 180; ++a)
  {
    if (this->GetPredictedRotationError(a) > this->RotationErrorThreshold)
    {
      this->WarningAngle = a;
      break;
    }
  }
  this->ViewRotation = vtkMath::DegreesFromRadians(
    std::acos(std::max(-1.0, std::min(1.0, glm::dot(viewCam.Forward(), proxyCam.Forward())))));
  const int warn = this->ViewRotation > this->WarningAngle ? 1 : 0;
  if (warn && !this->RotationWarningShown)
  {
    vtkWarningMacro(<< "the view is rotated " << static_cast<int>(this->ViewRotation)
                    << " degrees from the generating camera; the radiality of these proxies "
                       "predicts a large error past "
                    << this->WarningAngle << " degrees");
  }
  this->RotationWarningShown = warn;
  if (this->WarningActor)
  {
    char text[256];
    snprintf(text, sizeof(text),
      "Proxy Image: rotated %.0f deg, past %.0f deg where these proxies predict a large error "
      "(%.0f%% of pixels)",
      this->ViewRotation, this->WarningAngle,
      100.0 * this->GetPredictedRotationError(this->ViewRotation));
    // The actor stays visible (the renderer picks its visible props before this mapper runs,
    // and the text actor lays out after it): no warning is an empty text.
    this->WarningActor->SetInput(warn ? text : "");
  }

  if (vw != in.ViewW || vh != in.ViewH)
  {
    in.ReleaseViewTargets();
    in.ViewW = vw;
    in.ViewH = vh;
  }
  if (!in.FBO)
  {
    in.FBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.FBO->SetContext(renWin);
  }
  ostate->Push();
  ostate->PushFramebufferBindings();

  std::chrono::steady_clock::time_point passStart[NumberOfPasses];
  std::fill(this->PassTimes, this->PassTimes + NumberOfPasses, 0.0);
  auto runPass = [&](int pass, const std::vector<double>& key) {
    PassState& ps = in.Passes[pass];
    if (ps.Valid && ps.Key == key)
    {
      return false;
    }
    ps.Key = key;
    ps.Valid = true;
    ps.Version += 1.0;
    ps.Runs += 1;
    this->LastFramePasses |= 1 << pass;
    if (this->TimePasses)
    {
      glFinish();
      passStart[pass] = std::chrono::steady_clock::now();
    }
    return true;
  };
  // With TimePasses on, the GPU time of a pass (glFinish before and after, so only for
  // profiling: it serialises the frame).
  auto endPass = [&](int pass) {
    if (this->TimePasses && (this->LastFramePasses & (1 << pass)))
    {
      glFinish();
      this->PassTimes[pass] = 1e3 *
        std::chrono::duration<double>(std::chrono::steady_clock::now() - passStart[pass]).count();
    }
  };
  auto makeQuad = [&](std::unique_ptr<vtkOpenGLQuadHelper>& quad, const std::string& fs) {
    if (!quad)
    {
      quad.reset(new vtkOpenGLQuadHelper(renWin,
        vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
      if (!quad->Program || !quad->Program->GetCompiled())
      {
        vtkErrorMacro("a Proxy Image shader failed to compile");
        quad.reset();
        return false;
      }
      ++this->ShadersCompiled;
    }
    else
    {
      renWin->GetShaderCache()->ReadyShaderProgram(quad->Program);
    }
    return true;
  };
  auto bindTarget = [&](std::initializer_list<vtkTextureObject*> targets, bool depth) {
    in.FBO->Bind(GL_FRAMEBUFFER);
    unsigned int i = 0;
    for (vtkTextureObject* t : targets)
    {
      in.FBO->AddColorAttachment(i++, t);
    }
    if (depth)
    {
      in.FBO->AddDepthAttachment();
    }
    in.FBO->ActivateDrawBuffers(static_cast<unsigned int>(targets.size()));
    ostate->vtkglViewport(0, 0, vw, vh);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  };
  auto unbindTarget = [&](unsigned int n) {
    in.FBO->RemoveColorAttachments(n);
    in.FBO->RemoveDepthAttachment();
  };
  auto ensure = [&](vtkSmartPointer<vtkTextureObject>& t) {
    if (!t)
    {
      t = MakeTarget(renWin, vw, vh);
    }
    return t.Get();
  };

  auto readySynthProgram = [&]() {
    if (!in.SynthProgram)
    {
      in.SynthProgram = renWin->GetShaderCache()->ReadyShaderProgram(
        WithCommon(ProxySynthesisLayers_vs).c_str(), WithCommon(ProxySynthesisLayers_fs).c_str(),
        "");
      if (!in.SynthProgram || !in.SynthProgram->GetCompiled())
      {
        vtkErrorMacro("the view synthesis shader failed to compile");
        in.SynthProgram = nullptr;
      }
      else
      {
        ++this->ShadersCompiled;
      }
    }
    else
    {
      renWin->GetShaderCache()->ReadyShaderProgram(in.SynthProgram);
    }
    return in.SynthProgram != nullptr;
  };
  // The layer mesh, drawn with the synthesis program bound and its uniforms set.
  auto drawMesh = [&](vtkShaderProgram* prog) {
    in.SynthVAO->Bind();
    if (!in.SynthIndices || in.SynthIndicesW != in.Width || in.SynthIndicesH != in.Height)
    {
      std::vector<unsigned int> idx;
      idx.reserve(6 * static_cast<size_t>(in.Width - 1) * (in.Height - 1));
      for (int j = 0; j + 1 < in.Height; ++j)
      {
        for (int i = 0; i + 1 < in.Width; ++i)
        {
          const unsigned int a = static_cast<unsigned int>(j * in.Width + i);
          const unsigned int w = static_cast<unsigned int>(in.Width);
          idx.insert(idx.end(), { a, a + 1, a + w + 1, a, a + w + 1, a + w });
        }
      }
      in.SynthIndices = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      in.SynthIndices->SetType(vtkOpenGLBufferObject::ElementArrayBuffer);
      in.SynthIndices->Upload(idx, vtkOpenGLBufferObject::ElementArrayBuffer);
      in.SynthIndicesW = in.Width;
      in.SynthIndicesH = in.Height;
    }
    in.SynthIndices->Bind();
    glEnable(GL_CLIP_DISTANCE0);
    (void)prog;
    glDrawElements(GL_TRIANGLES, 6 * (in.Width - 1) * (in.Height - 1), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CLIP_DISTANCE0);
    in.SynthIndices->Release();
    in.SynthVAO->Release();
  };

  // ---- view synthesis (layers) ----
  const bool synthesize = !identity && layers;
  if (!identity && !layers && !in.WarnedNoSynthesis)
  {
    in.WarnedNoSynthesis = true;
    vtkWarningMacro("the view differs from the generating camera, but the proxies have no depth "
                    "layer to synthesize it from (add IsoValues); nothing is drawn");
  }
  if (synthesize)
  {
    std::vector<double> key = { in.ProxyVersion, double(vs.Model), p[0], p[1], p[2], f[0], f[1],
      f[2], u[0], u[1], u[2], vs.ViewAngle, vs.ParallelScale, double(vw), double(vh), range[0],
      range[1], this->SilhouetteThreshold, reference ? 1.0 : 0.0 };
    if (runPass(SynthesisPass, key))
    {
      this->LastFrameSynthesized = 1;
      readySynthProgram();
      vtkTextureObject* depthTarget = ensure(in.SynthDepth);
      vtkTextureObject* sourceTarget = ensure(in.SynthSource);
      bindTarget({ depthTarget, sourceTarget }, true);
      ostate->vtkglClearColor(-1.0f, -1.0f, -1.0f, -1.0f);
      ostate->vtkglDepthMask(GL_TRUE);
      ostate->vtkglClearDepth(1.0);
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (in.SynthProgram)
      {
        vtkShaderProgram* prog = in.SynthProgram;
        ostate->vtkglEnable(GL_DEPTH_TEST);
        ostate->vtkglDepthFunc(GL_LESS);
        ostate->vtkglDisable(GL_CULL_FACE);
        in.ProxyDepth->Activate();
        in.ProxyDistortion->Activate();
        prog->SetUniformi("uDepth", in.ProxyDepth->GetTextureUnit());
        prog->SetUniformi("uDistortion", in.ProxyDistortion->GetTextureUnit());
        prog->SetUniformi("uHasDistortion", in.HasDistortion ? 1 : 0);
        prog->SetUniformi("uNumLayers", in.NumLayers);
        prog->SetUniformf("uSilhouette", static_cast<float>(this->SilhouetteThreshold));
        prog->SetUniformf("uFallbackDepth",
          static_cast<float>(glm::length(in.ProxySpec.FocalPoint - in.ProxySpec.Position)));
        prog->SetUniformf("uNear", static_cast<float>(range[0]));
        prog->SetUniformf("uFar", static_cast<float>(range[1]));
        const float size[2] = { float(vw), float(vh) };
        prog->SetUniform2f("uViewSize", size);
        SetCameraUniforms(prog, 'P', proxyCam);
        SetCameraUniforms(prog, 'V', viewCam);
        auto draw = [&]() { drawMesh(prog); };
        if (in.NumLayers == 1)
        {
          // One layer is also the front-most surface: one draw writes both targets.
          unsigned int bufs[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
          ostate->vtkglDrawBuffers(reference ? 2 : 1, bufs);
          prog->SetUniformi("uLayer", 0);
          draw();
        }
        // Otherwise one draw per layer into its own channel of target 0, each with its own
        // depth test, and one for the front-most surface.
        for (int l = 0; in.NumLayers > 1 && l < in.NumLayers; ++l)
        {
          unsigned int bufs[2] = { GL_COLOR_ATTACHMENT0, GL_NONE };
          ostate->vtkglDrawBuffers(2, bufs);
          ostate->vtkglColorMask(l == 0, l == 1, l == 2, l == 3);
          ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
          prog->SetUniformi("uLayer", l);
          draw();
        }
        if (reference && in.NumLayers > 1)
        {
          // The front-most surface carries the proxy pixel it came from (target 1).
          unsigned int bufs[2] = { GL_NONE, GL_COLOR_ATTACHMENT1 };
          ostate->vtkglDrawBuffers(2, bufs);
          ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
          ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
          prog->SetUniformi("uLayer", MaxLayers);
          draw();
        }
        in.ProxyDepth->Deactivate();
        in.ProxyDistortion->Deactivate();
        ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        ostate->vtkglDisable(GL_DEPTH_TEST);
      }
      unbindTarget(2);
      endPass(SynthesisPass);
    }
  }
  else
  {
    in.Passes[SynthesisPass].Valid = false;
  }

  // ---- volume synthesis of the Reference colouring (ray marching, paper 4.3.1) ----
  const bool wantVolume = synthesize && reference && this->VolumeSynthesis && in.HasBounds;
  if (wantVolume)
  {
    std::vector<double> key = { in.ProxyVersion, double(vs.Model), p[0], p[1], p[2], f[0], f[1],
      f[2], u[0], u[1], u[2], vs.ViewAngle, vs.ParallelScale, double(vw), double(vh),
      double(this->VolumeSteps), this->SilhouetteThreshold };
    if (runPass(VolumeSynthesisPass, key))
    {
      const double* b = in.VolumeBounds;
      if (in.HasDistortion && in.PinholeVersion != in.ProxyVersion && readySynthProgram())
      {
        // The stored depth undistorted (eq. 3) into the proxy's pinhole image, once per proxy
        // set: the layer mesh drawn with the proxy pinhole camera as the view.
        if (!in.PinholeFBO)
        {
          in.PinholeFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
          in.PinholeFBO->SetContext(renWin);
        }
        in.PinholeMap = MakeTarget(renWin, in.Width, in.Height);
        in.PinholeFBO->Bind(GL_FRAMEBUFFER);
        in.PinholeFBO->AddColorAttachment(1, in.PinholeMap);
        in.PinholeFBO->AddDepthAttachment();
        unsigned int bufs[2] = { GL_NONE, GL_COLOR_ATTACHMENT1 };
        ostate->vtkglDrawBuffers(2, bufs);
        ostate->vtkglViewport(0, 0, in.Width, in.Height);
        ostate->vtkglDisable(GL_BLEND);
        ostate->vtkglDisable(GL_SCISSOR_TEST);
        ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        ostate->vtkglClearColor(-1.0f, -1.0f, -1.0f, -1.0f);
        ostate->vtkglDepthMask(GL_TRUE);
        ostate->vtkglClearDepth(1.0);
        ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        ostate->vtkglEnable(GL_DEPTH_TEST);
        ostate->vtkglDepthFunc(GL_LESS);
        ostate->vtkglDisable(GL_CULL_FACE);
        vtkShaderProgram* prog = in.SynthProgram;
        in.ProxyDepth->Activate();
        in.ProxyDistortion->Activate();
        prog->SetUniformi("uDepth", in.ProxyDepth->GetTextureUnit());
        prog->SetUniformi("uDistortion", in.ProxyDistortion->GetTextureUnit());
        prog->SetUniformi("uHasDistortion", 1);
        prog->SetUniformi("uNumLayers", in.NumLayers);
        prog->SetUniformi("uLayer", MaxLayers);
        prog->SetUniformf("uSilhouette", static_cast<float>(this->SilhouetteThreshold));
        const glm::dvec3 c(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
        const double radius =
          0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                  (b[5] - b[4]) * (b[5] - b[4]));
        const double dc = glm::length(c - in.ProxySpec.Position);
        prog->SetUniformf("uNear", static_cast<float>(std::max(dc - radius, 1e-3 * radius)));
        prog->SetUniformf("uFar", static_cast<float>(dc + 1.01 * radius));
        prog->SetUniformf("uFallbackDepth", static_cast<float>(dc));
        const float psize[2] = { float(in.Width), float(in.Height) };
        prog->SetUniform2f("uViewSize", psize);
        SetCameraUniforms(prog, 'P', proxyCam);
        SetCameraUniforms(prog, 'V', proxyCam);
        prog->SetUniformi("uVModel", 0); // the pinhole of the distortion camera
        drawMesh(prog);
        in.ProxyDepth->Deactivate();
        in.ProxyDistortion->Deactivate();
        ostate->vtkglDisable(GL_DEPTH_TEST);
        in.PinholeFBO->RemoveColorAttachments(2);
        in.PinholeFBO->RemoveDepthAttachment();
        in.PinholeVersion = in.ProxyVersion;
      }
      if (in.PinholeMap && makeQuad(in.VolumeQuad, WithCommon(ProxySynthesisVolume_fs)))
      {
        bindTarget({ ensure(in.VolumeColor), ensure(in.VolumeDepth) }, false);
        vtkShaderProgram* prog = in.VolumeQuad->Program;
        SetCameraUniforms(prog, 'P', proxyCam);
        if (in.HasDistortion)
        {
          prog->SetUniformi("uPModel", 0); // march against the pinhole map
        }
        SetCameraUniforms(prog, 'V', viewCam);
        in.PinholeMap->Activate();
        in.ProxyReference->Activate();
        prog->SetUniformi("uPinhole", in.PinholeMap->GetTextureUnit());
        prog->SetUniformi("uReference", in.ProxyReference->GetTextureUnit());
        const float psize[2] = { float(in.Width), float(in.Height) };
        prog->SetUniform2f("uProxySize", psize);
        const float vsize[2] = { float(vw), float(vh) };
        prog->SetUniform2f("uViewSize", vsize);
        const float bmin[3] = { float(b[0]), float(b[2]), float(b[4]) };
        const float bmax[3] = { float(b[1]), float(b[3]), float(b[5]) };
        prog->SetUniform3f("uBoundsMin", bmin);
        prog->SetUniform3f("uBoundsMax", bmax);
        prog->SetUniformi("uSteps", this->VolumeSteps);
        // A sample still meets the stored surface up to three steps behind it (a crossing
        // cannot be stepped over); deeper it is behind a silhouette and the march goes on.
        const double diag = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) +
          (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
        prog->SetUniformf("uThickness", static_cast<float>(3.0 * diag / this->VolumeSteps));
        in.VolumeQuad->Render();
        in.PinholeMap->Deactivate();
        in.ProxyReference->Deactivate();
        unbindTarget(2);
      }
      endPass(VolumeSynthesisPass);
    }
  }
  else
  {
    in.Passes[VolumeSynthesisPass].Valid = false;
  }
  vtkTextureObject* geometry = identity ? in.ProxyDepth.Get() : in.SynthDepth.Get();
  const bool haveGeometry = layers && geometry;
  const double geometryVersion =
    identity ? in.ProxyVersion : 1e6 * in.ProxyVersion + in.Passes[SynthesisPass].Version;

  auto fullScreen = [&](std::unique_ptr<vtkOpenGLQuadHelper>& quad) {
    vtkShaderProgram* prog = quad->Program;
    geometry->Activate();
    prog->SetUniformi("uDepth", geometry->GetTextureUnit());
    prog->SetUniformi("uNumLayers", in.NumLayers);
    SetCameraUniforms(prog, 'P', proxyCam);
    SetCameraUniforms(prog, 'V', viewCam);
    return prog;
  };
  auto bindNormals = [&](vtkShaderProgram* prog) {
    for (int l = 0; l < MaxLayers; ++l)
    {
      vtkTextureObject* t = in.Normals[std::min(l, in.NumLayers - 1)];
      if (l < in.NumLayers)
      {
        t->Activate();
      }
      const std::string name = "uNormals" + std::to_string(l);
      prog->SetUniformi(name.c_str(), t->GetTextureUnit());
    }
  };
  auto unbindNormals = [&]() {
    for (int l = 0; l < in.NumLayers; ++l)
    {
      in.Normals[l]->Deactivate();
    }
  };

  // ---- normals from depth ----
  const bool wantLighting = this->Relighting && haveGeometry;
  const bool wantAO = this->AmbientOcclusion && haveGeometry;
  const bool wantEnhance = this->Enhancement && haveGeometry;
  const bool wantNormals = wantLighting || wantAO;
  if (wantNormals)
  {
    std::vector<double> key = { identity ? 1.0 : 0.0, geometryVersion, double(vs.Model),
      viewCam.PixelsPerPlaneUnit(), double(vw), double(vh) };
    if (runPass(NormalsPass, key) && makeQuad(in.NormalsQuad, WithCommon(ProxyNormals_fs)))
    {
      vtkShaderProgram* prog = fullScreen(in.NormalsQuad);
      for (int l = 0; l < in.NumLayers; ++l)
      {
        bindTarget({ ensure(in.Normals[l]) }, false);
        prog->SetUniformi("uLayer", l);
        in.NormalsQuad->Render();
        unbindTarget(1);
      }
      geometry->Deactivate();
      endPass(NormalsPass);
    }
  }
  const double normalsVersion = in.Passes[NormalsPass].Version;

  // ---- ambient occlusion ----
  if (wantAO)
  {
    std::vector<double> key = { normalsVersion, geometryVersion, double(this->AOMethod),
      this->AORadius, this->AOStrength };
    if (runPass(AmbientOcclusionPass, key) &&
      makeQuad(in.AOQuad, WithCommon(ProxyAmbientOcclusion_fs)))
    {
      bindTarget({ ensure(in.AO) }, false);
      vtkShaderProgram* prog = fullScreen(in.AOQuad);
      bindNormals(prog);
      prog->SetUniformi("uMethod", this->AOMethod);
      prog->SetUniformf("uRadius", static_cast<float>(std::max(this->AORadius, 1e-6)));
      prog->SetUniformf("uStrength", static_cast<float>(this->AOStrength));
      in.AOQuad->Render();
      unbindNormals();
      geometry->Deactivate();
      unbindTarget(1);
      endPass(AmbientOcclusionPass);
    }
  }
  else
  {
    in.Passes[AmbientOcclusionPass].Valid = false;
  }

  // ---- lighting ----
  if (wantLighting)
  {
    std::vector<double> key = { normalsVersion, geometryVersion, this->SpecularPower };
    if (runPass(LightingPass, key) && makeQuad(in.LightingQuad, WithCommon(ProxyLighting_fs)))
    {
      bindTarget({ ensure(in.Diffuse), ensure(in.Specular) }, false);
      vtkShaderProgram* prog = fullScreen(in.LightingQuad);
      bindNormals(prog);
      prog->SetUniformf("uSpecularPower", static_cast<float>(this->SpecularPower));
      in.LightingQuad->Render();
      unbindNormals();
      geometry->Deactivate();
      unbindTarget(2);
      endPass(LightingPass);
    }
  }
  else
  {
    in.Passes[LightingPass].Valid = false;
  }
  if (!wantNormals)
  {
    in.Passes[NormalsPass].Valid = false;
  }

  // ---- enhancement ----
  if (wantEnhance)
  {
    std::vector<double> key = { geometryVersion, this->EnhancementContrast,
      this->EnhancementRadius };
    if (runPass(EnhancementPass, key) &&
      makeQuad(in.EnhanceQuad, WithCommon(ProxyEnhancement_fs)))
    {
      bindTarget({ ensure(in.Enhance) }, false);
      vtkShaderProgram* prog = fullScreen(in.EnhanceQuad);
      prog->SetUniformf("uRadius", static_cast<float>(std::max(this->EnhancementRadius, 1e-6)));
      prog->SetUniformf("uContrast", static_cast<float>(std::max(this->EnhancementContrast, 1e-3)));
      in.EnhanceQuad->Render();
      geometry->Deactivate();
      unbindTarget(1);
      endPass(EnhancementPass);
    }
  }
  else
  {
    in.Passes[EnhancementPass].Valid = false;
  }

  ostate->PopFramebufferBindings();

  // ---- composite (always) ----
  const bool drawable = identity || (synthesize && in.SynthDepth);
  if (drawable && makeQuad(in.CompositeQuad, ProxyComposite_fs))
  {
    runPass(CompositePass, { in.Passes[CompositePass].Version + 1.0 });
    vtkShaderProgram* prog = in.CompositeQuad->Program;
    ostate->vtkglViewport(vx, vy, vw, vh);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (this->Output == OutputEncodedDepth)
    {
      ostate->vtkglDisable(GL_BLEND);
    }
    else
    {
      ostate->vtkglEnable(GL_BLEND);
      ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    std::vector<vtkTextureObject*> active;
    auto bind = [&](const char* name, vtkTextureObject* t) {
      if (t)
      {
        t->Activate();
        active.push_back(t);
        prog->SetUniformi(name, t->GetTextureUnit());
      }
    };
    bind("uDepth", geometry);
    bind("uSource", identity ? nullptr : in.SynthSource.Get());
    bind("uReference", in.ProxyReference);
    bind("uDiffuse", wantLighting ? in.Diffuse.Get() : nullptr);
    bind("uSpecular", wantLighting ? in.Specular.Get() : nullptr);
    bind("uAO", wantAO ? in.AO.Get() : nullptr);
    bind("uEnhance", wantEnhance ? in.Enhance.Get() : nullptr);
    const bool volume = wantVolume && in.VolumeColor;
    bind("uVolume", volume ? in.VolumeColor.Get() : nullptr);
    prog->SetUniformi("uVolumeOn", volume ? 1 : 0);
    const float psize[2] = { float(in.Width), float(in.Height) };
    prog->SetUniform2f("uProxySize", psize);
    prog->SetUniformi("uIdentity", identity ? 1 : 0);
    prog->SetUniformi("uNumLayers", haveGeometry ? in.NumLayers : 0);
    prog->SetUniformi("uColoring", reference ? 1 : 0);
    prog->SetUniformi("uOutput", this->Output);
    const float dr[2] = { float(this->DepthEncodingRange[0]), float(this->DepthEncodingRange[1]) };
    prog->SetUniform2f("uDepthRange", dr);
    prog->SetUniformi("uLighting", wantLighting ? 1 : 0);
    prog->SetUniformi("uAOOn", wantAO ? 1 : 0);
    prog->SetUniformi("uEnhanceOn", wantEnhance ? 1 : 0);
    prog->SetUniformf("uAmbient", static_cast<float>(this->Ambient));
    prog->SetUniformf("uDiffuseK", static_cast<float>(this->Diffuse));
    prog->SetUniformf("uSpecularK", static_cast<float>(this->Specular));
    prog->SetUniformf("uEnhanceStrength", static_cast<float>(this->EnhancementStrength));
    float colors[MaxLayers][3];
    float opacities[MaxLayers];
    for (int l = 0; l < MaxLayers; ++l)
    {
      double c[3] = { 1.0, 1.0, 1.0 };
      const auto& lc = in.LayerColors;
      if (static_cast<int>(lc.size()) >= 3 * (l + 1) && lc[3 * l] >= 0.0)
      {
        std::copy(lc.begin() + 3 * l, lc.begin() + 3 * l + 3, c);
      }
      else if (in.GenColors.size() >= 3 * 256 && l < static_cast<int>(in.IsoValues.size()))
      {
        const double span = in.GenRange[1] - in.GenRange[0];
        const double x = span > 0.0 ? (in.IsoValues[l] - in.GenRange[0]) / span : 0.0;
        const int idx = std::min(255, std::max(0, static_cast<int>(std::lround(x * 255.0))));
        std::copy(in.GenColors.begin() + 3 * idx, in.GenColors.begin() + 3 * idx + 3, c);
      }
      const auto& lo = in.LayerOpacities;
      double a = in.NumLayers > 1 ? 0.5 : 1.0;
      if (static_cast<int>(lo.size()) > l && lo[l] >= 0.0)
      {
        a = std::min(1.0, lo[l]);
      }
      for (int k = 0; k < 3; ++k)
      {
        colors[l][k] = static_cast<float>(c[k]);
      }
      opacities[l] = static_cast<float>(a);
    }
    prog->SetUniform3fv("uLayerColor", MaxLayers, colors);
    prog->SetUniform1fv("uLayerOpacity", MaxLayers, opacities);
    in.CompositeQuad->Render();
    for (vtkTextureObject* t : active)
    {
      t->Deactivate();
    }
    endPass(CompositePass);
  }
  if (this->CheckTargets)
  {
    this->CheckTargets = false;
    int bad = 0;
    std::vector<float> pixels;
    auto scan = [&](vtkTextureObject* t) {
      if (!t)
      {
        return;
      }
      pixels.assign(4 * static_cast<size_t>(t->GetWidth()) * t->GetHeight(), 0.0f);
      t->Activate();
      glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, pixels.data());
      t->Deactivate();
      for (float v : pixels)
      {
        bad += std::isfinite(v) ? 0 : 1;
      }
    };
    if (synthesize)
    {
      scan(in.SynthDepth);
      scan(reference ? in.SynthSource.Get() : nullptr);
    }
    for (int l = 0; wantNormals && l < in.NumLayers; ++l)
    {
      scan(in.Normals[l]);
    }
    scan(wantAO ? in.AO.Get() : nullptr);
    scan(wantLighting ? in.Diffuse.Get() : nullptr);
    scan(wantLighting ? in.Specular.Get() : nullptr);
    scan(wantEnhance ? in.Enhance.Get() : nullptr);
    scan(wantVolume ? in.VolumeColor.Get() : nullptr);
    scan(wantVolume ? in.VolumeDepth.Get() : nullptr);
    this->NonFiniteTargetValues = bad;
  }
  ostate->Pop();
}

double vtkProxyImageMapper::GetPredictedRotationError(double degrees) const
{
  const auto& a = this->RadialityAngles;
  if (a.empty())
  {
    return 0.0;
  }
  // Pixels with an angle above 90 - degrees (at least one, so 0 degrees predicts 0).
  const auto it = std::upper_bound(a.begin(), a.end(), 90.0 - degrees);
  const double over = static_cast<double>(a.end() - it);
  // Silhouette pixels (90) do not count before any rotation.
  return degrees <= 0.0 ? 0.0 : over / static_cast<double>(a.size());
}

void vtkProxyImageMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Coloring: " << this->Coloring << "\n";
  os << indent << "Relighting: " << this->Relighting << "\n";
  os << indent << "AmbientOcclusion: " << this->AmbientOcclusion << " (method " << this->AOMethod
     << ", radius " << this->AORadius << ", strength " << this->AOStrength << ")\n";
  os << indent << "Enhancement: " << this->Enhancement << " (lambda " << this->EnhancementStrength
     << ", gamma " << this->EnhancementContrast << ")\n";
  os << indent << "PassesRun: " << this->GetPassesRun() << "\n";
  os << indent << "ShadersCompiled: " << this->ShadersCompiled << "\n";
}
