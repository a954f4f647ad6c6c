#!/usr/bin/env python3
"""Writes the built-in office's mesh in two formats from one description.

    python3 assets/office/generate_office.py      (from the repository root)

Outputs, beside this script:
  office.obj + office.mtl   Z up, metres (what assets/office/office.yaml loads)
  office.gltf               glTF 2.0, Y up as the glTF spec (and Blender's exporter) has it,
                            buffers embedded; assets/office/office-gltf.yaml loads it

The two files are written by two independent encoders, so the test that loads both and compares
their geometry checks the loader's handling of both formats and of the up axis. The layout and its
dimensions are documented in docs/office.md. Only the Python standard library is used; this is a
developer's tool, not needed to build or run officebot.
"""
import base64
import json
import math
import struct
from pathlib import Path

HERE = Path(__file__).resolve().parent

# --- Layout (metres, x east, y north, z up) -------------------------------------------------
WIDTH, DEPTH = 1.6, 1.2          # outer wall centre lines
CORRIDOR = (0.45, 0.75)          # corridor between these y
WALL_T, WALL_H = 0.02, 0.10      # wall thickness and height
DOOR_W = 0.14                    # clear opening of a doorway
POST_W, POST_D = 0.03, 0.03      # door-frame posts: width along the wall, depth across it
LINTEL_Z = 0.075                 # bottom of the lintel (the robot is 0.03 m tall)
PANEL_T = 0.01                   # a closed door's panel thickness

ROOMS = {
    # id: (name, x range, y range, door x, door wall y, frame colour, floor colour)
    1: ("room 1", (0.0, 0.8), (0.75, 1.2), 0.55, 0.75, (0.85, 0.08, 0.08), (0.93, 0.62, 0.62)),
    2: ("room 2", (0.8, 1.6), (0.75, 1.2), 1.05, 0.75, (0.08, 0.70, 0.12), (0.62, 0.88, 0.64)),
    3: ("room 3", (0.0, 0.8), (0.0, 0.45), 0.30, 0.45, (0.10, 0.22, 0.90), (0.62, 0.70, 0.95)),
    4: ("room 4", (0.8, 1.6), (0.0, 0.45), 1.25, 0.45, (0.90, 0.78, 0.06), (0.95, 0.91, 0.60)),
}
# Where objects are fetched or delivered, under the room's light (x, y); lamp height above it.
PLACES = {1: (0.18, 1.06), 2: (1.44, 1.07), 3: (0.16, 0.12), 4: (1.45, 0.13)}
LAMP_Z, LAMP_SIZE = 0.09, 0.02
OBJECT_R, OBJECT_H, OBJECT_SIDES = 0.008, 0.02, 16

WALL_RGB = (0.82, 0.82, 0.80)
CORRIDOR_FLOOR_RGB = (0.55, 0.55, 0.55)
PANEL_RGB = (0.0, 0.0, 0.0)
LAMP_RGB = (1.0, 0.95, 0.75)
OBJECT_RGB = (0.92, 0.92, 0.95)


