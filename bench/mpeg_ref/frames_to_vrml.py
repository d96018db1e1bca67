#!/usr/bin/env python3
"""Writes OBJ frames as the VRML 2.0 animation the MPEG-4 AFX reference encoder reads
(`FAMCEncoder NAME ...` reads NAME.wrl: an IndexedFaceSet, the key frame, and a
CoordinateInterpolator whose keys are the frames the access unit codes). Frames are taken in numeric
order of their file names.

usage: frames_to_vrml.py FRAMES_DIR OUT.wrl [--key I] [--first I] [--count N] [--vertices V]
                         [--partition K PARTITION.txt]
  --key I        frame used as the key frame (default 0)
  --first/count  the frames the access unit codes (default 0 and 20)
  --vertices V   keep a connected cut of V vertices (breadth-first from vertex 0, component after component) and its triangles
  --partition K  also write a K-cluster partition (slabs of equal size along x of the key frame) in the
                 reference encoder's NAME_partition.txt format (used with globalRMSE -1)
"""
import argparse
import os
import re


def read_obj(path):
    points, faces = [], []
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                points.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == "f":
                faces.append([int(x.split("/")[0]) - 1 for x in t[1:4]])
    return points, faces


def cut(faces, n_points, keep):
    adj = [[] for _ in range(n_points)]
    for a, b, c in faces:
        adj[a] += [b, c]
        adj[b] += [c, a]
        adj[c] += [a, b]
    order, seen = [], set()
    for seed in range(n_points):  # breadth first, component after component
        if len(order) >= keep:
            break
        if seed in seen:
            continue
        seen.add(seed)
        order.append(seed)
        i = len(order) - 1
        while i < len(order) and len(order) < keep:
            for n in adj[order[i]]:
                if n not in seen and len(order) < keep:
                    seen.add(n)
                    order.append(n)
            i += 1
    new = {v: i for i, v in enumerate(sorted(order))}
    kept = [[new[v] for v in f] for f in faces if all(v in new for v in f)]
    return sorted(order), kept


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("frames_dir")
    ap.add_argument("out")
    ap.add_argument("--key", type=int, default=0)
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("--vertices", type=int, default=0)
    ap.add_argument("--partition", nargs=2)
    a = ap.parse_args()
    names = sorted((n for n in os.listdir(a.frames_dir) if n.endswith(".obj")),
                   key=lambda n: [int(x) if x.isdigit() else x for x in re.split(r"(\d+)", n)])
    key_points, faces = read_obj(os.path.join(a.frames_dir, names[a.key]))
    frames = [read_obj(os.path.join(a.frames_dir, n))[0] for n in names[a.first:a.first + a.count]]
    keep = list(range(len(key_points)))
    if a.vertices:
        keep, faces = cut(faces, len(key_points), a.vertices)
    pts = lambda fr: [fr[v] for v in keep]
    with open(a.out, "w") as f:
        f.write("#VRML V2.0 utf8\n\nGroup {\n children [\n Shape {\n geometry IndexedFaceSet {\n")
        f.write("  coord DEF co Coordinate {\n   point [\n")
        f.write(",\n".join("%.6f %.6f %.6f" % p for p in pts(key_points)))
        f.write("\n   ]\n  }\n  coordIndex [\n")
        f.write(",\n".join("%d %d %d -1" % tuple(face) for face in faces))
        f.write("\n  ]\n }\n }\n DEF ci CoordinateInterpolator {\n  key [ ")
        f.write(" ".join("%.6f" % (k / max(1, a.count - 1)) for k in range(a.count)))
        f.write(" ]\n  keyValue [\n")
        f.write(",\n".join("%.6f %.6f %.6f" % p for fr in frames for p in pts(fr)))
        f.write("\n  ]\n }\n ]\n}\n")
    if a.partition:
        k = int(a.partition[0])
        xs = sorted(range(len(keep)), key=lambda i: key_points[keep[i]][0])
        cluster = [0] * len(keep)
        for rank, i in enumerate(xs):
            cluster[i] = rank * k // len(keep)
        with open(a.partition[1], "w") as f:
            f.write("".join("%d\n" % c for c in cluster))


if __name__ == "__main__":
    main()
