"""Renders a 2D .vtu frame of sph's output to a PNG (run through scripts/render-frame).

Points are drawn as squares of about one particle spacing, coloured by a point array
(p by default) with a blue-to-red map and a colour bar, on a white background: what ParaView
shows for "Points" representation with a colour map, so the picture looks like what a user
sees after opening the .pvd.
"""
import sys

import vtk

HEIGHT = 640  # pixels
VIEW = 0.62  # half the picture's height over the scene's


def particleSpacing(grid):
    """The median distance to the nearest other particle, over up to 200 particles."""
    locator = vtk.vtkPointLocator()
    locator.SetDataSet(grid)
    locator.BuildLocator()
    nearest = vtk.vtkIdList()
    n = grid.GetNumberOfPoints()
    distances = []
    for i in range(0, n, max(n // 200, 1)):
        point = grid.GetPoint(i)
        locator.FindClosestNPoints(2, point, nearest)
        other = grid.GetPoint(nearest.GetId(1))
        distances.append(sum((a - b) ** 2 for a, b in zip(point, other)) ** 0.5)
    distances.sort()
    return distances[len(distances) // 2] if distances else 1.0


def main():
    frame, png = sys.argv[1], sys.argv[2]
    field = sys.argv[3] if len(sys.argv) > 3 else "p"

    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(frame)
    reader.Update()
    grid = reader.GetOutput()
    values = grid.GetPointData().GetArray(field)
    if values is None:
        names = [grid.GetPointData().GetArrayName(i)
                 for i in range(grid.GetPointData().GetNumberOfArrays())]
        sys.exit(f"render-frame: {frame} has no point array '{field}' (it has {', '.join(names)})")
    grid.GetPointData().SetActiveScalars(field)

    # The colour range is the fluid's (type 1) where the frame has types, so that the walls'
    # pressures do not stretch it.
    lo, hi = values.GetRange(0)
    types = grid.GetPointData().GetArray("type")
    if types is not None:
        fluid = [values.GetValue(i) for i in range(grid.GetNumberOfPoints())
                 if types.GetValue(i) == 1]
        if fluid:
            lo, hi = min(fluid), max(fluid)

    bounds = grid.GetBounds()
    n = max(grid.GetNumberOfPoints(), 1)
    spacing = particleSpacing(grid)

    polydata = vtk.vtkGeometryFilter()  # the point mapper draws polygonal data
    polydata.SetInputData(grid)
    polydata.Update()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(polydata.GetOutput())
    mapper.SetScalarRange(lo, hi)
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)
    lut.SetRange(lo, hi)
    lut.Build()
    mapper.SetLookupTable(lut)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(field)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    # Each particle a square a little over one spacing across, so that the fluid looks whole.
    pixels = HEIGHT * spacing / (2 * VIEW * (bounds[3] - bounds[2]))
    actor.GetProperty().SetPointSize(max(1.5, 1.4 * pixels))
    actor.GetProperty().LightingOff()  # flat colours, as ParaView's 2D view

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle(field)
    bar.SetNumberOfLabels(5)
    bar.SetOrientationToHorizontal()
    bar.SetPosition(0.25, 0.02)
    bar.SetWidth(0.5)
    bar.SetHeight(0.1)
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0.1, 0.1, 0.1)
        text.ItalicOff()
        text.ShadowOff()

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    renderer.AddActor(actor)
    renderer.AddActor2D(bar)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    cx, cy = 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3])
    camera.SetFocalPoint(cx, cy, 0)
    camera.SetPosition(cx, cy, 1)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera()
    # Room below the scene for the colour bar.
    height = bounds[3] - bounds[2]
    camera.SetFocalPoint(cx, cy - 0.08 * height, 0)
    camera.SetPosition(cx, cy - 0.08 * height, 10 * max(height, bounds[1] - bounds[0]))
    camera.SetParallelScale(VIEW * height)
    renderer.ResetCameraClippingRange()

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    aspect = (bounds[1] - bounds[0]) / max(bounds[3] - bounds[2], 1e-30)
    window.SetSize(int(HEIGHT * max(aspect, 0.6)), HEIGHT)
    window.Render()

    image = vtk.vtkWindowToImageFilter()
    image.SetInput(window)
    image.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(png)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()
    print(f"render-frame: {png} ({field} from {lo:.4g} to {hi:.4g}, {n} particles)")


if __name__ == "__main__":
    main()
