#!/usr/bin/env python3
"""Dumps an HDF5 file as plain lines, for the hdf5-feature tests of rsph (src/io/vtkhdf.rs) and for people.

    python3 tools/vtkhdf_dump.py FILE          # every group, attribute and dataset, read with h5py
    python3 tools/vtkhdf_dump.py --vtk FILE    # every time step as VTK's vtkHDFReader (ParaView's) sees it

The readers are independent of rsph's writer (h5py and VTK bundle their own HDF5 library), which is the
point: the tests compare these lines with what rsph meant to write. Lines are tab-separated:

    G  path
    A  path  name  dtype  shape  values...                 numeric attribute
    S  path  name  fixed|variable  pad  cset  value        string attribute
    D  path  dtype  shape  values...                       dataset (values flattened in C order)
    V  step  time  npoints  ncells  celltypes...           (--vtk) one time step
    VP step  values...                                     (--vtk) its points, flattened
    VA step  name  ncomp  dtype  values...                 (--vtk) one of its point arrays

dtype is numpy's dtype.str (<f8, <u4, |u1...), shape is comma-separated ("" for a scalar). Floats are
printed with repr(), the shortest text that reads back to the same double (a float32 widens exactly).
"""
import sys


def values(arr):
    return " ".join(repr(x) for x in arr.ravel().tolist())


def shape(s):
    return ",".join(str(d) for d in s)


def dump_h5py(path):
    import h5py
    import numpy as np

    pads = {h5py.h5t.STR_NULLTERM: "nullterm", h5py.h5t.STR_NULLPAD: "nullpad", h5py.h5t.STR_SPACEPAD: "spacepad"}
    csets = {h5py.h5t.CSET_ASCII: "ascii", h5py.h5t.CSET_UTF8: "utf8"}
    out = []

    def attrs(name, obj):
        for key in obj.attrs:
            aid = obj.attrs.get_id(key)
            t = aid.get_type()
            if isinstance(t, h5py.h5t.TypeStringID):
                v = obj.attrs[key]
                if isinstance(v, bytes):
                    v = v.decode("ascii")
                kind = "variable" if t.is_variable_str() else "fixed"
                out.append(f"S\t{name}\t{key}\t{kind}\t{pads.get(t.get_strpad(), '?')}\t{csets.get(t.get_cset(), '?')}\t{v}")
            else:
                v = np.asarray(obj.attrs[key])
                out.append(f"A\t{name}\t{key}\t{v.dtype.str}\t{shape(v.shape)}\t{values(v)}")

    def visit(name, obj):
        name = "/" + name
        if isinstance(obj, h5py.Group):
            out.append(f"G\t{name}")
        else:
            v = obj[()]
            out.append(f"D\t{name}\t{obj.dtype.str}\t{shape(obj.shape)}\t{values(np.asarray(v))}")
        attrs(name, obj)

    with h5py.File(path, "r") as f:
        attrs("/", f)
        f.visititems(visit)
    print("\n".join(out))


def dump_vtk(path):
    from vtkmodules.vtkIOHDF import vtkHDFReader
    from vtkmodules.util.numpy_support import vtk_to_numpy

    r = vtkHDFReader()
    if not r.CanReadFile(path):
        sys.exit(f"vtkHDFReader cannot read {path}")
    r.SetFileName(path)
    r.UpdateInformation()
    out = []
    for step in range(r.GetNumberOfSteps()):
        r.SetStep(step)
        r.Update()
        d = r.GetOutputDataObject(0)
        n = d.GetNumberOfPoints()
        types = [d.GetCellType(i) for i in range(d.GetNumberOfCells())]
        out.append(f"V\t{step}\t{r.GetTimeValue()!r}\t{n}\t{d.GetNumberOfCells()}\t{' '.join(map(str, sorted(set(types))))}")
        pts = vtk_to_numpy(d.GetPoints().GetData()) if n else None
        out.append(f"VP\t{step}\t{values(pts) if n else ''}")
        pd = d.GetPointData()
        for i in range(pd.GetNumberOfArrays()):
            a = pd.GetArray(i)
            v = vtk_to_numpy(a)
            out.append(f"VA\t{step}\t{a.GetName()}\t{a.GetNumberOfComponents()}\t{v.dtype.str}\t{values(v)}")
    print("\n".join(out))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["--vtk"]:
        dump_vtk(args[1])
    elif len(args) == 1:
        dump_h5py(args[0])
    else:
        sys.exit(__doc__)
