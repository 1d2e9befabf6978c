"""Non-image data is refused: the XML input domain (vtkSMDataTypeDomain) rejects a Sphere's
polydata and accepts an image; forcing the connection anyway at the servermanager level gives a
clear error, an empty output and no crash (the session keeps working)."""
from paraview import servermanager
from paraview.simple import Delete, Sphere, Wavelet
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import proxyimages_testing as pit

check = pit.check
pit.load_plugin(globals())

sphere = Sphere()
sphere.UpdatePipeline()
wavelet = Wavelet(WholeExtent=[-8, 8, -8, 8, -8, 8])
wavelet.UpdatePipeline()

gen = ProxyImages(Input=wavelet)
input_prop = gen.GetProperty("Input").SMProperty
domain = input_prop.FindDomain("vtkSMDataTypeDomain")
check(domain is not None, "the Input property has a vtkSMDataTypeDomain")
check(not domain.IsInDomain(sphere.SMProxy, 0), "the data-type domain refuses the Sphere's polydata")
check(bool(domain.IsInDomain(wavelet.SMProxy, 0)), "the data-type domain accepts the Wavelet's image")

# The whole property's domain check, as the GUI's Apply does it.
input_prop.RemoveAllUncheckedProxies()
input_prop.AddUncheckedInputConnection(sphere.SMProxy, 0)
check(not input_prop.IsInDomains(), "the Input property as a whole refuses the polydata")
input_prop.RemoveAllUncheckedProxies()
input_prop.AddUncheckedInputConnection(wavelet.SMProxy, 0)
check(bool(input_prop.IsInDomains()), "the Input property as a whole accepts the image")
input_prop.RemoveAllUncheckedProxies()

# Force it anyway (servermanager level: no domain check) and capture the error messages.
messages = vtkStringOutputWindow()
previous = vtkOutputWindow.GetInstance()
vtkOutputWindow.SetInstance(messages)
try:
    forced = servermanager.filters.ProxyImages(Input=sphere)
    forced.ImageSize = [32, 32]
    forced.UpdatePipeline()
    data = servermanager.Fetch(forced)
finally:
    vtkOutputWindow.SetInstance(previous)
text = messages.GetOutput()
print("captured messages:\n" + text)
check("vtkImageData" in text and ("error" in text.lower() or "ERR" in text),
      "forcing polydata in reports an error naming vtkImageData")
check(data is None or data.GetNumberOfPoints() == 0 or data.GetPointData().GetNumberOfArrays() == 0,
      "the forced run has no proxy output")
Delete(forced)

# The session still works: the same filter type on the image gives proxies.
gen.ImageSize = [32, 32]
_, arrays = pit.fetch_arrays(gen)
check("Reference" in arrays and arrays["Opacity"].max() > 0, "after the refused input the filter still runs on an image")
print("non-image input checks passed")
