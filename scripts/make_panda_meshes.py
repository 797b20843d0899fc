#!/usr/bin/env python3
"""Writes ajar's Panda-class arm, worlds/robots/panda.urdf, and its collision meshes
(worlds/robots/panda_meshes/*.obj) from the arm's published Craig-DH table alone: no model is
downloaded.

Each link's collision body is the convex hull of a few spheres and discs placed along the arm's
axes at q = 0 (the arm straight up, the hand pointing down at x = 0.088 m), sized after the Panda's
datasheet outline (link radii 5-9 cm). The hulls are written as Wavefront OBJ, one per link, in the
link's own frame (the DH frame of its joint), vertices in metres, faces counter-clockwise seen from
outside. The masses are the identified ones of Gaz et al., "Dynamic Identification of the Franka
Emika Panda Robot With Retrieval of Feasible Parameters Using Penalty-Based Optimization", IEEE
RA-L 2019, rounded to 10 g; the centres of mass and the (diagonal) inertias are estimates: those of
each hull filled uniformly with the link's mass, off-diagonal products dropped (ajar's links take
diagonal inertias in link axes). Python 3 standard library only.

Usage: scripts/make_panda_meshes.py [OUT_DIR]   (default worlds/robots: panda.urdf, panda_meshes/)
Deterministic: the same files every run.
"""
import math
import os
import sys

# Craig (modified) DH of the Panda: a_{i-1}, d_i, alpha_{i-1} for joints 1..7 and the flange.
A = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088, 0.0]
D = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0, 0.107]
ALPHA = [0.0, -math.pi / 2, math.pi / 2, math.pi / 2, -math.pi / 2, math.pi / 2, math.pi / 2, 0.0]



def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def dh(a, d, alpha):
    """RotX(alpha) TransX(a) TransZ(d) at theta = 0."""
    c, s = math.cos(alpha), math.sin(alpha)
    return [[1, 0, 0, a], [0, c, -s, -s * d], [0, s, c, c * d], [0, 0, 0, 1]]


def inverse(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0, 0, 0, 1]]


def apply(t, p):
    return tuple(sum(t[i][k] * p[k] for k in range(3)) + t[i][3] for i in range(3))


# X_0i: the frame of link i (i = 0 the base, 1..7 the links, 8 the flange) in the base frame, q = 0.
FRAMES = [[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]]
for i in range(8):
    FRAMES.append(matmul(FRAMES[-1], dh(A[i], D[i], ALPHA[i])))


def sphere(c, r, n_lat=6, n_lon=12):
    pts = [(c[0], c[1], c[2] + r), (c[0], c[1], c[2] - r)]
    for i in range(1, n_lat):
        th = math.pi * i / n_lat
        for j in range(n_lon):
            ph = 2 * math.pi * j / n_lon
            pts.append((c[0] + r * math.sin(th) * math.cos(ph), c[1] + r * math.sin(th) * math.sin(ph),
                        c[2] + r * math.cos(th)))
    return pts


def disc(c, axis, r, n=16):
    """A circle of radius r about c, normal to the coordinate axis 'x', 'y' or 'z'."""
    pts = []
    for j in range(n):
        u, v = r * math.cos(2 * math.pi * j / n), r * math.sin(2 * math.pi * j / n)
        pts.append({'x': (c[0], c[1] + u, c[2] + v), 'y': (c[0] + u, c[1], c[2] + v),
                    'z': (c[0] + u, c[1] + v, c[2])}[axis])
    return pts


def box(lo, hi):
    return [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]


# The hand sits on a 45 deg angled adapter: its frame (panda_hand) is the flange frame
# (panda_link8) pitched by HAND_PITCH about the flange's y axis, its origin ADAPTER_M along the
# flange axis and shifted so that the hand body's centre lies on the flange axis. Why: with the
# Panda's wrist range (J6 in [-1, 215] deg) an axial hand cannot point horizontally at the kitchen's
# low, near handles (the sash at 0.72 m and 0.35 m high, the stiff drawer at 0.22 m high): the
# forearm could then point at most 30 deg below the horizontal. Pitched by 45 deg it may point 75 deg
# below, and every kitchen handle is reached with J6 at 185 deg at most.
HAND_PITCH = math.pi / 4
ADAPTER_M = 0.02
HAND_DEPTH_M = 0.065   # the hand body along its own z, from its mount
# Distance of the grasp point (between the fingertips) beyond the hand's mount: Franka's TCP, 0.1034 m.
GRASP_M = 0.1034
# panda_hand in panda_link8: (xyz, pitch)
HAND_ORIGIN = (-HAND_DEPTH_M / 2 * math.sin(HAND_PITCH), 0.0, ADAPTER_M)

