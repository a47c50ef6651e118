#!/usr/bin/python3
# Run in this folder: /usr/bin/python3 make_tet_meshes.py (needs Debian's python3-gmsh).
# Writes the 3D .msh fixtures of tests/bad_meshes (MSH 2.2 ASCII, 10-node tetrahedra): a box
# channel [0, 1] x [0, 0.5] x [0, 0.5] with groups inlet (x = 0), outlet (x = 1), walls, and a
# broken copy with one mid-edge node moved out of its cells, which inverts them.
import re
import gmsh

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("box")
v = gmsh.model.occ.addBox(0, 0, 0, 1, 0.5, 0.5)
gmsh.model.occ.synchronize()
faces = {"inlet": [], "outlet": [], "walls": []}
for dim, tag in gmsh.model.getEntities(2):
    x, _, _ = gmsh.model.occ.getCenterOfMass(dim, tag)
    faces["inlet" if x < 1e-9 else "outlet" if x > 1 - 1e-9 else "walls"].append(tag)
for name, tags in faces.items():
    gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, tags), name)
gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, [v]), "fluid")
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.25)
gmsh.model.mesh.generate(3)
gmsh.model.mesh.setOrder(2)
gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
gmsh.write("box_3d.msh")
gmsh.finalize()

# The broken copy: the first interior mid-edge node (not on the boundary) moved by 2 in x.
text = open("box_3d.msh").read()
head, nodes, tail = re.split(r"\$Nodes\n|\$EndNodes\n", text)
lines = nodes.splitlines()
for i, line in enumerate(lines[1:], 1):
    k, x, y, z = line.split()
    x, y, z = float(x), float(y), float(z)
    inside = 0 < x < 1 and 0 < y < 0.5 and 0 < z < 0.5
    if inside and abs(x * 4 - round(x * 4)) > 1e-6:  # not a vertex of the 0.25 lattice: a mid node
        lines[i] = f"{k} {x + 2} {y} {z}"
        break
open("inverted_tetrahedron.msh", "w").write(head + "$Nodes\n" + "\n".join(lines) + "\n$EndNodes\n" + tail)
