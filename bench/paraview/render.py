"""Renders fe2dem's XDMF outputs with ParaView (pvbatch; an X display or xvfb-run): the
last frame of a DEM run's particles.xmf (spheres of their radius, contacts as lines coloured
by normal force) and of a macro run's fields.xmf (cells coloured by a cell array on the
deformed mesh). Usage: pvbatch render.py dem|macro XMF PNG [ARRAY] [WARP]"""
import sys

from paraview import simple as pv

kind, xmf, png = sys.argv[1], sys.argv[2], sys.argv[3]
reader = pv.XDMFReader(FileNames=[xmf])
reader.UpdatePipelineInformation()
time = reader.TimestepValues[-1]
view = pv.CreateRenderView()
view.ViewSize = [1800, 500] if kind == "macro" else [1000, 1000]
view.ViewTime = time
view.OrientationAxesVisibility = 1
view.Background = [1, 1, 1]
view.UseColorPaletteForBackground = 0

if kind == "dem":
    particles = pv.ExtractBlock(Input=reader, Selectors=["/Root/particles"])
    spheres = pv.Glyph(Input=particles, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0  # the unit sphere glyph has radius 0.5
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.ThetaResolution = 16
    spheres.GlyphType.PhiResolution = 16
    s = pv.Show(spheres, view)
    pv.ColorBy(s, None)
    s.AmbientColor = s.DiffuseColor = [0.75, 0.75, 0.75]
    s.Opacity = 0.25
    contacts = pv.ExtractBlock(Input=reader, Selectors=["/Root/contacts"])
    c = pv.Show(contacts, view)
    pv.ColorBy(c, ("CELLS", "contact_normal_force"))
    c.LineWidth = 4
    c.SetScalarBarVisibility(view, True)
    lut = pv.GetColorTransferFunction("contact_normal_force")
    lut.ApplyPreset("Inferno (matplotlib)", True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "contact normal force [N]"
    view.CameraPosition = [1, 0.6, 0.8]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
else:
    array = sys.argv[4] if len(sys.argv) > 4 else "volume_fraction"
    warp = float(sys.argv[5]) if len(sys.argv) > 5 else 1.0
    deformed = pv.WarpByVector(Input=reader, Vectors=["POINTS", "displacement"], ScaleFactor=warp)
    d = pv.Show(deformed, view)
    pv.ColorBy(d, ("CELLS", array))
    d.SetRepresentationType("Surface With Edges")
    d.EdgeColor = [0.3, 0.3, 0.3]
    d.SetScalarBarVisibility(view, True)
    lut = pv.GetColorTransferFunction(array)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = array.replace("_", " ") + (f"  (displacements x{warp:g})" if warp != 1 else "")
    bar.Orientation = "Horizontal"
    bar.WindowLocation = "Lower Center"
    view.InteractionMode = "2D"
    view.CameraPosition = [0, 0, 1]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]

bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.TitleFontSize = bar.LabelFontSize = 20
pv.Render(view)  # the first render resets the camera: the zoom below comes after it
view.ResetCamera()
if kind == "macro":
    # The layer fills the picture's width (ResetCamera fits its diagonal in the height).
    x0, x1, y0, y1, _, _ = deformed.GetDataInformation().GetBounds()
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0]
    view.CameraPosition = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 1]
    aspect = view.ViewSize[0] / view.ViewSize[1]
    view.CameraParallelScale = 1.15 * max(0.5 * (y1 - y0), 0.5 * (x1 - x0) / aspect) + 0.02 * (x1 - x0)
pv.Render(view)
pv.SaveScreenshot(png, view, ImageResolution=view.ViewSize, TransparentBackground=0)
print(f"[render] {png}: {kind} at t = {time:g}")