# In the hand's own frame: the body 0.16 m wide (y), 0.06 m deep (x), HAND_DEPTH_M long (z), and
# two fingers 2 cm square, 5 cm apart, whose tips reach 1 cm past the grasp point.
HAND_BODIES = [
    ('hand', box((-0.03, -0.08, 0.0), (0.03, 0.08, HAND_DEPTH_M))),
    ('finger_left', box((-0.01, 0.015, HAND_DEPTH_M), (0.01, 0.035, GRASP_M + 0.01))),
    ('finger_right', box((-0.01, -0.035, HAND_DEPTH_M), (0.01, -0.015, GRASP_M + 0.01))),
]
HAND_MASS_KG = 0.73   # hand, fingers and adapter

Z7 = FRAMES[7][2][3]          # height of the J6/J7 line at q = 0 (1.033 m)
FLANGE = FRAMES[8][2][3]      # height of the flange at q = 0 (0.926 m); the hand points down
XW = 0.088                    # the wrist's x offset at q = 0

# Bodies in base coordinates at q = 0: (name, link frame index, points, mass kg).
BODIES = [
    ('link0', 0, disc((0, 0, 0.0), 'z', 0.09) + disc((-0.02, 0, 0.14), 'z', 0.08), 2.92),
    ('link1', 1, disc((0, 0, 0.145), 'z', 0.065) + sphere((0, 0, 0.333), 0.068), 4.97),
    ('link2', 2, sphere((0, 0, 0.333), 0.068) + sphere((0, 0, 0.47), 0.062), 0.65),
    ('link3', 3, sphere((0, 0, 0.52), 0.06) + sphere((0, 0, 0.649), 0.06)
     + sphere((0.0825, 0, 0.649), 0.058), 3.23),
    ('link4', 4, sphere((0.0825, 0, 0.649), 0.058) + sphere((0.0825, 0, 0.72), 0.055)
     + sphere((0, 0, 0.76), 0.055), 3.59),
    ('link5', 5, sphere((0, 0, 0.80), 0.055) + sphere((0, 0, Z7), 0.055)
     + sphere((0, 0.03, 0.93), 0.04), 1.23),
    ('link6', 6, sphere((0, 0, Z7), 0.052) + sphere((XW, 0, Z7), 0.05), 1.67),
    ('link7', 7, sphere((XW, 0, Z7 - 0.01), 0.045) + disc((XW, 0, FLANGE + 0.005), 'z', 0.045), 0.74),
]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def hull(points):
    """Incremental convex hull: (vertices, triangles counter-clockwise seen from outside)."""
    pts = list(dict.fromkeys((round(p[0], 9), round(p[1], 9), round(p[2], 9)) for p in points))
    eps = 1e-9
    i0 = min(range(len(pts)), key=lambda i: pts[i])
    i1 = max(range(len(pts)), key=lambda i: dot(sub(pts[i], pts[i0]), sub(pts[i], pts[i0])))
    i2 = max(range(len(pts)), key=lambda i: dot(cross(sub(pts[i1], pts[i0]), sub(pts[i], pts[i0])),
                                                 cross(sub(pts[i1], pts[i0]), sub(pts[i], pts[i0]))))
    n = cross(sub(pts[i1], pts[i0]), sub(pts[i2], pts[i0]))
    i3 = max(range(len(pts)), key=lambda i: abs(dot(n, sub(pts[i], pts[i0]))))
    inside = tuple(sum(pts[i][k] for i in (i0, i1, i2, i3)) / 4 for k in range(3))
    faces = []

    def add(a, b, c):
        if dot(cross(sub(pts[b], pts[a]), sub(pts[c], pts[a])), sub(pts[a], inside)) < 0:
            b, c = c, b
        faces.append((a, b, c))

    for f in ((i0, i1, i2), (i0, i1, i3), (i0, i2, i3), (i1, i2, i3)):
        add(*f)
    for i, p in enumerate(pts):
        if i in (i0, i1, i2, i3):
            continue
        seen = [f for f in faces
                if dot(cross(sub(pts[f[1]], pts[f[0]]), sub(pts[f[2]], pts[f[0]])), sub(p, pts[f[0]])) > eps]
        if not seen:
            continue
        edges = {(f[k], f[(k + 1) % 3]) for f in seen for k in range(3)}
        horizon = [e for e in edges if (e[1], e[0]) not in edges]
        faces = [f for f in faces if f not in seen] + [(a, b, i) for a, b in horizon]
    used = sorted({v for f in faces for v in f})
    index = {v: k for k, v in enumerate(used)}
    return [pts[v] for v in used], [tuple(index[v] for v in f) for f in faces]


