<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ProxyImageBundleReader" class="vtkProxyImageBundleReader"
      label="Proxy Image Bundle Reader">
      <Documentation
        long_help="Reads a proxy image bundle (*.pxi.exr): the proxy image data set saved by the Proxy Image Bundle writer, with no volume needed."
        short_help="Reads proxy images saved as a multi-part OpenEXR bundle.">
        Reads a proxy image bundle, a multi-part OpenEXR file with one part per proxy kind
        (depth, distortion, attenuation, opacity, reference) and the proxy field data (camera,
        intervals, isovalues, sampling, generating maps) as typed header attributes. The output
        is the proxy image data set that was saved: same arrays, names, order and field data;
        exact for Float bundles and within half precision for Half bundles. A bundle of a camera
        set reads back as the same multiblock data set, one proxy image data set per view. Truncated or
        damaged files, bundles from a newer format version and ordinary EXR pictures are
        refused with a clear error and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The proxy image bundle (*.pxi.exr) to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="pxi.exr" file_description="Proxy Image Bundle" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="ProxyImageBundleWriter" class="vtkProxyImageBundleWriter"
      label="Proxy Image Bundle Writer">
      <Documentation
        long_help="Writes a proxy image data set as a proxy image bundle (*.pxi.exr), a multi-part OpenEXR file that opens anywhere."
        short_help="Saves proxy images as a multi-part OpenEXR bundle.">
        Writes the proxy image data set (the output of Proxy Images) as one multi-part OpenEXR
        file: one part per proxy kind with channels depth.NN, distortion.NN, attenuation.NN,
        opacity.A and reference.R/G/B/A, and every field-data entry plus the format version as
        typed header attributes. A camera set (the Proxy Images filter's Ring or Sphere output)
        is written whole to one bundle: every view's parts, named v&lt;i&gt;.&lt;part&gt;, with the
        set's field data. The file is written to a temporary name and renamed when complete, so
        a failed write never replaces an existing file.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkMultiBlockDataSet" />
        </DataTypeDomain>
        <Documentation>
          The proxy image data set to write, or a camera set of them (the Proxy Images filter's
          Ring or Sphere output, a multiblock data set of one proxy image data set per view).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The bundle to write (*.pxi.exr).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Precision" command="SetPrecision" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry text="Float" value="0" />
          <Entry text="Half" value="1" />
        </EnumerationDomain>
        <Documentation>
          Float stores 32-bit samples and reads back exactly. Half stores 16-bit samples (half
          the size, relative precision 2^-11); values beyond 65504 are scaled by a power of two
          recorded in the part's pxi.scale attribute, so nothing overflows.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Compression" command="SetCompression" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry text="None" value="0" />
          <Entry text="ZIP" value="1" />
          <Entry text="PIZ" value="2" />
          <Entry text="DWAA" value="3" />
        </EnumerationDomain>
        <Documentation>
          OpenEXR compression of every part. None, ZIP and PIZ are lossless; DWAA is lossy for
          the reference colour channels (reference.R/G/B) and lossless for the other channels.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="pxi.exr exr" file_description="Proxy Image Bundle" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
