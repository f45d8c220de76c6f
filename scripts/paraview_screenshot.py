#!/usr/bin/env pvbatch
"""A ParaView picture of a run from its results.xmf (docs/outputs.md): the blocks as boxes oriented
by their running direction and coloured by compression, the ring layers as lines coloured by
tension, and the flank friction forces of the recorded contacts as arrows.

Usage: pvbatch scripts/paraview_screenshot.py RUN_DIR OUT.png [TIME_INDEX]
(ParaView's own Python; `xvfb-run -a pvbatch ...` on a machine without a display.)
Not part of the build or the tests: ParaView is optional (Debian's paraview package).
"""
import sys

from paraview.simple import (ColorBy, GetScalarBar, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, Glyph,
                             Render, SaveScreenshot, Show, Threshold, XDMFReader)


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    run, out = sys.argv[1], sys.argv[2]
    reader = XDMFReader(FileNames=[run + "/results.xmf"])
    reader.UpdatePipelineInformation()
    times = reader.TimestepValues if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
    index = int(sys.argv[3]) if len(sys.argv) > 3 else len(times) - 1
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = times[index]

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1600, 900]
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0

    # The reader gives one block per grid collection: blocks, rings, contacts.
    from paraview.simple import ExtractBlock
    blocks = ExtractBlock(Input=reader, Selectors=["/Root/blocks"])
    rings = ExtractBlock(Input=reader, Selectors=["/Root/rings"])
    contacts = ExtractBlock(Input=reader, Selectors=["/Root/contacts"])

    boxes = Glyph(Input=blocks, GlyphType="Box")
    boxes.OrientationArray = ["POINTS", "running_direction"]
    boxes.ScaleArray = ["POINTS", "No scale array"]
    boxes.GlyphType.XLength = 0.0018
    boxes.GlyphType.YLength = 0.012
    boxes.GlyphType.ZLength = 0.03
    boxes.ScaleFactor = 1.0
    boxes.GlyphMode = "All Points"
    shown = Show(boxes, view)
    ColorBy(shown, ("POINTS", "compression"))
    shown.SetScalarBarVisibility(view, True)
    compression = GetColorTransferFunction("compression")
    compression.ApplyPreset("Viridis (matplotlib)", True)
    bar = GetScalarBar(compression, view)
    bar.Title, bar.ComponentTitle = "block compression", "[N]"
    bar.TitleColor = bar.LabelColor = [0, 0, 0]

    lines = Show(rings, view)
    ColorBy(lines, ("POINTS", "tension"))
    lines.LineWidth = 2.0
    GetColorTransferFunction("tension").ApplyPreset("Inferno (matplotlib)", True)

    flanks = Threshold(Input=contacts, Scalars=["POINTS", "kind"])
    try:
        flanks.LowerThreshold, flanks.UpperThreshold = -0.5, 0.5
    except AttributeError:
        flanks.ThresholdRange = [-0.5, 0.5]
    arrows = Glyph(Input=flanks, GlyphType="Arrow")
    arrows.OrientationArray = ["POINTS", "friction_force"]
    arrows.ScaleArray = ["POINTS", "friction_force"]
    arrows.ScaleFactor = 0.0004
    arrows.GlyphMode = "All Points"
    shown_arrows = Show(arrows, view)
    ColorBy(shown_arrows, ("POINTS", "friction_power"))
    GetColorTransferFunction("friction_power").ApplyPreset("Reds", True)

    view.ResetCamera()
    view.CameraPosition = [0.12, -0.22, 0.22]
    view.CameraFocalPoint = [0.07, 0.0, 0.0]
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[1600, 900])


if __name__ == "__main__":
    main()
