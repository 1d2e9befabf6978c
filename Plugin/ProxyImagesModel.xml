<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ColorModel" class="vtkProxyColorModel" label="Color Model">
      <Documentation
        long_help="Fits the cluster colour model (k-means of attenuation distributions, a colour and a linear model per cluster) from training proxy images, so colours can be predicted for new opacity maps from proxies alone."
        short_help="Trains the transfer-function proxy: a cluster colour model.">
        Takes one or more proxy data sets made by Proxy Images from the same camera and
        intervals with different opacity maps (and one colour map). Their Attenuation arrays
        are the model's inputs and their Reference colours its outputs. The attenuation
        distributions are clustered with k-means (k-means++ seeding with a fixed Random Seed,
        so the fit is deterministic); each cluster gets its mean colour and a 3xL Jacobian J
        fitted by ridge-regularised least squares (c = c_k + J (a - a_k), paper eq. 8-9). By
        default (Model Form Residual) J is fitted as a correction to the interval-colour
        rebuild and shrunk towards the global fit, so the model does not lose to that physics
        on unseen maps nor degrade as K grows; Model Form Paper is the paper's model.
        The output is the first input's proxies with the model attached as field data
        (ColorModel: K tuples of 4L+3 floats; ColorModelShape, ColorModelIntervalEdges), which
        the Proxy Image bundle writer saves with the proxies. Show it with the Proxy Image
        representation to predict colours from the display's opacity map, or use Predict
        Colors in scripts.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
        multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>
          The training proxy data sets (outputs of Proxy Images with Attenuation and Reference),
          all from the same camera, image size and interval edges. Different cameras or
          intervals are refused with an error.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfClusters" command="SetNumberOfClusters"
        number_of_elements="1" default_values="24" label="Number Of Clusters">
        <IntRangeDomain name="range" min="1" max="1024" />
        <Documentation>
          K, the number of k-means clusters. Fewer are kept when the training set holds fewer
          distinct attenuation distributions (with a warning).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed" number_of_elements="1"
        default_values="1" label="Random Seed">
        <Documentation>
          Seed of the k-means++ seeding and of the k-means sample. The same inputs and seed give
          the same model.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
        number_of_elements="1" default_values="30" label="Maximum Iterations"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Most k-means (Lloyd) iterations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleSize" command="SetSampleSize" number_of_elements="1"
        default_values="65536" label="Sample Size" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Visible training pixels k-means clusters (drawn deterministically from Random Seed;
          0 means all). The per-cluster regression always uses every training pixel.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Ridge" command="SetRidge" number_of_elements="1"
        default_values="0.0001" label="Ridge" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Relative ridge term of the per-cluster least squares: lambda = Ridge * trace(C)/L +
          1e-10, C the cluster's attenuation covariance. It keeps rank-deficient clusters
          finite (directions with no variance get zero slope).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TrainingAttenuation" command="SetTrainingAttenuation"
        number_of_elements="1" default_values="1" label="Training Attenuation">
        <EnumerationDomain name="enum">
          <Entry text="Generated" value="0" />
          <Entry text="Propagated" value="1" />
        </EnumerationDomain>
        <Documentation>
          Generated: each training colour is paired with its own image's Attenuation.
          Propagated: it is paired with the first input's Attenuation propagated to that
          image's opacity map (what prediction will see), so the fit also corrects the
          propagation's error.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Propagation" command="SetPropagation" number_of_elements="1"
        default_values="2" label="Propagation">
        <EnumerationDomain name="enum">
          <Entry text="Linear (paper)" value="0" />
          <Entry text="Layered" value="1" />
          <Entry text="Mixed" value="2" />
        </EnumerationDomain>
        <Documentation>
          How Propagated training estimates attenuation under another opacity map (see Predict
          Colors); use the same method for prediction.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ModelForm" command="SetModelForm" number_of_elements="1"
        default_values="1" label="Model Form">
        <EnumerationDomain name="enum">
          <Entry text="Paper" value="0" />
          <Entry text="Residual" value="1" />
        </EnumerationDomain>
        <Documentation>
          Residual (default): each cluster's linear model is fitted as a correction to the
          model-free interval-colour rebuild (sum over intervals of the attenuation times the
          generating colour map at the interval's centre) and its slope is shrunk towards the
          global fit (Shrinkage); what the training images cannot determine falls back to that
          physics, so the model does not lose to it on unseen maps and does not degrade as K
          grows. Paper: the paper's model (eq. 8-9, each cluster fitted from scratch, no
          shrinkage), kept for comparison. Both are stored in the same form (ColorModelForm
          says which); prediction, the GLSL pass and bundles treat them alike.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Shrinkage" command="SetShrinkage" number_of_elements="1"
        default_values="0.2" label="Shrinkage" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Residual form: how strongly each cluster's slope is pulled towards the global (K = 1)
          fit, as pseudo-pixels of the global fit per cluster in units of the mean cluster
          size N/K (small clusters shrink most). 0: no shrinkage. Ignored by the Paper form.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ValidateClusters" command="SetValidateClusters"
        number_of_elements="1" default_values="0" label="Validate Clusters"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Choose K by leave-one-image-out validation on the training images: each candidate K
          (1, 2, 4, 8, 16, 24, 32, 48 below Number Of Clusters, and Number Of Clusters itself)
          is fitted on all training images but one and scored on the one left out; the best
          held-out PSNR wins (recorded in ColorModelValidation). Costs one fit per candidate
          and image. Needs two or more training images (otherwise a warning, and Number Of
          Clusters is used).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Proxy Images" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="PredictColors" class="vtkProxyPredictColors" label="Predict Colors">
      <Documentation
        long_help="Predicts the volume rendering under a new opacity map from proxies that carry a colour model (CPU path for scripts and batch jobs)."
        short_help="Colour prediction under a new opacity map from the colour model.">
        For each pixel the attenuation distribution under the new opacity map is estimated from
        the stored Attenuation and the generating map (Propagation), the nearest cluster
        centroid is found and its linear model gives the colour; alpha is the estimated
        opacity. The output is the input plus a Predicted RGBA point array (premultiplied,
        clamped to [0, 1]); the field data PredictionClampedFraction says how often clamping
        was needed, PredictionUnknownIntervals lists intervals the generating map left
        transparent that the new map shows (they cannot be predicted).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>Proxies with a colour model (the output of Color Model, or a bundle of it).</Documentation>
      </InputProperty>
      <ProxyProperty name="ScalarOpacityFunction" command="SetScalarOpacityFunction"
        label="Scalar Opacity Function">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>
          The new opacity map (a piecewise function, opacity per Scalar Opacity Unit Distance as
          for Proxy Images). None: the generating map.
        </Documentation>
      </ProxyProperty>
      <IntVectorProperty name="Propagation" command="SetPropagation" number_of_elements="1"
        default_values="2" label="Propagation">
        <EnumerationDomain name="enum">
          <Entry text="Linear (paper)" value="0" />
          <Entry text="Layered" value="1" />
          <Entry text="Mixed" value="2" />
        </EnumerationDomain>
        <Documentation>
          Estimate of the attenuation under the new map. Linear: each interval scaled by its
          opacity ratio (the paper's method as we read it). Layered: intervals as nested layers
          in Layer Order (exact for nested structures). Mixed: intervals mixed evenly along the
          ray (exact for a well-mixed medium). See Documentation/colour-model.md.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LayerOrder" command="SetLayerOrder" number_of_elements="1"
        default_values="0" label="Layer Order" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Ascending" value="0" />
          <Entry text="Descending" value="1" />
        </EnumerationDomain>
        <Documentation>Front-to-back order of the intervals for Layered propagation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PrunedSearch" command="SetPrunedSearch" number_of_elements="1"
        default_values="1" label="Pruned Search" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Exact nearest-centroid search pruned by a projection bound (on) or a full scan (off,
          for comparison); both give the same colours.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Proxy Images" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
