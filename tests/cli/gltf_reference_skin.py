#!/usr/bin/env python3
"""Independent reference check of isoskin's glTF import, clip sampling and linear blend skinning.

Runs `isoskin-cli deform --method lbs` for one frame, then re-does the whole computation from the
glTF 2.0 file with nothing but the Python standard library (its own .gltf/.glb parser, animation
sampler and skinning, written from the glTF specification, not from our C++), and compares the
vertex positions.  Exit 0 when the largest difference, relative to the rest bounding-box diagonal,
is within --tolerance.

  python3 gltf_reference_skin.py --cli build/dev/app/isoskin-cli --model Fox.glb --clip 0 --frame 7
"""
import argparse, base64, bisect, glob, json, math, os, struct, subprocess, sys, tempfile
import urllib.parse

# ---- 4x4 matrices: flat row-major lists of 16 floats, acting on column vectors ----------------
IDENTITY = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]


def mat_mul(a, b):
    return [sum(a[r * 4 + k] * b[k * 4 + c] for k in range(4)) for r in range(4) for c in range(4)]


def mat_from_column_major(m):  # glTF JSON stores matrices column by column
    return [float(m[c * 4 + r]) for r in range(4) for c in range(4)]


def mat_from_trs(t, q, s):  # M = T * R * S, q = (x, y, z, w)
    x, y, z, w = normalize(q)  # files in the wild store keys like (0, 0, .383, .924): not unit
    r = [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
         2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
         2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]
    return [r[0] * s[0], r[1] * s[1], r[2] * s[2], t[0],
            r[3] * s[0], r[4] * s[1], r[5] * s[2], t[1],
            r[6] * s[0], r[7] * s[1], r[8] * s[2], t[2], 0.0, 0.0, 0.0, 1.0]


# ---- glTF container and accessors ------------------------------------------------------------
COMPONENT = {5120: ('b', 1, 127.0), 5121: ('B', 1, 255.0), 5122: ('h', 2, 32767.0),
             5123: ('H', 2, 65535.0), 5125: ('I', 4, None), 5126: ('f', 4, None)}
NCOMP = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3, 'VEC4': 4, 'MAT2': 4, 'MAT3': 9, 'MAT4': 16}


def load_gltf(path):
    """Return (json document, list of buffer bytes)."""
    with open(path, 'rb') as f:
        data = f.read()
    glb_bin = None
    if data[:4] == b'glTF':
        version, length = struct.unpack_from('<II', data, 4)
        if version != 2:
            sys.exit(f'{path}: GLB version {version}, expected 2')
        pos, doc = 12, None
        while pos + 8 <= length:
            clen, ctype = struct.unpack_from('<II', data, pos)
            chunk = data[pos + 8:pos + 8 + clen]
            if ctype == 0x4E4F534A:
                doc = json.loads(chunk.decode('utf-8'))
            elif ctype == 0x004E4942 and glb_bin is None:
                glb_bin = chunk
            pos += 8 + clen
    else:
        doc = json.loads(data.decode('utf-8'))
    buffers = []
    for i, b in enumerate(doc.get('buffers', [])):
        uri = b.get('uri')
        if uri is None:  # the GLB's binary chunk
            buffers.append(glb_bin)
        elif uri.startswith('data:'):
            buffers.append(base64.b64decode(uri.split(',', 1)[1]))
        else:
            with open(os.path.join(os.path.dirname(path), urllib.parse.unquote(uri)), 'rb') as f:
                buffers.append(f.read())
    return doc, buffers