def mass_properties(vertices, triangles, mass):
    """Centre of mass and inertia about it (3x3) of the uniformly filled hull of `mass`."""
    o = vertices[0]
    volume, first, second = 0.0, [0.0] * 3, [[0.0] * 3 for _ in range(3)]
    for t in triangles:
        a, b, c = (sub(vertices[k], o) for k in t)
        v = dot(a, cross(b, c)) / 6
        volume += v
        for i in range(3):
            first[i] += v * (a[i] + b[i] + c[i]) / 4
            for j in range(3):
                # The second moment of a tetrahedron with a vertex at the origin.
                second[i][j] += v / 20 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + (a[i] + b[i] + c[i]) *
                                          (a[j] + b[j] + c[j]))
    rho = mass / volume
    com = [first[i] / volume for i in range(3)]
    s = [[rho * second[i][j] - mass * com[i] * com[j] for j in range(3)] for i in range(3)]
    trace = s[0][0] + s[1][1] + s[2][2]
    inertia = [[(trace if i == j else 0) - s[i][j] for j in range(3)] for i in range(3)]
    return volume, tuple(com[i] + o[i] for i in range(3)), inertia


# Franka's datasheet: position limits (rad), speed limits (rad/s), torque limits (N m).
LOWER = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
UPPER = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
VELOCITY = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
EFFORT = [87, 87, 87, 87, 12, 12, 12]


def num(x):
    text = '%.6g' % x
    return '0' if text in ('0', '-0') else text


def write_obj(path, title, vertices, triangles):
    with open(path, 'w') as f:
        f.write('# %s: a convex hull written by scripts/make_panda_meshes.py, metres.\n' % title)
        for v in vertices:
            f.write('v %.6f %.6f %.6f\n' % v)
        for t in triangles:
            f.write('f %d %d %d\n' % (t[0] + 1, t[1] + 1, t[2] + 1))


