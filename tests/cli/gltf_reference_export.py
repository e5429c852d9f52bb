#!/usr/bin/env python3
"""Independent check of isoskin's glTF export: plays the exported file and compares each frame.

Runs `isoskin-cli deform` twice with the same model, method, clip and frames: once to OBJ frames
(isoskin's positions) and once to a .glb/.gltf (--gltf baked or skinned). Then evaluates the
exported file with the reference of gltf_reference_skin.py (its own parser, samplers, sparse
accessors and skinning, written from the glTF 2.0 spec): at each frame's time, the weights
animation and the joint animation are sampled, the morph targets are added to the base
positions, and the skin (if any) is applied. Exit 0 when the largest difference over all
frames, relative to the rest bounding-box diagonal, is within --tolerance.

  python3 gltf_reference_export.py --cli isoskin-cli --model Fox.glb --clip 2 --frames 0:20:5 \\
      --method implicit --gltf skinned --tolerance 1e-4
"""
import argparse, glob, math, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gltf_reference_skin import (IDENTITY, load_gltf, mat_from_column_major, mat_mul, read_accessor,
                                 read_obj_vertices, sample, world_matrices, local_matrices)


def morph_weights(doc, buffers, clip, t, mesh_index, node_index):
    weights = list(doc['meshes'][mesh_index].get('weights', []))
    anim = doc['animations'][clip]
    for ch in anim['channels']:
        target = ch['target']
        if target.get('path') == 'weights' and target.get('node') == node_index:
            smp = anim['samplers'][ch['sampler']]
            times = [v[0] for v in read_accessor(doc, buffers, smp['input'])]
            out = [v[0] for v in read_accessor(doc, buffers, smp['output'])]
            n = len(out) // len(times)
            keys = [tuple(out[k * n:(k + 1) * n]) for k in range(len(times))]
            weights = list(sample(times, keys, smp.get('interpolation', 'LINEAR'), 'weights', t))
    return weights


def play(doc, buffers, clip, t):
    """Every vertex of every mesh node (primitives in order), posed at time t."""
    world = world_matrices(doc, local_matrices(doc, buffers, clip, t))
    out = []
    for ni, node in enumerate(doc['nodes']):
        if 'mesh' not in node:
            continue
        weights = morph_weights(doc, buffers, clip, t, node['mesh'], ni)
        skin = doc['skins'][node['skin']] if 'skin' in node else None
        if skin is not None:
            ibm = read_accessor(doc, buffers, skin['inverseBindMatrices'])
            joint_mats = [mat_mul(world[j], mat_from_column_major(ibm[k]))
                          for k, j in enumerate(skin['joints'])]
        for prim in doc['meshes'][node['mesh']]['primitives']:
            attr = prim['attributes']
            pos = [list(p) for p in read_accessor(doc, buffers, attr['POSITION'])]
            for w, target in zip(weights, prim.get('targets', [])):
                if w != 0.0:
                    for p, d in zip(pos, read_accessor(doc, buffers, target['POSITION'])):
                        for c in range(3):
                            p[c] += w * d[c]
            if skin is None:
                mats = [world[ni]] * len(pos)
            else:
                sets, s = [], 0
                while f'JOINTS_{s}' in attr:
                    sets.append((read_accessor(doc, buffers, attr[f'JOINTS_{s}'], False),
                                 read_accessor(doc, buffers, attr[f'WEIGHTS_{s}'])))
                    s += 1
                mats = []
                for v in range(len(pos)):
                    m = [0.0] * 12
                    for jd, wd in sets:
                        for j, w in zip(jd[v], wd[v]):
                            if w != 0.0:
                                jm = joint_mats[int(j)]
                                for e in range(12):
                                    m[e] += w * jm[e]
                    mats.append(m)
            for m, (x, y, z) in zip(mats, pos):
                out.append(tuple(m[r * 4] * x + m[r * 4 + 1] * y + m[r * 4 + 2] * z + m[r * 4 + 3]
                                 for r in range(3)))
    return out


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout + r.stderr)
        sys.exit(f'{" ".join(cmd)}: exit {r.returncode}')
    return r.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--cli', required=True)
    ap.add_argument('--model', required=True)
    ap.add_argument('--clip')
    ap.add_argument('--frames')
    ap.add_argument('--fps', default='30')
    ap.add_argument('--method', default='implicit')
    ap.add_argument('--gltf', choices=['baked', 'skinned'], default='baked')
    ap.add_argument('--ext', choices=['glb', 'gltf'], default='glb')
    ap.add_argument('--tolerance', type=float, required=True)
    ap.add_argument('--keep', help='copy the exported file here')
    a = ap.parse_args()
    common = [a.cli, 'deform', a.model, '--method', a.method, '--fps', a.fps]
    if a.clip is not None:
        common += ['--clip', a.clip]
    if a.frames:
        common += ['--frames', a.frames]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, 'export.' + a.ext)
        print(run(common + ['--gltf', a.gltf, '-o', out]).strip())
        run(common + ['-o', os.path.join(tmp, 'f_{frame}.obj')])
        objs = sorted(glob.glob(os.path.join(tmp, 'f_*.obj')))
        ours = {int(os.path.basename(o)[2:-4]): read_obj_vertices(o) for o in objs}
        doc, buffers = load_gltf(out)
        if a.keep:
            with open(out, 'rb') as src, open(a.keep, 'wb') as dst:
                dst.write(src.read())
    rest = [p for m in doc['meshes'] for prim in m['primitives']
            for p in read_accessor(doc, buffers, prim['attributes']['POSITION'])]
    lo = [min(p[c] for p in rest) for c in range(3)]
    hi = [max(p[c] for p in rest) for c in range(3)]
    diag = math.dist(lo, hi) or 1.0
    worst, where = 0.0, None
    for frame, positions in sorted(ours.items()):
        played = play(doc, buffers, 0, frame / float(a.fps))
        if len(played) != len(positions):
            sys.exit(f'frame {frame}: the file plays {len(played)} vertices, isoskin has {len(positions)}')
        for v, (p, q) in enumerate(zip(played, positions)):
            d = math.dist(p, q)
            if d > worst:
                worst, where = d, (frame, v)
    label = f'{os.path.basename(a.model)} {a.method} {a.gltf}'
    print(f'{label}: {len(ours)} frames of {len(rest)} vertices, max |played - isoskin| = '
          f'{worst:.3g} ({worst / diag:.3g} of the diagonal; frame, vertex {where})')
    sys.exit(0 if worst / diag <= a.tolerance else 1)


if __name__ == '__main__':
    main()
