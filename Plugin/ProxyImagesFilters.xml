<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ProxyImages" class="vtkProxyImageGenerator" label="Proxy Images">
      <Documentation
        long_help="Generates proxy images (depth layers, distortion, attenuation per intensity interval, opacity and a reference volume rendering) of a volume, in one ray traversal."
        short_help="Proxy images of a volume for visualization by proxy.">
        Turns a vtkImageData volume into a proxy image data set: a W x H image whose point arrays are
        Depth (one component per isovalue, -1 where the ray misses), Distortion (volume distortion
        camera only), Attenuation (L components, the accumulated attenuation of each intensity
        interval, summing to Opacity), Opacity (1 - transmittance) and Reference (premultiplied
        linear RGBA volume rendering along the same rays). Field data records the camera, the
        interval edges, isovalues and sampling, so the proxies can be explored without the volume.
        With Camera Set Ring or Sphere the output is a multiblock data set of such proxy image
        data sets, one per view.
        The opacity map follows ParaView's convention: opacity per Scalar Opacity Unit Distance.
      </Documentation>

      <InputProperty command="SetInputConnection" name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain attribute_type="point" name="input_array" number_of_components="1" />
        <Documentation>
          The volume (vtkImageData with a one-component point-data array, at least 2 points along
          each axis). Any numeric type, spacing, origin and direction are honoured.
        </Documentation>
      </InputProperty>

      <StringVectorProperty command="SetInputArrayToProcess" element_types="0 0 0 0 2"
        label="Scalars" name="SelectInputScalars" number_of_elements="5">
        <ArrayListDomain attribute_type="Scalars" input_domain_name="input_array" name="array_list">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point-data array that is rendered (default: the active scalars).</Documentation>
      </StringVectorProperty>

      <IntVectorProperty command="SetCameraModel" default_values="0" name="CameraModel"
        label="Camera Model" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Perspective" value="0" />
          <Entry text="Orthographic" value="1" />
          <Entry text="Volume Distortion" value="2" />
        </EnumerationDomain>
        <Documentation>
          Perspective (pinhole, rays from the eye), Orthographic (parallel rays from the camera
          plane) or Volume Distortion (the paper's single-pole multi-perspective camera: deeper
          samples are pushed away from the pole at the image centre, revealing what silhouettes
          hide; the Distortion array records the displacement).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty command="SetCameraPosition" default_values="0 0 0" name="CameraPosition"
        label="Camera Position" number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>
          Camera position, as the render view's CameraPosition. When it equals the focal point (the
          default), the camera frames the volume as Reset Camera does, looking down -Z.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCameraFocalPoint" default_values="0 0 0"
        name="CameraFocalPoint" label="Camera Focal Point" number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Camera focal point, as the render view's CameraFocalPoint.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCameraViewUp" default_values="0 1 0" name="CameraViewUp"
        label="Camera View Up" number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Camera view up, as the render view's CameraViewUp.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCameraViewAngle" default_values="30" name="CameraViewAngle"
        label="Camera View Angle" number_of_elements="1">
        <DoubleRangeDomain max="179" min="1" name="range" />
        <Documentation>Vertical view angle in degrees (perspective and volume distortion).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCameraParallelScale" default_values="1"
        name="CameraParallelScale" label="Camera Parallel Scale" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>Half the image height in world units (orthographic camera).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDistortionStrength" default_values="0.5"
        name="DistortionStrength" label="Distortion Strength" number_of_elements="1">
        <DoubleRangeDomain max="4" min="0" name="range" />
        <Documentation>
          Strength k of the volume distortion camera: at great depth a ray is seen 1/(1+k) as far
          from the pole as a pinhole camera would see it. 0 is a pinhole camera.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CameraModel" value="2" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty command="SetCameraSet" default_values="0" name="CameraSet"
        label="Camera Set" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Single" value="0" />
          <Entry text="Ring" value="1" />
          <Entry text="Sphere" value="2" />
        </EnumerationDomain>
        <Documentation>
          Single: one proxy image data set at the camera (an image). Ring: Number Of Views views
          turned about the view up through the focal point by multiples of 360 / Number Of Views
          degrees, the camera above being view 0. Sphere: Number Of Views views spread evenly over
          the sphere about the focal point (a relaxed Fibonacci sphere; the camera above is view
          0; each view's up leans towards the camera's up). A set is a multiblock data set whose
          block i ("View i") is the proxy image data set of view i with its own field data, and
          whose field data holds CameraSet, NumberOfViews and Overscan.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetNumberOfViews" default_values="6" name="NumberOfViews"
        label="Number Of Views" number_of_elements="1">
        <IntRangeDomain max="256" min="1" name="range" />
        <Documentation>Number of views of a Ring or Sphere camera set (1 to 256).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CameraSet" value="0" inverse="1" />
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetOverscan" default_values="0.1" name="Overscan"
        label="Overscan" number_of_elements="1">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>
          Widening of every view of a Ring or Sphere set, a fraction of the frame (0 to 1):
          round(Overscan * W / 2) pixels are added on the left and right and round(Overscan * H /
          2) at the bottom and top, and the view angle (the parallel scale) grows with them, so the
          pixel pitch stays and the inner W x H pixels are those of the unwidened view. A turned
          view then does not reveal what the frame cut off. Each view's field data records its
          widened camera and size.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CameraSet" value="0" inverse="1" />
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty command="SetImageSize" default_values="512 512" name="ImageSize"
        label="Image Size" number_of_elements="2">
        <IntRangeDomain max="16384 16384" min="1 1" name="range" />
        <Documentation>Width and height of the proxy images in pixels (1 to 16384).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty command="SetIsoValue" label="Iso Values" name="IsoValues"
        number_of_elements="0" number_of_elements_per_command="1" repeat_command="1"
        set_number_command="SetNumberOfIsoValues" use_index="1">
        <ArrayRangeDomain name="scalar_range">
          <RequiredProperties>
            <Property function="Input" name="Input" />
            <Property function="ArraySelection" name="SelectInputScalars" />
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>
          Isovalues of the depth layers (zero or more). Each gives one component of Depth (and of
          Distortion for the volume distortion camera): the distance along the ray to its first
          crossing of the isovalue, -1 where the ray does not cross it.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty command="SetNumberOfIntervals" default_values="16" name="NumberOfIntervals"
        label="Number Of Intervals" number_of_elements="1">
        <IntRangeDomain max="64" min="1" name="range" />
        <Documentation>Number L of intensity intervals of the attenuation proxy (1 to 64).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetIntervalRange" default_values="0 0" name="IntervalRange"
        label="Interval Range" number_of_elements="2">
        <Documentation>
          Scalar range divided into intervals. An empty range (min &gt;= max, the default 0 0)
          means the input array's range. Values outside it count in the first or last interval.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetIntervalSpacing" default_values="0" name="IntervalSpacing"
        label="Interval Spacing" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Uniform" value="0" />
          <Entry text="Equal Count" value="1" />
          <Entry text="Equal Attenuation" value="2" />
        </EnumerationDomain>
        <Documentation>
          Uniform: intervals of equal width. Equal Count: edges at quantiles of the histogram of
          the voxels the opacity map makes visible (non-zero opacity), so each interval holds
          about as many visible voxels. Equal Attenuation: edges at quantiles of the histogram
          weighted by the alpha a sample of each value spends, so intervals are narrow where the
          rendering spends opacity and wide where the map is transparent (a later map that shows
          a range this one hides sees it through few, wide intervals: see
          UniformIntervalShare). Both fall back to uniform intervals for a constant volume or a
          map transparent at every value of the volume.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetUniformIntervalShare" default_values="0.2"
        name="UniformIntervalShare" label="Uniform Interval Share" number_of_elements="1">
        <DoubleRangeDomain name="range" min="0" max="0.99" />
        <Documentation>
          Equal Count and Equal Attenuation only: the share, in [0, 1), of the intervals' weight
          spread evenly over the volume's values, so that ranges the opacity map hides keep about
          UniformIntervalShare * NumberOfIntervals intervals for a later map that shows them.
          0: none (the intervals follow the map alone). The default 0.2 was chosen by
          measurement (Documentation/user-guide-generator.md).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetAttenuationExponent" default_values="0.25"
        name="AttenuationExponent" label="Attenuation Exponent" number_of_elements="1">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>
          Equal Attenuation only: the edges sit at quantiles of the attenuation density (voxels
          weighted by the alpha a sample of their value spends) raised to this exponent. 1: equal
          attenuation in every interval, which makes the intervals over sparsely weighted values
          so wide that their error dominates (measured: 8 to 19 dB worse than uniform
          intervals). The default 0.25 was chosen by measurement, near 1/3 (the squared-error
          optimum for a colour that changes smoothly with the value).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty command="SetDepthSegments" default_values="0" name="DepthSegments"
        label="Depth Segments" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Off" value="0" />
          <Entry text="Interval Runs" value="1" />
          <Entry text="Equal Opacity" value="2" />
        </EnumerationDomain>
        <Documentation>
          Depth-resolved proxies: each pixel stores up to Maximum Segments segments along its
          ray (arrays SegmentColor: premultiplied RGBA of each segment composited alone,
          SegmentDepth: its near and far depth, SegmentCount). Interval Runs: a segment is a run
          of consecutive contributing samples in one intensity interval; pixels with more runs
          merge the adjacent pair of least visible opacity times depth extent. Equal Opacity:
          the ray is cut so that each segment carries about an equal share of the pixel's
          opacity (at a granularity of 4 samples). Compositing a pixel's segments in order gives
          Reference. Off: no segment arrays.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetMaximumSegments" default_values="16" name="MaximumSegments"
        label="Maximum Segments" number_of_elements="1">
        <IntRangeDomain name="range" min="1" max="64" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
            property="DepthSegments" value="0" inverse="1" />
        </Hints>
        <Documentation>
          Most segments a pixel stores (1..64): its arrays have 4 x this (SegmentColor) and 2 x
          this (SegmentDepth) components.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetAttenuationBinning" default_values="0"
        name="AttenuationBinning" label="Attenuation Binning" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Pre-Integrated" value="0" />
          <Entry text="Per Sample" value="1" />
        </EnumerationDomain>
        <Documentation>
          How the Attenuation proxy shares the opacity of each ray segment (between two
          consecutive samples, along which the scalar runs linearly) among the intervals.
          Pre-Integrated: split over the intervals the segment's scalar run crosses, each part
          weighted by the opacity spent in it, so the attenuation does not depend on where the
          samples fall. Per Sample: all of it to the interval of the segment's mean value.
          Opacity and Reference are the same for both. Recorded in the field data.
        </Documentation>
      </IntVectorProperty>

      <ProxyProperty command="SetScalarOpacityFunction" name="ScalarOpacityFunction"
        label="Scalar Opacity Function">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions" />
        </ProxyGroupDomain>
        <Documentation>
          Opacity map (a piecewise function, as ParaView's volume display uses, e.g.
          GetOpacityTransferFunction('ImageFile')). None: a linear ramp over the scalar range.
        </Documentation>
      </ProxyProperty>
      <ProxyProperty command="SetColorTransferFunction" name="ColorTransferFunction"
        label="Color Transfer Function">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables" />
        </ProxyGroupDomain>
        <Documentation>
          Colour map (a lookup table, e.g. GetColorTransferFunction('ImageFile')). None: cool to
          warm over the scalar range.
        </Documentation>
      </ProxyProperty>
      <DoubleVectorProperty command="SetScalarOpacityUnitDistance" default_values="1"
        name="ScalarOpacityUnitDistance" label="Scalar Opacity Unit Distance" number_of_elements="1">
        <BoundsDomain mode="approximate_cell_length" name="bounds">
          <RequiredProperties>
            <Property function="Input" name="Input" />
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>
          Distance over which the opacity map's opacity applies (ParaView's meaning): a sample of
          length ds has alpha = 1 - (1 - a)^(ds / unit).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSampleDistance" default_values="0" name="SampleDistance"
        label="Sample Distance" number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>Distance between samples along a ray; 0 means half the smallest spacing.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty command="SetGenerateDepth" default_values="1" name="GenerateDepth"
        label="Generate Depth" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Make the Depth (and Distortion) layers of the isovalues.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetGenerateAttenuation" default_values="1"
        name="GenerateAttenuation" label="Generate Attenuation" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Make the Attenuation proxy (and Opacity).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetGenerateReference" default_values="1" name="GenerateReference"
        label="Generate Reference" number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>Make the Reference volume rendering (and Opacity).</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Camera">
        <Property name="CameraModel" />
        <Property name="CameraPosition" />
        <Property name="CameraFocalPoint" />
        <Property name="CameraViewUp" />
        <Property name="CameraViewAngle" />
        <Property name="CameraParallelScale" />
        <Property name="DistortionStrength" />
        <Property name="ImageSize" />
      </PropertyGroup>
      <PropertyGroup label="Camera Set">
        <Property name="CameraSet" />
        <Property name="NumberOfViews" />
        <Property name="Overscan" />
      </PropertyGroup>
      <PropertyGroup label="Intervals">
        <Property name="NumberOfIntervals" />
        <Property name="IntervalRange" />
        <Property name="IntervalSpacing" />
        <Property name="UniformIntervalShare" />
        <Property name="AttenuationExponent" />
        <Property name="AttenuationBinning" />
      </PropertyGroup>
      <PropertyGroup label="Depth Segments">
        <Property name="DepthSegments" />
        <Property name="MaximumSegments" />
      </PropertyGroup>
      <PropertyGroup label="Transfer Functions">
        <Property name="ScalarOpacityFunction" />
        <Property name="ColorTransferFunction" />
        <Property name="ScalarOpacityUnitDistance" />
        <Property name="SampleDistance" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Proxy Images" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
