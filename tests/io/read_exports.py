#!/usr/bin/python3
"""Reads back what `cadseg segment --format stl,msh,3mf` wrote with readers
that share no code with cadseg, and checks every face's region and type
against PREFIX.pred.txt:

  PREFIX.msh          Gmsh's Python API (gmsh.open, physical groups, element
                      tags = face index + 1) and meshio (cell blocks, physical
                      tags, connectivity)
  PREFIX.ply          a plain binary PLY parser (int region, uchar type)
  PREFIX.3mf          zipfile (CRCs) + xml.etree (base materials, pid/p1)
  PREFIX.regions.stl  a plain ASCII STL parser; each triangle matched to the
                      input mesh's triangle with the same vertex coordinates

usage: read_exports.py MESH.stl PREFIX [--skip-gmsh]
Exit 0 and one "ok" line when everything agrees; exit 1 with the first
mismatch otherwise. Needs Debian's python3-gmsh and python3-meshio.
"""
import struct
import sys
import xml.etree.ElementTree as ET
import zipfile

TYPES = ["plane", "cylinder", "cone", "sphere", "torus", "freeform"]


def fail(msg):
    print("MISMATCH: " + msg)
    sys.exit(1)


def read_pred(prefix):
    pred = []
    with open(prefix + ".pred.txt") as f:
        for line in f:
            r, t = line.split()
            pred.append((int(r), t))
    return pred


def region_name(rid, t):
    return "unassigned" if rid < 0 else "region_%d_%s" % (rid, t)


def read_stl_triangles(path):
    """Corner coordinates (float32 values) of every triangle of a binary or ASCII STL, in order."""
    data = open(path, "rb").read()
    if len(data) >= 84:
        n = struct.unpack_from("<I", data, 80)[0]
        if 84 + 50 * n == len(data):
            return [struct.unpack_from("<9f", data, 84 + 50 * i + 12) for i in range(n)]
    tris, cur = [], []
    f32 = struct.Struct("<f")
    for line in data.decode("ascii", "replace").splitlines():
        w = line.split()
        if w and w[0] == "vertex":
            # cadseg keeps STL's float32, as a binary export would (src/io/stl.cpp).
            cur.extend(f32.unpack(f32.pack(float(x)))[0] for x in w[1:4])
            if len(cur) == 9:
                tris.append(tuple(cur))
                cur = []
    return tris


