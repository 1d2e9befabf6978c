<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ProxyAnalyticVolume" class="vtkProxyAnalyticVolume" label="Proxy Analytic Volume">
      <Documentation
        long_help="Built-in analytic volumes with known structure (sphere distance field, nested shells phantom, asymmetric blobs)."
        short_help="Analytic test volumes for proxy images.">
        Makes a float volume with a point array "Scalars". Sphere Distance is the distance to the
        volume's centre (the isovalue R is an exact sphere of radius R). Nested Shells is a
        head-like phantom in [0, 1]: dense outer shell (0.9), soft interior (about 0.4) and an
        off-centre dense core (0.75). Asymmetric Blobs are anisotropic Gaussian blobs without
        symmetry, in [0, 1].
      </Documentation>
      <IntVectorProperty command="SetShape" default_values="1" name="Shape" number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Sphere Distance" value="0" />
          <Entry text="Nested Shells" value="1" />
          <Entry text="Asymmetric Blobs" value="2" />
        </EnumerationDomain>
        <Documentation>Which analytic volume to make.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetDimensions" default_values="96 96 96" name="Dimensions"
        number_of_elements="3">
        <IntRangeDomain max="1024 1024 1024" min="2 2 2" name="range" />
        <Documentation>Number of points along each axis (2 to 1024).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetSpacing" default_values="1 1 1" name="Spacing"
        number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>Grid spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetOrigin" default_values="0 0 0" name="Origin"
        number_of_elements="3">
        <DoubleRangeDomain name="range" />
        <Documentation>World position of the first point.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Proxy Images" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
