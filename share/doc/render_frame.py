"""Renders a 2D .vtu frame of sph's output to a PNG (run through scripts/render-frame).

Points are drawn as round splats of about one particle spacing, coloured by a point array
(p by default) with a blue-to-red map and a colour bar, on a white background: what ParaView
shows for "Points" representation with a colour map, so the picture looks like what a user
sees after opening the .pvd.
"""
import sys

import vtk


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
    spacing = ((bounds[1] - bounds[0]) * (bounds[3] - bounds[2]) / n) ** 0.5

    mapper = vtk.vtkPointGaussianMapper()
    mapper.SetInputData(grid)
    mapper.SetScaleFactor(0.6 * spacing)
    mapper.SetSplatShaderCode("")  # plain discs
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
    camera.SetParallelScale(0.62 * (bounds[3] - bounds[2]))
    camera.SetFocalPoint(cx, cy - 0.08 * (bounds[3] - bounds[2]), 0)
    camera.SetPosition(cx, cy - 0.08 * (bounds[3] - bounds[2]), 1)

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    aspect = (bounds[1] - bounds[0]) / max(bounds[3] - bounds[2], 1e-30)
    window.SetSize(int(640 * max(aspect, 0.6)), 640)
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
