/**
 * @class   vtkProxyPredictColors
 * @brief   Predict Colors: the CPU path of colour prediction (paper section 6.3). From proxies
 *          that carry a colour model (the output of Color Model) and a new opacity map, it
 *          outputs the proxies plus a `Predicted` premultiplied RGBA point array.
 *
 * For each pixel, the attenuation distribution under the new map is estimated from the stored
 * one (`Attenuation`, made with the generating map `GenerationOpacityTable`) by Propagation
 * (linear: the paper's method as we read it; layered; mixed, the default; see
 * AttenuationPropagation.h), the nearest centroid k is found (eq. 10), and
 * c = c_k + J_k (a' - a_k); alpha = sum a'. Colours are clamped to [0, 1]; the fraction of
 * visible pixels that needed clamping (a measure of extrapolation) is in ClampedFraction and
 * in the field data `PredictionClampedFraction`. Intervals that the generating map left
 * transparent but the new map does not cannot be predicted; they are counted
 * (`PredictionUnknownIntervals`) and warned about.
 *
 * Without a ScalarOpacityFunction the generating map is used (the model's own reproduction).
 */
#ifndef vtkProxyPredictColors_h
#define vtkProxyPredictColors_h

#include "vtkImageAlgorithm.h"
#include "vtkProxyImagesModelModule.h" // for export macro

class vtkPiecewiseFunction;

class VTKPROXYIMAGESMODEL_EXPORT vtkProxyPredictColors : public vtkImageAlgorithm
{
public:
  static vtkProxyPredictColors* New();
  vtkTypeMacro(vtkProxyPredictColors, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Propagations
  {
    LINEAR = 0,
    LAYERED = 1,
    MIXED = 2
  };

  ///@{
  /// The new opacity map (opacity per ScalarOpacityUnitDistance, as the generator's).
  virtual void SetScalarOpacityFunction(vtkPiecewiseFunction*);
  vtkGetObjectMacro(ScalarOpacityFunction, vtkPiecewiseFunction);
  ///@}

  ///@{
  /// Propagation method: LINEAR (paper), LAYERED or MIXED (default).
  vtkSetClampMacro(Propagation, int, 0, 2);
  vtkGetMacro(Propagation, int);
  ///@}

  ///@{
  /// Front-to-back order of the intervals for LAYERED: 0 ascending scalar (default), 1 descending.
  vtkSetClampMacro(LayerOrder, int, 0, 1);
  vtkGetMacro(LayerOrder, int);
  ///@}

  ///@{
  /// Use the pruned nearest-centroid search (default on; off: full scan, for comparison).
  vtkSetMacro(PrunedSearch, bool);
  vtkGetMacro(PrunedSearch, bool);
  ///@}

  ///@{
  /// Results of the last prediction: fraction of visible pixels clamped, seconds of the
  /// prediction proper (propagation, search, linear model), centroid distances evaluated per
  /// visible pixel.
  vtkGetMacro(ClampedFraction, double);
  vtkGetMacro(PredictionSeconds, double);
  vtkGetMacro(EvaluationsPerPixel, double);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkProxyPredictColors();
  ~vtkProxyPredictColors() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkPiecewiseFunction* ScalarOpacityFunction = nullptr;
  int Propagation = MIXED;
  int LayerOrder = 0;
  bool PrunedSearch = true;
  double ClampedFraction = 0.0;
  double PredictionSeconds = 0.0;
  double EvaluationsPerPixel = 0.0;

private:
  vtkProxyPredictColors(const vtkProxyPredictColors&) = delete;
  void operator=(const vtkProxyPredictColors&) = delete;
};

#endif
