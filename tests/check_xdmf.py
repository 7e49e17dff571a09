#!/usr/bin/python3
"""ParaView-readiness of fe2dem's snapshots and fields: runs a small deck through the CLI
(`dem`: particles.xmf/.h5; `macro`: fields.xmf/.h5), parses the XDMF as XML and checks
that every DataItem names an existing dataset of the HDF5 file with the declared
dimensions and number type, that topologies match their geometry, and that the time
values increase. Then it opens the file with ParaView's own XDMF readers (the classes
behind its Xdmf3ReaderS and XDMFReader, from Debian's python3-paraview) and checks, at
every time step, the time values, the point and cell counts and every array against the
HDF5 datasets. Usage: check_xdmf.py FE2DEM_BINARY DECK [dem|macro]"""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def uniform_grids(root):
    """{collection name: [(time, uniform grid element), ...]} of the temporal collections."""
    out = {}
    for coll in root.iter("Grid"):
        if coll.get("CollectionType") == "Temporal":
            out[coll.get("Name")] = [(float(g.find("Time").get("Value")), g)
                                     for g in coll.findall("Grid") if g.get("GridType") == "Uniform"]
    return out


def check_with_paraview(xmf, h5, grids):
    """Opens `xmf` with ParaView's XDMF readers; compares what they give with the HDF5 file."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
    from vtkmodules.vtkIOXdmf2 import vtkXdmfReader
    from vtkmodules.vtkIOXdmf3 import vtkXdmf3Reader

    def blocks(data):
        """{collection name: dataset}; the XDMF3 reader leaves the blocks unnamed, in file order."""
        if not data.IsA("vtkMultiBlockDataSet"):
            return {next(iter(grids)): data}
        names = [data.GetMetaData(i).Get(vtkCompositeDataSet.NAME()) for i in range(data.GetNumberOfBlocks())]
        if None in names:
            names = list(grids)
        return {n: data.GetBlock(i) for i, n in enumerate(names)}

    times = sorted({t for series in grids.values() for t, _ in series})
    checked = 0
    for make in (vtkXdmf3Reader, vtkXdmfReader):
        reader = make.__name__
        r = make()
        r.SetFileName(xmf)
        r.UpdateInformation()
        steps = r.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
        assert np.allclose(steps, times, rtol=1e-12, atol=0), (reader, steps, times)
        for t in times:
            r.UpdateTimeStep(t)
            got = blocks(r.GetOutputDataObject(0))
            for name, series in grids.items():
                block = got.get(name)
                grid = dict(series).get(t)
                if grid is None:  # a collection without a grid at t (a frame without contacts): nothing shown
                    assert block is None or block.GetNumberOfPoints() == 0, (reader, name, t)
                    continue
                geo = grid.find("Geometry/DataItem").text.split(":", 1)[1]
                x = h5[geo][()]
                assert block.GetNumberOfPoints() == x.shape[0], (reader, name, t)
                if x.shape[0]:
                    assert np.array_equal(vtk_to_numpy(block.GetPoints().GetData()), x), (reader, name, t)
                n_el = int(grid.find("Topology").get("NumberOfElements"))
                assert block.GetNumberOfCells() == n_el, (reader, name, t, block.GetNumberOfCells(), n_el)
                for att in grid.findall("Attribute"):
                    data = h5[att.find("DataItem").text.split(":", 1)[1]][()]
                    arrays = block.GetPointData() if att.get("Center") == "Node" else block.GetCellData()
                    array = arrays.GetArray(att.get("Name"))
                    if data.size == 0:
                        assert array is None or array.GetNumberOfTuples() == 0, (reader, name, att.get("Name"))
                        continue
                    assert array is not None, (reader, name, t, att.get("Name"))
                    values = vtk_to_numpy(array).reshape(data.shape[0], -1)
                    expected = data.reshape(data.shape[0], -1)
                    if att.get("AttributeType") == "Tensor6" and values.shape[1] == 9:
                        # XDMF2 expands xx,xy,xz,yy,yz,zz to the full symmetric tensor, row by row.
                        expected = expected[:, [0, 1, 2, 1, 3, 4, 2, 4, 5]]
                    assert np.array_equal(values, expected), (reader, name, t, att.get("Name"))
                    checked += 1
    return checked


binary, deck = sys.argv[1], sys.argv[2]
command = sys.argv[3] if len(sys.argv) > 3 else "dem"
stem = "particles" if command == "dem" else "fields"
with tempfile.TemporaryDirectory() as out:
    opts = []
    with open(deck) as f:
        for line in f:
            if line.startswith("# test:"):
                opts = line[len("# test:"):].split()
    subprocess.run([binary, command, deck, "--out", out, "--quiet"] + opts, check=True)
    root = ET.parse(os.path.join(out, stem + ".xmf")).getroot()
    h5 = h5py.File(os.path.join(out, stem + ".h5"), "r")
    n_items = 0
    for grid in root.iter("Grid"):
        if grid.get("GridType") != "Uniform":
            continue
        for item in grid.iter("DataItem"):
            fname, path = item.text.split(":", 1)
            assert fname == stem + ".h5", fname
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            data = h5[path]
            assert data.shape == dims or (data.shape == (dims[0],) and len(dims) == 1), (path, data.shape, dims)
            kind = item.get("NumberType")
            assert (kind == "Float") == (data.dtype.kind == "f"), (path, kind, data.dtype)
            n_items += 1
        topo = grid.find("Topology")
        geo = grid.find("Geometry/DataItem")
        n_el = int(topo.get("NumberOfElements"))
        n_pts = int(geo.get("Dimensions").split()[0])
        if topo.get("TopologyType") == "Polyvertex":
            assert n_el == n_pts
            ids = h5[topo.find("DataItem").text.split(":", 1)[1]][()]
            assert np.array_equal(ids, np.arange(n_pts)), ids
        elif topo.get("TopologyType") in ("Hexahedron", "Quadrilateral"):
            conn = h5[topo.find("DataItem").text.split(":", 1)[1]][()]
            per = 8 if topo.get("TopologyType") == "Hexahedron" else 4
            assert conn.shape == (n_el, per), conn.shape
            assert conn.min() >= 0 and conn.max() < n_pts
            assert len(set(conn.ravel().tolist())) == n_pts  # every node in some cell
        else:
            assert topo.get("TopologyType") == "Polyline" and n_pts == 2 * n_el
            conn = h5[topo.find("DataItem").text.split(":", 1)[1]][()]
            assert conn.size == 0 or (conn.min() >= 0 and conn.max() < n_pts)
    for name, series in uniform_grids(root).items():
        times = [t for t, _ in series]
        # Every collection's times increase; the contacts' may skip frames without contacts.
        assert len(times) >= (1 if name == "contacts" else 2), (name, times)
        assert all(b > a for a, b in zip(times, times[1:])), times
    assert n_items > 10
    n_arrays = check_with_paraview(os.path.join(out, stem + ".xmf"), h5, uniform_grids(root))
    assert n_arrays > 10
    print(f"paraview ok: {n_arrays} arrays read by both XDMF readers equal the HDF5 datasets")
print(f"xdmf ok: {n_items} data items checked")