URDF_HEAD = """<?xml version="1.0"?>
<!-- Written by scripts/make_panda_meshes.py (run it again instead of editing this file).
     A Franka Emika Panda-class 7-DoF torque-controlled arm for ajar, from the Panda's published
     kinematic parameters: the Craig (modified) DH table
       a     = [0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0] m
       d     = [0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107] m
       alpha = [0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2, 0]
     (the offsets of 0.0825 m at the elbow and 0.088 m at the wrist set it apart from the LWR):
     each joint's origin xyz = (a, -sin(alpha) d, cos(alpha) d), rpy = (alpha, 0, 0).
     Limits: Franka's datasheet (positions; 2.175 / 2.61 rad/s; 87 / 12 N m).
     Masses: the identified values of Gaz et al. (IEEE RA-L 2019), rounded to 10 g. Centres of mass
     and inertias are estimates, not Franka data: each link's convex hull filled uniformly with its
     mass, the off-diagonal products dropped (every <inertial> has rpy="0 0 0" and a diagonal
     inertia in link axes, as ajar's Bullet scene takes them).
     Collision geometry: one convex hull per link (panda_meshes/*.obj, in each link's frame).
     Joint damping and friction are not modelled (Bullet ignores them).
     Zero configuration: the arm straight up, the flange pointing down at x = 0.088 m.
     The hand is part of this file: a 0.73 kg body with two fixed fingers on a 45 deg angled adapter
     (panda_hand: the flange frame panda_link8 pitched 45 deg about its y axis, 2 cm out); the grasp
     point panda_grasp lies between the fingertips, 0.1034 m along the hand's axis (Franka's TCP).
     The adapter is ajar's choice, not Franka's: with J6 in [-1, 215] deg an axial hand cannot point
     horizontally at the kitchen's low, near handles (scripts/make_panda_meshes.py says why). -->
<robot name="panda">
"""


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'worlds', 'robots')
    out_dir = sys.argv[1] if len(sys.argv) > 1 else root
    mesh_dir = os.path.join(out_dir, 'panda_meshes')
    os.makedirs(mesh_dir, exist_ok=True)
    urdf = [URDF_HEAD]
    for index, (name, frame, points, mass) in enumerate(BODIES):
        to_link = inverse(FRAMES[frame])
        vertices, triangles = hull([apply(to_link, p) for p in points])
        write_obj(os.path.join(mesh_dir, name + '.obj'), 'panda_%s of ajar\'s Panda-class arm, in its frame' % name,
                  vertices, triangles)
        volume, com, inertia = mass_properties(vertices, triangles, mass)
        print('%-12s %3d vertices %3d triangles  volume %.6f m^3' % (name, len(vertices), len(triangles), volume))
        urdf.append("""  <link name="panda_%s">
    <inertial>
      <origin xyz="%s %s %s" rpy="0 0 0"/>
      <mass value="%s"/>
      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/%s.obj"/></geometry>
    </collision>
  </link>
""" % (name, num(com[0]), num(com[1]), num(com[2]), num(mass), num(inertia[0][0]), num(inertia[1][1]),
       num(inertia[2][2]), name))
        if index < 7:
            a, d, alpha = A[index], D[index], ALPHA[index]
            urdf.append("""  <joint name="panda_joint%d" type="revolute">
    <parent link="panda_link%d"/>
    <child link="panda_link%d"/>
    <origin xyz="%s %s %s" rpy="%s 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>
  </joint>
""" % (index + 1, index, index + 1, num(a), num(-math.sin(alpha) * d), num(math.cos(alpha) * d),
       '%.16g' % alpha if alpha else '0', LOWER[index], UPPER[index], EFFORT[index], VELOCITY[index]))
    for name, points in HAND_BODIES:
        vertices, triangles = hull(points)
        write_obj(os.path.join(mesh_dir, name + '.obj'), '%s of ajar\'s Panda-class arm, in panda_hand' % name,
                  vertices, triangles)
        print('%-12s %3d vertices %3d triangles' % (name, len(vertices), len(triangles)))
    # The hand's inertia: a 0.16 x 0.06 x 0.065 m box of HAND_MASS_KG about its centre, with its x and
    # z moments made equal (their mean) so that it stays diagonal in the flange's axes, 45 deg away.
    m = HAND_MASS_KG
    ixz = m * ((0.16 ** 2 + HAND_DEPTH_M ** 2) + (0.16 ** 2 + 0.06 ** 2)) / 24
    iyy = m * (0.06 ** 2 + HAND_DEPTH_M ** 2) / 12
    urdf.append("""  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/>
    <child link="panda_link8"/>
    <origin xyz="0 0 %s" rpy="0 0 0"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/>
    <child link="panda_hand"/>
    <origin xyz="%s %s %s" rpy="0 %.16g 0"/>
  </joint>
  <link name="panda_hand">
    <inertial>
      <origin xyz="0 0 %s" rpy="0 0 0"/>
      <mass value="%s"/>
      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>
    </inertial>
    <collision>
      <geometry><mesh filename="panda_meshes/hand.obj"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="panda_meshes/finger_left.obj"/></geometry>
    </collision>
    <collision>
      <geometry><mesh filename="panda_meshes/finger_right.obj"/></geometry>
    </collision>
  </link>
  <joint name="panda_grasp_joint" type="fixed">
    <parent link="panda_hand"/>
    <child link="panda_grasp"/>
    <origin xyz="0 0 %s" rpy="0 0 0"/>
  </joint>
  <link name="panda_grasp"/>
</robot>
""" % (num(D[7]), '%.12g' % HAND_ORIGIN[0], num(HAND_ORIGIN[1]), num(HAND_ORIGIN[2]), HAND_PITCH,
       num(HAND_DEPTH_M / 2), num(m), num(ixz), num(iyy), num(ixz), num(GRASP_M)))
    with open(os.path.join(out_dir, 'panda.urdf'), 'w') as f:
        f.write(''.join(urdf))


if __name__ == '__main__':
    main()
