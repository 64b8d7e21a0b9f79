# Opens fields.xdmf with ParaView's XDMF reader and checks what a user would see: the cell
# polygons and the links as two blocks with the documented arrays, and a warp by displacement.
import sys
from paraview.simple import XDMFReader, WarpByVector, servermanager

path, cells, links = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = XDMFReader(FileNames=[path])
reader.UpdatePipeline()
data = servermanager.Fetch(reader)
assert data.GetNumberOfBlocks() == 2, data.GetNumberOfBlocks()
polygons, lines = data.GetBlock(0), data.GetBlock(1)
assert polygons.GetNumberOfCells() == cells, polygons.GetNumberOfCells()
assert all(polygons.GetCellType(c) == 7 for c in range(cells))  # VTK_POLYGON
assert lines.GetNumberOfCells() == links, lines.GetNumberOfCells()
for name in ("damage", "rotation", "velocity", "node_id"):
    assert polygons.GetCellData().GetArray(name) is not None, name
assert polygons.GetPointData().GetArray("displacement") is not None
for name in ("broken", "crack_opening", "crack_sliding", "link_id"):
    assert lines.GetCellData().GetArray(name) is not None, name
# Only broken links have a crack: the opening is 0 wherever "broken" is.
broken, opening = lines.GetCellData().GetArray("broken"), lines.GetCellData().GetArray("crack_opening")
assert all(opening.GetValue(k) == 0.0 for k in range(links) if broken.GetValue(k) == 0)
WarpByVector(Input=reader, Vectors=["POINTS", "displacement"]).UpdatePipeline()
print("ParaView reads", cells, "polygons and", links, "links")