def read_accessor(doc, buffers, index, allow_normalized=True):
    """Accessor data as a list of tuples of floats (normalized integers mapped to [0,1]/[-1,1])."""
    acc = doc['accessors'][index]
    fmt, size, norm = COMPONENT[acc['componentType']]
    n, count = NCOMP[acc['type']], acc['count']
    if acc['type'] in ('MAT2', 'MAT3') and size < 4:
        sys.exit(f'accessor {index}: padded {acc["type"]} of {size}-byte components not supported')
    if 'bufferView' not in acc:  # spec: no buffer view means all zeros (before sparse values)
        return apply_sparse(doc, buffers, acc, [(0.0,) * n] * count, allow_normalized)
    view = doc['bufferViews'][acc['bufferView']]
    data = buffers[view['buffer']]
    start = view.get('byteOffset', 0) + acc.get('byteOffset', 0)
    stride = view.get('byteStride') or n * size
    if stride == n * size:  # tightly packed: one unpack call, much faster than per element
        flat = struct.unpack_from(f'<{count * n}{fmt}', data, start)
    else:
        one = struct.Struct(f'<{n}{fmt}')
        flat = [c for i in range(count) for c in one.unpack_from(data, start + i * stride)]
    if allow_normalized and acc.get('normalized') and norm is not None:
        flat = [max(c / norm, -1.0) for c in flat]
    else:
        flat = [float(c) for c in flat]
    return apply_sparse(doc, buffers, acc, [tuple(flat[i * n:(i + 1) * n]) for i in range(count)],
                        allow_normalized)


def apply_sparse(doc, buffers, acc, elements, allow_normalized):
    """The spec's sparse storage: `count` (index, value) pairs replace elements of the base."""
    sparse = acc.get('sparse')
    if not sparse:
        return elements
    elements = list(elements)
    count, n = sparse['count'], NCOMP[acc['type']]
    ifmt, isize, _ = COMPONENT[sparse['indices']['componentType']]
    iview, vview = (doc['bufferViews'][sparse[k]['bufferView']] for k in ('indices', 'values'))
    idx = struct.unpack_from(f'<{count}{ifmt}', buffers[iview['buffer']],
                             iview.get('byteOffset', 0) + sparse['indices'].get('byteOffset', 0))
    fmt, size, norm = COMPONENT[acc['componentType']]
    flat = struct.unpack_from(f'<{count * n}{fmt}', buffers[vview['buffer']],
                              vview.get('byteOffset', 0) + sparse['values'].get('byteOffset', 0))
    if allow_normalized and acc.get('normalized') and norm is not None:
        flat = [max(c / norm, -1.0) for c in flat]
    for k, i in enumerate(idx):
        elements[i] = tuple(float(c) for c in flat[k * n:(k + 1) * n])
    return elements


# ---- animation sampling ----------------------------------------------------------------------
def normalize(q):
    l = math.sqrt(sum(c * c for c in q)) or 1.0
    return tuple(c / l for c in q)


def slerp(a, b, u):
    a, b = normalize(a), normalize(b)  # the spec's slerp is between unit quaternions
    d = sum(x * y for x, y in zip(a, b))
    if d < 0.0:  # shortest path: q and -q are the same rotation
        b, d = tuple(-c for c in b), -d
    if d > 0.9995:  # nearly parallel: lerp is exact enough and avoids dividing by sin(~0)
        return normalize(tuple(x + (y - x) * u for x, y in zip(a, b)))
    th = math.acos(min(d, 1.0))
    sa, sb = math.sin((1 - u) * th) / math.sin(th), math.sin(u * th) / math.sin(th)
    return normalize(tuple(sa * x + sb * y for x, y in zip(a, b)))


def sample(times, values, interp, path, t):
    cubic = interp == 'CUBICSPLINE'
    key = (lambda k: values[3 * k + 1]) if cubic else (lambda k: values[k])  # in, value, out
    if t <= times[0]:
        return key(0)
    if t >= times[-1]:
        return key(len(times) - 1)
    k = bisect.bisect_right(times, t) - 1
    dt = times[k + 1] - times[k]
    u = (t - times[k]) / dt if dt > 0 else 0.0
    if interp == 'STEP':
        return key(k)
    if cubic:  # Hermite spline, glTF 2.0 spec appendix C; tangents are scaled by the key interval
        p0, m0 = values[3 * k + 1], values[3 * k + 2]
        p1, m1 = values[3 * k + 4], values[3 * k + 3]
        u2, u3 = u * u, u * u * u
        h = (2 * u3 - 3 * u2 + 1, (u3 - 2 * u2 + u) * dt, -2 * u3 + 3 * u2, (u3 - u2) * dt)
        v = tuple(h[0] * a + h[1] * b + h[2] * c + h[3] * d for a, b, c, d in zip(p0, m0, p1, m1))
        return normalize(v) if path == 'rotation' else v
    if path == 'rotation':
        return slerp(key(k), key(k + 1), u)
    return tuple(a + (b - a) * u for a, b in zip(key(k), key(k + 1)))