class Mesh:
    """One named node: triangles with flat normals and one material."""

    def __init__(self, name, material):
        self.name, self.material = name, material
        self.positions, self.normals, self.indices = [], [], []

    def quad(self, a, b, c, d, n):
        base = len(self.positions)
        self.positions += [a, b, c, d]
        self.normals += [n] * 4
        self.indices += [base, base + 1, base + 2, base, base + 2, base + 3]

    def box(self, x0, x1, y0, y1, z0, z1):
        # Six faces, counter-clockwise seen from outside.
        self.quad((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1), (0, 0, 1))
        self.quad((x0, y1, z0), (x1, y1, z0), (x1, y0, z0), (x0, y0, z0), (0, 0, -1))
        self.quad((x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1), (0, -1, 0))
        self.quad((x1, y1, z0), (x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (0, 1, 0))
        self.quad((x0, y1, z0), (x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (-1, 0, 0))
        self.quad((x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1), (1, 0, 0))

    def floor(self, x0, x1, y0, y1):
        self.quad((x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0), (0, 0, 1))

    def cylinder(self, cx, cy, r, h, sides):
        for i in range(sides):
            a0, a1 = 2 * math.pi * i / sides, 2 * math.pi * (i + 1) / sides
            p0, p1 = (cx + r * math.cos(a0), cy + r * math.sin(a0)), (cx + r * math.cos(a1), cy + r * math.sin(a1))
            am = 0.5 * (a0 + a1)
            self.quad((p0[0], p0[1], 0.0), (p1[0], p1[1], 0.0), (p1[0], p1[1], h), (p0[0], p0[1], h),
                      (math.cos(am), math.sin(am), 0.0))
            base = len(self.positions)
            self.positions += [(cx, cy, h), (p0[0], p0[1], h), (p1[0], p1[1], h)]
            self.normals += [(0, 0, 1)] * 3
            self.indices += [base, base + 1, base + 2]
            base = len(self.positions)
            self.positions += [(cx, cy, 0.0), (p1[0], p1[1], 0.0), (p0[0], p0[1], 0.0)]
            self.normals += [(0, 0, -1)] * 3
            self.indices += [base, base + 1, base + 2]


def horizontal_wall(mesh, y, x0, x1, gaps):
    """A wall along x at y from x0 to x1, with doorway gaps [(gx0, gx1), ...]."""
    x = x0
    for g0, g1 in sorted(gaps):
        if g0 > x:
            mesh.box(x, g0, y - WALL_T / 2, y + WALL_T / 2, 0.0, WALL_H)
        x = g1
    if x1 > x:
        mesh.box(x, x1, y - WALL_T / 2, y + WALL_T / 2, 0.0, WALL_H)


def build():
    materials = {
        "wall": WALL_RGB, "corridor_floor": CORRIDOR_FLOOR_RGB, "door_panel": PANEL_RGB,
        "lamp": LAMP_RGB, "object": OBJECT_RGB,
    }
    meshes = []
    walls = Mesh("walls", "wall")
    half = WALL_T / 2
    # Outer walls (the corners overlap by half a thickness so the shell is closed).
    walls.box(-half, WIDTH + half, -half, half, 0.0, WALL_H)
    walls.box(-half, WIDTH + half, DEPTH - half, DEPTH + half, 0.0, WALL_H)
    walls.box(-half, half, half, DEPTH - half, 0.0, WALL_H)
    walls.box(WIDTH - half, WIDTH + half, half, DEPTH - half, 0.0, WALL_H)
    # Corridor walls with one doorway (opening plus its posts) per room.
    for wall_y in CORRIDOR:
        gaps = [(r[3] - DOOR_W / 2 - POST_W, r[3] + DOOR_W / 2 + POST_W) for r in ROOMS.values() if r[4] == wall_y]
        horizontal_wall(walls, wall_y, half, WIDTH - half, gaps)
    # Walls between the rooms on each side of the corridor.
    walls.box(0.8 - half, 0.8 + half, CORRIDOR[1] + half, DEPTH - half, 0.0, WALL_H)
    walls.box(0.8 - half, 0.8 + half, half, CORRIDOR[0] - half, 0.0, WALL_H)
    meshes.append(walls)

    corridor = Mesh("floor_corridor", "corridor_floor")
    corridor.floor(half, WIDTH - half, CORRIDOR[0] - half, CORRIDOR[1] + half)
    meshes.append(corridor)

    for rid, (name, (x0, x1), (y0, y1), door_x, wall_y, frame_rgb, floor_rgb) in ROOMS.items():
        materials[f"room{rid}_floor"] = floor_rgb
        materials[f"door{rid}_frame"] = frame_rgb
        floor = Mesh(f"floor_room{rid}", f"room{rid}_floor")
        # The floor runs to the wall centre lines (walls stand on it).
        floor.floor(x0 + half if x0 == 0.0 else x0, x1 - half if x1 == WIDTH else x1,
                    y0 + half if y0 == 0.0 else y0, y1 - half if y1 == DEPTH else y1)
        meshes.append(floor)

        frame = Mesh(f"door{rid}_frame", f"door{rid}_frame")
        d0, d1 = door_x - DOOR_W / 2, door_x + DOOR_W / 2
        py0, py1 = wall_y - POST_D / 2, wall_y + POST_D / 2
        frame.box(d0 - POST_W, d0, py0, py1, 0.0, WALL_H)
        frame.box(d1, d1 + POST_W, py0, py1, 0.0, WALL_H)
        frame.box(d0, d1, py0, py1, LINTEL_Z, WALL_H)
        meshes.append(frame)

        panel = Mesh(f"door{rid}_panel", "door_panel")
        panel.box(d0, d1, wall_y - PANEL_T / 2, wall_y + PANEL_T / 2, 0.0, LINTEL_Z)
        meshes.append(panel)

        px, py = PLACES[rid]
        lamp = Mesh(f"lamp{rid}", "lamp")
        s = LAMP_SIZE / 2
        lamp.box(px - s, px + s, py - s, py + s, LAMP_Z - s, LAMP_Z + s)
        meshes.append(lamp)

        obj = Mesh(f"object{rid}", "object")
        obj.cylinder(px, py, OBJECT_R, OBJECT_H, OBJECT_SIDES)
        meshes.append(obj)
    return meshes, materials


def write_obj(meshes, materials):
    lines = ["# officebot built-in office (generated by generate_office.py): metres, Z up", "mtllib office.mtl"]
    base = 1
    for m in meshes:
        lines.append(f"o {m.name}")
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in m.positions]
        lines += [f"vn {x:.6f} {y:.6f} {z:.6f}" for x, y, z in m.normals]
        lines.append(f"usemtl {m.material}")
        for i in range(0, len(m.indices), 3):
            a, b, c = (base + k for k in m.indices[i:i + 3])
            lines.append(f"f {a}//{a} {b}//{b} {c}//{c}")
        base += len(m.positions)
    (HERE / "office.obj").write_text("\n".join(lines) + "\n")
    mtl = ["# officebot built-in office materials"]
    for name, (r, g, b) in materials.items():
        mtl += [f"newmtl {name}", f"Kd {r:.4f} {g:.4f} {b:.4f}", "Ka 0 0 0", "Ks 0 0 0", "illum 1", ""]
    (HERE / "office.mtl").write_text("\n".join(mtl))


def write_gltf(meshes, materials):
    # Z up -> glTF's Y up: (x, y, z) -> (x, z, -y).
    def yup(p):
        return (p[0], p[2], -p[1])

    blob = bytearray()
    views, accessors, gl_meshes, nodes = [], [], [], []
    mat_names = list(materials)
    for m in meshes:
        pos = [yup(p) for p in m.positions]
        nrm = [yup(n) for n in m.normals]
        for data, fmt, kind, target in ((pos, "3f", "VEC3", 34962), (nrm, "3f", "VEC3", 34962)):
            offset = len(blob)
            for v in data:
                blob += struct.pack("<" + fmt, *v)
            views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset, "target": target})
            acc = {"bufferView": len(views) - 1, "componentType": 5126, "count": len(data), "type": kind}
            if data is pos:
                acc["min"] = [min(v[k] for v in pos) for k in range(3)]
                acc["max"] = [max(v[k] for v in pos) for k in range(3)]
            accessors.append(acc)
        offset = len(blob)
        for i in m.indices:
            blob += struct.pack("<I", i)
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob) - offset, "target": 34963})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5125, "count": len(m.indices), "type": "SCALAR"})
        n = len(accessors)
        gl_meshes.append({"name": m.name, "primitives": [{
            "attributes": {"POSITION": n - 3, "NORMAL": n - 2}, "indices": n - 1,
            "material": mat_names.index(m.material)}]})
        nodes.append({"name": m.name, "mesh": len(gl_meshes) - 1})
    gltf = {
        "asset": {"version": "2.0", "generator": "officebot generate_office.py"},
        "scene": 0, "scenes": [{"name": "office", "nodes": list(range(len(nodes)))}],
        "nodes": nodes, "meshes": gl_meshes,
        "materials": [{"name": k, "pbrMetallicRoughness": {"baseColorFactor": [*v, 1.0], "metallicFactor": 0.0,
                                                             "roughnessFactor": 1.0}} for k, v in materials.items()],
        "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
    }
    (HERE / "office.gltf").write_text(json.dumps(gltf, indent=1) + "\n")


if __name__ == "__main__":
    ms, mats = build()
    write_obj(ms, mats)
    write_gltf(ms, mats)
    print(f"wrote {len(ms)} nodes, {sum(len(m.indices) // 3 for m in ms)} triangles")
