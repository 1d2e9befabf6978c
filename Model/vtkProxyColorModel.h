/**
 * @class   vtkProxyColorModel
 * @brief   Color Model: fits the cluster colour model of paper section 6.2 from training proxy
 *          images, and attaches it to the first input's proxies.
 *
 * Inputs (one port, repeatable): proxy data sets made by Proxy Images from the same camera and
 * intervals with different opacity maps (and the same colour map). Their `Attenuation` arrays
 * are the inputs of the model and their `Reference` RGB the colours. The model (k-means with
 * k-means++ seeding and a fixed RandomSeed; per-cluster centroid colour and 3xL Jacobian by
 * ridge-regularised least squares) is stored as field data of the output, which is otherwise
 * the first input's proxies; see Contract/ProxyFieldData.h and Documentation/colour-model.md.
 *
 * TrainingAttenuation: GENERATED pairs each training colour with its own image's attenuation;
 * PROPAGATED pairs it with the first input's attenuation propagated to that image's opacity
 * map (with Propagation), i.e. with what prediction will see, so the fit also learns to
 * correct the propagation's error.
 *
 * ModelForm: RESIDUAL (default) fits the clusters' linear models as a correction to the
 * interval-colour rebuild sum_k a_k B_k (B_k: the generating colour map, GenerationColorTable,
 * at interval k's centre), each cluster's slope shrunk towards the global fit by Shrinkage;
 * PAPER is the paper's eq. 8-9 from scratch (no shrinkage), kept for comparison. Both are
 * stored in the same packed form (ColorModelForm records which). ValidateClusters picks K by
 * leave-one-image-out validation on the training images among 1, 2, 4, 8, 16, 24, 32, 48 up to
 * NumberOfClusters (ColorModelValidation records the held-out PSNR of each).
 *
 * Errors (vtkErrorMacro, empty output): no input, inputs from different cameras, image sizes
 * or interval edges, a missing Attenuation or Reference, a training colour outside [0, 1] or
 * NaN, no visible pixel.
 */
#ifndef vtkProxyColorModel_h
#define vtkProxyColorModel_h

#include "vtkImageAlgorithm.h"
#include "vtkProxyImagesModelModule.h" // for export macro

class VTKPROXYIMAGESMODEL_EXPORT vtkProxyColorModel : public vtkImageAlgorithm
{
public:
  static vtkProxyColorModel* New();
  vtkTypeMacro(vtkProxyColorModel, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModelForms
  {
    PAPER = 0,
    RESIDUAL = 1
  };

  enum TrainingAttenuations
  {
    GENERATED = 0,
    PROPAGATED = 1
  };

  ///@{
  /// Number of clusters K (1..1024, default 24). Fewer are kept when the training set has
  /// fewer distinct attenuation distributions.
  vtkSetClampMacro(NumberOfClusters, int, 1, 1024);
  vtkGetMacro(NumberOfClusters, int);
  ///@}

  ///@{
  /// Seed of k-means++ and of the k-means sample (default 1): the fit is deterministic.
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// Most Lloyd iterations (default 30).
  vtkSetClampMacro(MaximumIterations, int, 1, 1000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Visible training pixels k-means runs on (drawn deterministically; default 65536; 0: all).
  /// The regression always uses every training pixel.
  vtkSetClampMacro(SampleSize, int, 0, VTK_INT_MAX);
  vtkGetMacro(SampleSize, int);
  ///@}

  ///@{
  /// Relative ridge term of the per-cluster least squares (default 1e-4 of the mean variance).
  vtkSetClampMacro(Ridge, double, 0.0, 1.0);
  vtkGetMacro(Ridge, double);
  ///@}

  ///@{
  /// GENERATED or PROPAGATED (default); see the class documentation.
  vtkSetClampMacro(TrainingAttenuation, int, 0, 1);
  vtkGetMacro(TrainingAttenuation, int);
  ///@}

  ///@{
  /// Propagation method of PROPAGATED training: 0 linear (paper), 1 layered, 2 mixed (default).
  vtkSetClampMacro(Propagation, int, 0, 2);
  vtkGetMacro(Propagation, int);
  ///@}

  ///@{
  /// PAPER or RESIDUAL (default); see the class documentation.
  vtkSetClampMacro(ModelForm, int, 0, 1);
  vtkGetMacro(ModelForm, int);
  ///@}

  ///@{
  /// Residual form: pseudo-pixels of the global fit per cluster, as a fraction of the mean
  /// cluster size (default 0.2; 0: no shrinkage; at most 1000).
  vtkSetClampMacro(Shrinkage, double, 0.0, 1000.0);
  vtkGetMacro(Shrinkage, double);
  ///@}

  ///@{
  /// Choose K by held-out validation on the training images (default off; needs at least two
  /// training images, otherwise NumberOfClusters is used with a warning).
  vtkSetMacro(ValidateClusters, vtkTypeBool);
  vtkGetMacro(ValidateClusters, vtkTypeBool);
  vtkBooleanMacro(ValidateClusters, vtkTypeBool);
  ///@}

  ///@{
  /// Timings and size of the last fit (FitSeconds includes the validation when it ran).
  vtkGetMacro(FitSeconds, double);
  vtkGetMacro(FittedClusters, int);
  ///@}

protected:
  vtkProxyColorModel();
  ~vtkProxyColorModel() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfClusters = 24;
  int RandomSeed = 1;
  int MaximumIterations = 30;
  int SampleSize = 65536;
  double Ridge = 1e-4;
  int TrainingAttenuation = PROPAGATED;
  int Propagation = 2;
  int ModelForm = RESIDUAL;
  double Shrinkage = 0.2;
  vtkTypeBool ValidateClusters = 0;
  double FitSeconds = 0.0;
  int FittedClusters = 0;

private:
  vtkProxyColorModel(const vtkProxyColorModel&) = delete;
  void operator=(const vtkProxyColorModel&) = delete;
};

#endif
