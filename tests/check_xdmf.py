#!/usr/bin/python3
"""ParaView-readiness of fe2dem's snapshots and fields: runs a small deck through the CLI
(`dem`: particles.xmf/.h5; `macro`: fields.xmf/.h5), parses the XDMF as XML and checks
that every DataItem names an existing dataset of the HDF5 file with the declared
dimensions and number type, that topologies match their geometry, and that the time
values increase. Usage: check_xdmf.py FE2DEM_BINARY DECK [dem|macro]"""
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import h5py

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
    for coll in root.iter("Grid"):
        if coll.get("CollectionType") == "Temporal":
            times = [float(t.get("Value")) for t in coll.iter("Time")]
            assert len(times) >= 2 and all(b > a for a, b in zip(times, times[1:])), times
    assert n_items > 10
print(f"xdmf ok: {n_items} data items checked")