def read_ply(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    if "format binary_little_endian 1.0" not in header:
        fail("PLY is not binary little-endian")
    nv = nf = 0
    face_props = []
    elem = None
    for h in header:
        w = h.split()
        if w[0] == "element":
            elem = w[1]
            if elem == "vertex":
                nv = int(w[2])
            if elem == "face":
                nf = int(w[2])
        elif w[0] == "property" and elem == "face":
            face_props.append(" ".join(w[1:]))
    want = ["list uchar int vertex_indices", "uchar red", "uchar green", "uchar blue", "int region", "uchar type"]
    if face_props != want:
        fail("PLY face properties %s, expected %s" % (face_props, want))
    pos = end
    verts = [struct.unpack_from("<3f", data, pos + 12 * i) for i in range(nv)]
    pos += 12 * nv
    faces = []
    for _ in range(nf):
        cnt, a, b, c, r, g, bl, region, typ = struct.unpack_from("<B3i3BiB", data, pos)
        pos += 1 + 12 + 3 + 4 + 1
        if cnt != 3:
            fail("PLY face with %d corners" % cnt)
        faces.append(((a, b, c), region, typ))
    if pos != len(data):
        fail("PLY has %d trailing bytes" % (len(data) - pos))
    return verts, faces


def check_ply(prefix, pred):
    verts, faces = read_ply(prefix + ".ply")
    if len(faces) != len(pred):
        fail("PLY has %d faces, pred.txt %d" % (len(faces), len(pred)))
    for f, ((_, region, typ), (rid, t)) in enumerate(zip(faces, pred)):
        if region != rid or typ != TYPES.index(t):
            fail("PLY face %d: region %d type %d, pred.txt says %d %s" % (f, region, typ, rid, t))
    return verts, faces


def expected_blocks(pred, faces):
    """(sorted vertex ids, group name) per face, in the .msh block order."""
    groups = {}
    for f, (rid, t) in enumerate(pred):
        groups.setdefault(rid if rid >= 0 else 1 << 40, []).append(f)
    out = []
    for key in sorted(groups):
        for f in groups[key]:
            rid, t = pred[f]
            out.append((tuple(sorted(faces[f][0])), region_name(rid, t)))
    return out


def check_msh_gmsh(prefix, pred):
    import gmsh
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    try:
        gmsh.open(prefix + ".msh")
        seen = [None] * len(pred)
        for dim, tag in gmsh.model.getPhysicalGroups():
            if dim != 2:
                fail("msh physical group of dimension %d" % dim)
            name = gmsh.model.getPhysicalName(dim, tag)
            for ent in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
                types, tags, _ = gmsh.model.mesh.getElements(dim, ent)
                if list(types) != [2]:
                    fail("msh entity %d holds element types %s" % (ent, list(types)))
                for et in tags[0]:
                    f = int(et) - 1
                    if not 0 <= f < len(pred) or seen[f] is not None:
                        fail("msh element tag %d out of range or repeated" % et)
                    seen[f] = (tag, name)
        for f, (rid, t) in enumerate(pred):
            if seen[f] is None:
                fail("msh: face %d in no physical group" % f)
            tag, name = seen[f]
            if name != region_name(rid, t) or (rid >= 0 and tag != rid + 1):
                fail("msh (gmsh) face %d in group %d '%s', pred.txt says %d %s" % (f, tag, name, rid, t))
    finally:
        gmsh.finalize()


def check_msh_meshio(prefix, pred, faces):
    import meshio
    m = meshio.read(prefix + ".msh")
    names = {}
    for name, (tag, dim) in m.field_data.items():
        names[int(tag)] = name
    got = []
    for block, phys in zip(m.cells, m.cell_data["gmsh:physical"]):
        if block.type != "triangle":
            fail("meshio: cell block of type %s" % block.type)
        for tri, tag in zip(block.data, phys):
            got.append((tuple(sorted(int(v) for v in tri)), names[int(tag)]))
    if got != expected_blocks(pred, faces):
        fail("meshio: triangles or their physical groups differ from pred.txt")


def check_3mf(prefix, pred, verts, faces):
    z = zipfile.ZipFile(prefix + ".3mf")
    if z.testzip() is not None:
        fail("3MF: bad CRC in " + z.testzip())
    names = set(z.namelist())
    for need in ("[Content_Types].xml", "_rels/.rels", "3D/3dmodel.model"):
        if need not in names:
            fail("3MF lacks " + need)
    ET.fromstring(z.read("[Content_Types].xml"))
    rels = ET.fromstring(z.read("_rels/.rels"))
    if not any(r.get("Target") == "/3D/3dmodel.model" for r in rels):
        fail("3MF: no relationship to /3D/3dmodel.model")
    ns = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}
    model = ET.fromstring(z.read("3D/3dmodel.model"))
    mats = model.find("m:resources/m:basematerials", ns)
    bases = [b.get("name") for b in mats.findall("m:base", ns)]
    mid = mats.get("id")
    obj = model.find("m:resources/m:object", ns)
    vs = [(float(v.get("x")), float(v.get("y")), float(v.get("z"))) for v in obj.findall("m:mesh/m:vertices/m:vertex", ns)]
    tris = obj.findall("m:mesh/m:triangles/m:triangle", ns)
    if len(tris) != len(pred) or len(vs) != len(verts):
        fail("3MF: %d triangles / %d vertices, expected %d / %d" % (len(tris), len(vs), len(pred), len(verts)))
    for a, b in zip(vs, verts):
        if any(abs(x - y) > 1e-6 * (1 + abs(y)) for x, y in zip(a, b)):
            fail("3MF vertex %s differs from the PLY's %s" % (a, b))
    for f, (tri, (rid, t)) in enumerate(zip(tris, pred)):
        if (int(tri.get("v1")), int(tri.get("v2")), int(tri.get("v3"))) != tuple(faces[f][0]):
            fail("3MF triangle %d has other corners than the PLY's" % f)
        if tri.get("pid") != mid or bases[int(tri.get("p1"))] != region_name(rid, t):
            fail("3MF triangle %d: material %s, pred.txt says %d %s" % (f, tri.get("p1"), rid, t))
    ref = model.find("m:build/m:item", ns).get("objectid")
    if ref != obj.get("id"):
        fail("3MF build item does not name the object")


def check_stl(mesh, prefix, pred):
    by_coords = {}
    for f, tri in enumerate(read_stl_triangles(mesh)):
        by_coords.setdefault(tuple(float(x) for x in tri), []).append(f)
    if sum(len(v) for v in by_coords.values()) != len(pred):
        fail("input mesh has another face count than pred.txt")
    seen, name, order = [None] * len(pred), None, []
    cur = []
    for line in open(prefix + ".regions.stl"):
        w = line.split()
        if not w:
            continue
        if w[0] == "solid":
            name = w[1]
            order.append(name)
        elif w[0] == "endsolid":
            if w[1] != name:
                fail("STL: endsolid %s closes solid %s" % (w[1], name))
            name = None
        elif w[0] == "vertex":
            cur.extend(float(x) for x in w[1:4])
            if len(cur) == 9:
                faces = by_coords.get(tuple(cur))
                if not faces:
                    fail("STL: a triangle of solid %s matches no input triangle" % name)
                seen[faces.pop(0)] = name
                cur = []
    for f, (rid, t) in enumerate(pred):
        if seen[f] != region_name(rid, t):
            fail("STL: face %d in solid %s, pred.txt says %d %s" % (f, seen[f], rid, t))
    ids = [int(n.split("_")[1]) for n in order if n != "unassigned"]
    if ids != sorted(ids) or ("unassigned" in order and order[-1] != "unassigned"):
        fail("STL: solids not in ascending region order")


def main():
    mesh, prefix = sys.argv[1], sys.argv[2]
    pred = read_pred(prefix)
    verts, faces = check_ply(prefix, pred)
    if "--skip-gmsh" not in sys.argv:
        check_msh_gmsh(prefix, pred)
    check_msh_meshio(prefix, pred, faces)
    check_3mf(prefix, pred, verts, faces)
    check_stl(mesh, prefix, pred)
    print("ok: %d faces, %d regions: ply, msh (gmsh, meshio), 3mf, stl agree with pred.txt"
          % (len(pred), len(set(r for r, _ in pred if r >= 0))))


if __name__ == "__main__":
    main()
