#!/usr/bin/env python3
"""Writes the test robot's visual meshes (meshes/link_N.stl): a small box each, binary STL.

ajar reads a robot's <collision> elements only; the visuals are here because public descriptions
name their meshes under package://, which the suite's input hash must resolve.
Run from this folder: python3 make_meshes.py
"""
import struct


def box(path, hx, hy, hz, z0):
    v = [(sx * hx, sy * hy, z0 + sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    faces = [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1),
             (2, 3, 7), (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)]
    with open(path, "wb") as out:
        out.write(b"ajar test robot visual placeholder".ljust(80, b" "))
        out.write(struct.pack("<I", len(faces)))
        for face in faces:
            out.write(struct.pack("<3f", 0, 0, 0))
            for i in face:
                out.write(struct.pack("<3f", *v[i]))
            out.write(struct.pack("<H", 0))


for link in range(8):
    box("meshes/link_%d.stl" % link, 0.06, 0.06, 0.1, 0.1)
