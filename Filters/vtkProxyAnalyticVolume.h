/**
 * @class   vtkProxyAnalyticVolume
 * @brief   Built-in analytic volumes with known structure, for demos, tests and benchmarks.
 *
 * Shapes (float scalars named "Scalars", spacing and origin as set):
 * - SPHERE_DISTANCE: the distance to the volume's centre, so the isovalue R is an exact sphere.
 * - NESTED_SHELLS: a head-like phantom in [0, 1]: a dense outer shell (0.9), a soft interior
 *   (about 0.4, gently modulated) and an off-centre dense core (0.75), smooth transitions.
 *   Nested, non-interleaved structures: the case the layered opacity model is exact for.
 * - ASYMMETRIC_BLOBS: anisotropic Gaussian blobs placed without symmetry, values in [0, 1],
 *   so views from different sides differ (for rotation tests).
 */
#ifndef vtkProxyAnalyticVolume_h
#define vtkProxyAnalyticVolume_h

#include "vtkImageAlgorithm.h"
#include "vtkProxyImagesFiltersModule.h" // for export macro

class VTKPROXYIMAGESFILTERS_EXPORT vtkProxyAnalyticVolume : public vtkImageAlgorithm
{
public:
  static vtkProxyAnalyticVolume* New();
  vtkTypeMacro(vtkProxyAnalyticVolume, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Shapes
  {
    SPHERE_DISTANCE = 0,
    NESTED_SHELLS = 1,
    ASYMMETRIC_BLOBS = 2
  };

  ///@{
  /// Which volume (default NESTED_SHELLS).
  vtkSetMacro(Shape, int);
  vtkGetMacro(Shape, int);
  ///@}

  ///@{
  /// Number of points along each axis, 2..1024 (default 96 96 96).
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /// Spacing and origin of the grid.
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  /// The analytic value at normalised coordinates u in [-1, 1]^3 (for tests).
  static double Evaluate(int shape, double u, double v, double w, const double halfSize[3]);

protected:
  vtkProxyAnalyticVolume();
  ~vtkProxyAnalyticVolume() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = NESTED_SHELLS;
  int Dimensions[3] = { 96, 96, 96 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };

private:
  vtkProxyAnalyticVolume(const vtkProxyAnalyticVolume&) = delete;
  void operator=(const vtkProxyAnalyticVolume&) = delete;
};

#endif
