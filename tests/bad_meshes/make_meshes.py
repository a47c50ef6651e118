#!/usr/bin/env python3
# Run in this folder: python3 make_meshes.py
# Writes the broken .msh fixtures of tests/bad_meshes (MSH 2.2 ASCII): a unit-square channel
# on an n x n node grid, each square split along its rising diagonal.
def grid(n):
    nodes = {}
    for j in range(n):
        for i in range(n):
            nodes[j * n + i + 1] = (i / (n - 1), j / (n - 1), 0.0)
    tris = []
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j*n+i+1, j*n+i+2, (j+1)*n+i+2, (j+1)*n+i+1
            tris.append(((j, i), (a, b, c)))
            tris.append(((j, i), (a, c, d)))
    lines = []
    for k in range(n - 1):
        lines.append((1, (k*n + 1, (k+1)*n + 1)))            # inlet x = 0
        lines.append((2, (k*n + n, (k+1)*n + n)))            # outlet x = 1
        lines.append((3, (k + 1, k + 2)))                    # walls y = 0
        lines.append((3, ((n-1)*n + k + 1, (n-1)*n + k + 2)))  # walls y = 1
    return nodes, tris, lines

def write(name, comment, nodes, tris, lines, extra=()):
    els = []
    for tag, (a, b) in lines:
        els.append(f"1 2 {tag} {tag} {a} {b}")
    for _, (a, b, c) in tris:
        els.append(f"2 2 10 10 {a} {b} {c}")
    els += list(extra)
    with open(name, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        f.write('$PhysicalNames\n4\n1 1 "inlet"\n1 2 "outlet"\n1 3 "walls"\n2 10 "fluid"\n$EndPhysicalNames\n')
        f.write(f"$Nodes\n{len(nodes)}\n")
        for k, (x, y, z) in sorted(nodes.items()):
            f.write(f"{k} {x:.17g} {y:.17g} {z:.17g}\n")
        f.write("$EndNodes\n")
        f.write(f"$Elements\n{len(els)}\n")
        for i, e in enumerate(els):
            t, rest = e.split(" ", 1)
            f.write(f"{i+1} {t} {rest}\n")
        f.write("$EndElements\n")
    print(name, comment)

n, t, l = grid(3)
write("square.msh", "valid", n, t, l)
n2 = dict(n); n2[5] = (5.0, 5.0, 0.0)   # the centre node far outside: its six triangles span the domain
write("tangled.msh", "tangled", n2, t, l)
n, t, l = grid(4)
write("hole.msh", "hole", n, [x for x in t if x[0] != (1, 1)], l)
n, t, l = grid(3)
write("duplicate_triangle.msh", "duplicate", n, t + [t[2]], l)
n4 = dict(n); n4[5] = (float("nan"), 0.5, 0.0)   # Gmsh reads it; its cells were reported as inverted
write("nan_node.msh", "nan", n4, t, l)
n3 = dict(n); n3[10] = (0.5, 0.5, 1.0)
write("tetrahedron.msh", "tet", n3, t, l, extra=["4 2 11 11 1 2 4 10"])