def local_matrices(doc, buffers, clip, t):
    nodes = doc.get('nodes', [])
    trs = [[n.get('translation', (0, 0, 0)), n.get('rotation', (0, 0, 0, 1)),
            n.get('scale', (1, 1, 1))] for n in nodes]
    animated = set()
    anim = doc['animations'][clip]
    slot = {'translation': 0, 'rotation': 1, 'scale': 2}
    for ch in anim['channels']:
        target = ch['target']
        if target.get('path') not in slot or 'node' not in target:
            continue  # morph-target weights (and extension targets) do not move vertices here
        smp = anim['samplers'][ch['sampler']]
        times = [v[0] for v in read_accessor(doc, buffers, smp['input'])]
        values = read_accessor(doc, buffers, smp['output'])
        trs[target['node']][slot[target['path']]] = sample(
            times, values, smp.get('interpolation', 'LINEAR'), target['path'], t)
        animated.add(target['node'])
    return [mat_from_column_major(n['matrix']) if 'matrix' in n and i not in animated
            else mat_from_trs(*trs[i]) for i, n in enumerate(nodes)]


def world_matrices(doc, local):
    nodes = doc.get('nodes', [])
    parent = {c: i for i, n in enumerate(nodes) for c in n.get('children', [])}
    scenes = doc.get('scenes', [])
    roots = scenes[doc.get('scene', 0)].get('nodes', []) if scenes else []
    # Nodes outside the scene still get a world matrix (a skin may point at them).
    roots = list(roots) + [i for i in range(len(nodes)) if i not in parent and i not in roots]
    world, stack = [None] * len(nodes), [(r, IDENTITY) for r in roots]
    while stack:
        i, above = stack.pop()
        if world[i] is not None:
            continue
        world[i] = mat_mul(above, local[i])
        stack.extend((c, world[i]) for c in nodes[i].get('children', []))
    return world


# ---- skinned vertices ------------------------------------------------------------------------
def skinned_vertices(doc, buffers):
    """Yield (rest position, [(joint node, weight)...], skin index) in our tool's output order."""
    skin_of_mesh = {}
    for n in doc.get('nodes', []):
        if 'mesh' in n and 'skin' in n:
            skin_of_mesh.setdefault(n['mesh'], n['skin'])
    for m, mesh in enumerate(doc.get('meshes', [])):
        if m not in skin_of_mesh:
            continue
        joints_of_skin = doc['skins'][skin_of_mesh[m]]['joints']
        for prim in mesh['primitives']:
            attr = prim['attributes']
            if 'JOINTS_0' not in attr or 'WEIGHTS_0' not in attr:
                continue
            pos = read_accessor(doc, buffers, attr['POSITION'])
            sets, s = [], 0
            while f'JOINTS_{s}' in attr and f'WEIGHTS_{s}' in attr:
                # JOINTS are indices: read them as plain integers whatever the flag says.
                sets.append((read_accessor(doc, buffers, attr[f'JOINTS_{s}'], False),
                             read_accessor(doc, buffers, attr[f'WEIGHTS_{s}'])))
                s += 1
            for v in range(len(pos)):
                infl = {}
                for jd, wd in sets:
                    for j, w in zip(jd[v], wd[v]):
                        if w != 0.0:
                            node = joints_of_skin[int(j)]
                            infl[node] = infl.get(node, 0.0) + w
                total = sum(infl.values())
                yield pos[v], [(j, w / total) for j, w in infl.items()] if total > 0 else [], \
                    skin_of_mesh[m]


