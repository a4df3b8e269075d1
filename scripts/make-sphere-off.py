#!/usr/bin/env python3
"""Write a closed sphere of about FACES triangles as OFF: a cube's faces cut into n x n squares,
two triangles each, pushed onto the unit sphere (near-uniform triangles, no poles). For measuring
zipit on meshes far above the working resolution (README "Limits").

    scripts/make-sphere-off.py 5000000 /tmp/sphere5m.off
"""
import math
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make-sphere-off.py FACES OUT.off")
    faces = int(sys.argv[1])
    n = max(1, round(math.sqrt(faces / 12)))
    index = {}
    points = []

    def vertex(c):
        if c not in index:
            x, y, z = (2 * t / n - 1 for t in c)
            r = math.sqrt(x * x + y * y + z * z)
            index[c] = len(points)
            points.append((x / r, y / r, z / r))
        return index[c]

    # Each cube face: a fixed axis at 0 or n, the other two running over the grid, oriented outward.
    tris = []
    for axis in range(3):
        for side in (0, n):
            u_axis, v_axis = [a for a in range(3) if a != axis]
            flip = (side == 0) != ((axis == 1))  # keeps every face's normal pointing outward
            for i in range(n):
                for j in range(n):
                    quad = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        c = [0, 0, 0]
                        c[axis], c[u_axis], c[v_axis] = side, i + di, j + dj
                        quad.append(vertex(tuple(c)))
                    a, b, c_, d = quad
                    if flip:
                        tris.append((a, c_, b))
                        tris.append((a, d, c_))
                    else:
                        tris.append((a, b, c_))
                        tris.append((a, c_, d))
    with open(sys.argv[2], "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), len(tris)))
        out.write("".join("%.9f %.9f %.9f\n" % p for p in points))
        out.write("".join("3 %d %d %d\n" % t for t in tris))
    print("wrote %s: %d vertices, %d faces" % (sys.argv[2], len(points), len(tris)))


if __name__ == "__main__":
    main()
