"""Blender interop check, run inside Blender 3.4 (Debian's `blender`), headless:

  blender -b --factory-startup --python-exit-code 1 --python blender_compare.py -- \\
      --import FILE.glb|.gltf --objs 'DIR/f_{frame}.obj' --frames 0,10,20 --tolerance 1e-5 \\
      [--cache FILE.pc2|FILE.mdd --forward POS_Z --up NEG_Y --frame-start A --frame-scale S]
      [--render OUT.png --frame N]

Imports FILE with Blender's own glTF importer (scene at --fps, 30 by default, so that time
t is frame t * fps), and for each frame compares the evaluated mesh in world coordinates, taken
back from Blender's +Z up to glTF's +Y up ((x, y, z) -> (x, z, -y)), with isoskin's OBJ frame of
the same number. With --cache, the object's modifiers and shape keys are removed and a Mesh Cache
modifier plays the PC2 or MDD file with the settings of the README (time mode Frame, play mode
Scene, deform Overwrite, interpolation Linear, and the given frame start, frame scale, forward
and up axes): what is compared is then Blender playing the cache. --render writes a Workbench
image of frame N. Exit 1 when a frame differs by more than --tolerance of the rest diagonal.
"""
import math
import sys

try:
    import numpy
except ImportError:  # Blender's glTF importer needs it
    print("SKIPPED: Blender's Python has no numpy (apt-get install python3-numpy)")
    sys.exit(0)

if not hasattr(numpy, "bool"):  # Blender 3.4's glTF importer uses numpy.bool, gone in numpy 1.24
    numpy.bool = bool

import bpy  # noqa: E402


def args():
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--import", dest="source", required=True)
    ap.add_argument("--objs", required=True, help="isoskin's frames, a pattern with {frame}")
    ap.add_argument("--frames", required=True)
    ap.add_argument("--fps", type=int, default=30)
    ap.add_argument("--tolerance", type=float, default=1e-5)
    ap.add_argument("--cache")
    ap.add_argument("--forward", default="POS_Y")
    ap.add_argument("--up", default="POS_Z")
    ap.add_argument("--frame-start", type=float, default=0.0)
    ap.add_argument("--frame-scale", type=float, default=1.0)
    ap.add_argument("--render")
    ap.add_argument("--frame", type=int, default=0)
    return ap.parse_args(sys.argv[sys.argv.index("--") + 1:])


def read_obj(path):
    with open(path) as f:
        return [tuple(map(float, line.split()[1:4])) for line in f if line.startswith("v ")]


def obj_name(pattern, frame):
    return pattern.replace("{frame}", f"{frame:04d}")


def main():
    a = args()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = a.fps
    bpy.ops.import_scene.gltf(filepath=a.source)
    meshes = [o for o in scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        sys.exit(f"{a.source}: expected one mesh object, Blender made {len(meshes)}")
    obj = meshes[0]
    if a.cache:
        for m in list(obj.modifiers):
            obj.modifiers.remove(m)
        if obj.data.shape_keys:
            obj.shape_key_clear()
        m = obj.modifiers.new("isoskin cache", "MESH_CACHE")
        m.cache_format = "MDD" if a.cache.lower().endswith(".mdd") else "PC2"
        m.filepath = a.cache
        m.time_mode, m.play_mode, m.deform_mode = "FRAME", "SCENE", "OVERWRITE"
        m.interpolation, m.frame_start, m.frame_scale = "LINEAR", a.frame_start, a.frame_scale
        m.forward_axis, m.up_axis = a.forward, a.up
    frames = [int(f) for f in a.frames.split(",")]
    rest = read_obj(obj_name(a.objs, frames[0]))
    lo = [min(p[c] for p in rest) for c in range(3)]
    hi = [max(p[c] for p in rest) for c in range(3)]
    diag = math.dist(lo, hi) or 1.0
    worst = 0.0
    for frame in frames:
        scene.frame_set(frame)
        depsgraph = bpy.context.evaluated_depsgraph_get()
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        world = evaluated.matrix_world
        ours = read_obj(obj_name(a.objs, frame))
        if len(mesh.vertices) != len(ours):
            sys.exit(f"frame {frame}: Blender has {len(mesh.vertices)} vertices, isoskin {len(ours)}")
        err = 0.0
        for v, q in zip(mesh.vertices, ours):
            x, y, z = world @ v.co
            err = max(err, math.dist((x, z, -y), q))
        evaluated.to_mesh_clear()
        worst = max(worst, err)
        print(f"frame {frame}: max |Blender - isoskin| = {err:.3g} ({err / diag:.3g} of the diagonal)")
    what = f"Mesh Cache {a.cache}" if a.cache else "glTF import"
    print(f"{a.source}: {what}: {len(frames)} frames of {len(rest)} vertices, "
          f"max {worst:.3g} ({worst / diag:.3g} of the diagonal)")
    if a.render:
        render(scene, obj, a.render, a.frame)
    if worst / diag > a.tolerance:
        sys.exit(1)


def render(scene, obj, path, frame):
    import mathutils
    scene.frame_set(frame)
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "MATERIAL"
    scene.render.resolution_x, scene.render.resolution_y = 960, 960
    scene.render.film_transparent = False
    world = bpy.data.worlds.new("isoskin") if scene.world is None else scene.world
    scene.world = world
    depsgraph = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    pts = [ev.matrix_world @ v.co for v in ev.to_mesh().vertices]
    ev.to_mesh_clear()
    lo = mathutils.Vector([min(p[c] for p in pts) for c in range(3)])
    hi = mathutils.Vector([max(p[c] for p in pts) for c in range(3)])
    centre, size = (lo + hi) / 2, (hi - lo).length
    cam_data = bpy.data.cameras.new("camera")
    cam = bpy.data.objects.new("camera", cam_data)
    scene.collection.objects.link(cam)
    cam.location = centre + mathutils.Vector((size * 1.1, -size * 1.6, size * 0.5))
    cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    print(f"rendered frame {frame} to {path}")


main()
