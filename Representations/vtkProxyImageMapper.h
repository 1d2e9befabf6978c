/**
 * @class   vtkProxyImageMapper
 * @brief   Draws a proxy image data set through a small graph of GLSL passes.
 *
 * The input is a proxy image data set (Documentation/architecture.md). Each frame runs only the
 * passes that the display calls for, each pass keyed on the inputs it depends on:
 *
 * - view synthesis (layers): when the view camera is not the generating camera (or the proxies
 *   come from the volume distortion camera, which is always undistorted), each depth layer is
 *   undistorted (paper eq. 3) and reprojected (eq. 4) as a mesh in a vertex shader;
 * - normals from depth: when relighting or ambient occlusion is on;
 * - ambient occlusion: when AmbientOcclusion is on (anisotropic eq. 5 or Unsharp Mask);
 * - lighting: when Relighting is on (Blinn-Phong, headlight);
 * - enhancement: when Enhancement is on (eq. 11);
 * - composite: always, into the view.
 *
 * A pass that is off is not compiled, allocated or run; a pass reruns only when its key
 * changes. GetPassRuns() and GetShadersCompiled() count what happened, for tests.
 * Up to four depth layers (the first four isovalues) are used.
 */
#ifndef vtkProxyImageMapper_h
#define vtkProxyImageMapper_h

#include "vtkMapper.h"
#include "vtkProxyImagesRepresentationsModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKPROXYIMAGESREPRESENTATIONS_EXPORT vtkProxyImageMapper : public vtkMapper
{
public:
  static vtkProxyImageMapper* New();
  vtkTypeMacro(vtkProxyImageMapper, vtkMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The passes of the graph, in the order they run.
  enum Pass
  {
    SynthesisPass = 0,
    NormalsPass,
    AmbientOcclusionPass,
    LightingPass,
    EnhancementPass,
    CompositePass,
    NumberOfPasses
  };

  enum ColoringMode
  {
    ColorByLayers = 0,
    ColorByReference = 1
  };

  enum OutputMode
  {
    OutputColor = 0,
    OutputEncodedDepth = 1
  };

  enum AOMethodType
  {
    AOAnisotropic = 0,
    AOUnsharpMask = 1
  };

  void Render(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* win) override;

  /// The bounds of the volume the proxies were made from (field data VolumeBounds).
  double* GetBounds() override;
  using vtkMapper::GetBounds;

  ///@{
  /// What colours the proxies: the depth layers (LayerColors, LayerOpacities) or the stored
  /// Reference volume rendering.
  vtkSetClampMacro(Coloring, int, ColorByLayers, ColorByReference);
  vtkGetMacro(Coloring, int);
  ///@}

  ///@{
  /// Colour (RGB) and opacity of each depth layer. Missing entries default to the generating
  /// colour map at the layer's isovalue (GenerationColorTable) and an opacity of 1 for a single
  /// layer, 0.5 for several.
  void SetNumberOfLayerColors(int n);
  void SetLayerColor(int i, double r, double g, double b);
  void SetNumberOfLayerOpacities(int n);
  void SetLayerOpacity(int i, double a);
  ///@}

  ///@{
  /// Relighting from depth normals with the headlight, Blinn-Phong.
  vtkSetMacro(Relighting, bool);
  vtkGetMacro(Relighting, bool);
  vtkSetMacro(Ambient, double);
  vtkSetMacro(Diffuse, double);
  vtkSetMacro(Specular, double);
  vtkSetMacro(SpecularPower, double);
  ///@}

  ///@{
  /// Proxy ambient occlusion.
  vtkSetMacro(AmbientOcclusion, bool);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkSetClampMacro(AOMethod, int, AOAnisotropic, AOUnsharpMask);
  vtkSetMacro(AORadius, double);
  vtkSetMacro(AOStrength, double);
  ///@}

  ///@{
  /// Depth-aware enhancement (eq. 11): lambda, gamma and the kernel radius (world units).
  vtkSetMacro(Enhancement, bool);
  vtkSetMacro(EnhancementStrength, double);
  vtkSetMacro(EnhancementContrast, double);
  vtkSetMacro(EnhancementRadius, double);
  ///@}

  ///@{
  /// Largest depth slope (depth change per pixel footprint) that the synthesis mesh bridges;
  /// steeper steps are treated as silhouettes and left open.
  vtkSetMacro(SilhouetteThreshold, double);
  ///@}

  ///@{
  /// Output: colour, or the front depth encoded in 24 bits over DepthEncodingRange (tests).
  vtkSetClampMacro(Output, int, OutputColor, OutputEncodedDepth);
  vtkSetVector2Macro(DepthEncodingRange, double);
  ///@}

  ///@{
  /// Counters since the last ResetCounters().
  int GetPassRuns(int pass) const;
  int GetPassesRun() const;
  int GetShadersCompiled() const { return this->ShadersCompiled; }
  /// Passes run in the last frame (bit i set for Pass i).
  int GetLastFramePasses() const { return this->LastFramePasses; }
  /// Whether the last frame synthesized the view (1) or showed the proxies as they are (0).
  int GetLastFrameSynthesized() const { return this->LastFrameSynthesized; }
  void ResetCounters();
  ///@}

protected:
  vtkProxyImageMapper();
  ~vtkProxyImageMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  int Coloring = ColorByLayers;
  bool Relighting = false;
  double Ambient = 0.0;
  double Diffuse = 1.0;
  double Specular = 0.0;
  double SpecularPower = 100.0;
  bool AmbientOcclusion = false;
  int AOMethod = AOAnisotropic;
  double AORadius = 4.0;
  double AOStrength = 0.8;
  bool Enhancement = false;
  double EnhancementStrength = 0.5;
  double EnhancementContrast = 1.0;
  double EnhancementRadius = 4.0;
  double SilhouetteThreshold = 8.0;
  int Output = OutputColor;
  double DepthEncodingRange[2] = { 0.0, 1.0 };

  int ShadersCompiled = 0;
  int LastFramePasses = 0;
  int LastFrameSynthesized = 0;

private:
  vtkProxyImageMapper(const vtkProxyImageMapper&) = delete;
  void operator=(const vtkProxyImageMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