def reference(doc, buffers, clip, t):
    world = world_matrices(doc, local_matrices(doc, buffers, clip, t))
    joint_mats = {}  # (skin, joint node) -> world(joint) * inverseBindMatrix
    for si, skin in enumerate(doc.get('skins', [])):
        ibm = (read_accessor(doc, buffers, skin['inverseBindMatrices'])
               if 'inverseBindMatrices' in skin else [IDENTITY] * len(skin['joints']))
        for k, j in enumerate(skin['joints']):
            inv = IDENTITY if ibm[k] is IDENTITY else mat_from_column_major(ibm[k])
            joint_mats.setdefault((si, j), mat_mul(world[j], inv))
    rest, out = [], []
    for p, infl, si in skinned_vertices(doc, buffers):
        rest.append(p)
        if not infl:  # no weight at all: leave the vertex where it is
            out.append(p)
            continue
        # Blend the matrices first (linear, so identical to blending transformed points).
        m = [0.0] * 12
        for j, w in infl:
            jm = joint_mats[(si, j)]
            for e in range(12):
                m[e] += w * jm[e]
        x, y, z = p
        out.append(tuple(m[r * 4] * x + m[r * 4 + 1] * y + m[r * 4 + 2] * z + m[r * 4 + 3]
                         for r in range(3)))
    return rest, out


def read_obj_vertices(path):
    with open(path) as f:
        return [tuple(map(float, line.split()[1:4])) for line in f if line.startswith('v ')]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--cli', required=True)
    ap.add_argument('--model', required=True)
    ap.add_argument('--clip', type=int, required=True)
    ap.add_argument('--frame', type=int, required=True)
    ap.add_argument('--fps', type=float, default=30.0)
    ap.add_argument('--tolerance', type=float, default=1e-4)
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        run = subprocess.run([args.cli, 'deform', args.model, '--clip', str(args.clip),
                              '--frames', f'{args.frame}:{args.frame}', '--fps', str(args.fps),
                              '--method', 'lbs', '-o', os.path.join(tmp, 'out_{frame}.obj')],
                             capture_output=True, text=True)
        if run.returncode != 0:
            sys.stderr.write(run.stderr)
            how = (f'was killed by signal {-run.returncode}' if run.returncode < 0
                   else f'exited with code {run.returncode}')
            print(f'{args.model}: isoskin-cli deform {how}', file=sys.stderr)
            sys.exit(1)
        objs = sorted(glob.glob(os.path.join(tmp, 'out_*.obj')))
        if len(objs) != 1:
            sys.exit(f'expected one OBJ from the CLI, found {len(objs)}')
        ours = read_obj_vertices(objs[0])

    doc, buffers = load_gltf(args.model)
    if not 0 <= args.clip < len(doc.get('animations', [])):
        sys.exit(f'{args.model} has no animation {args.clip}')
    rest, ref = reference(doc, buffers, args.clip, args.frame / args.fps)
    label = f'{os.path.basename(args.model)} clip {args.clip} frame {args.frame}'
    if len(ours) != len(ref):
        print(f'{label}: vertex count mismatch: ours {len(ours)}, reference {len(ref)}')
        sys.exit(1)
    lo = [min(p[a] for p in rest) for a in range(3)]
    hi = [max(p[a] for p in rest) for a in range(3)]
    diag = math.dist(lo, hi) or 1.0
    err = [math.dist(a, b) for a, b in zip(ours, ref)]
    worst = max(err, default=0.0)
    print(f'{label}: {len(ref)} vertices, max |ours - reference| = {worst:.3g} '
          f'({worst / diag:.3g} of the diagonal)')
    if worst / diag > args.tolerance:
        for i in sorted(range(len(err)), key=err.__getitem__, reverse=True)[:5]:
            print(f'  vertex {i}: ours {ours[i]}, reference {tuple(round(c, 6) for c in ref[i])}, '
                  f'|d| = {err[i]:.3g}')
        sys.exit(1)


if __name__ == '__main__':
    main()
