#!/usr/bin/env python3
"""Writes a small skinned glTF whose one clip uses STEP or CUBICSPLINE samplers.

A strip of 2 x 5 vertices along +y on two joints ("root" at the origin, "tip" at y = 1), weights
blended over y; the clip "bend" rotates and moves "tip" with three keys (0, 0.5 and 1 s) whose
values and tangents differ strongly, so a linear reading of the keys is far off between keys.

  python3 make_sampler_gltf.py --interpolation CUBICSPLINE -o cubic.gltf
"""
import argparse, base64, json, math, struct


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--interpolation', choices=['LINEAR', 'STEP', 'CUBICSPLINE'], required=True)
    ap.add_argument('-o', '--output', required=True)
    a = ap.parse_args()
    cubic = a.interpolation == 'CUBICSPLINE'
    pos, joints, weights = [], [], []
    for i in range(5):
        y = 0.5 * i
        w_tip = min(max((y - 0.5) / 1.0, 0.0), 1.0)
        for x in (-0.2, 0.2):
            pos += [x, y, 0.0]
            joints += [0, 1, 0, 0]
            weights += [1.0 - w_tip, w_tip, 0.0, 0.0]
    idx = []
    for i in range(4):
        a0, b0, a1, b1 = 2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3
        idx += [a0, b0, b1, a0, b1, a1]
    ibm = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] + \
          [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]
    times = [0.0, 0.5, 1.0]
    angles = [0.0, 1.2, 0.4]  # about z, radians
    rot = [[0.0, 0.0, math.sin(t / 2), math.cos(t / 2)] for t in angles]
    tra = [[0.0, 1.0, 0.0], [0.6, 1.3, 0.0], [-0.3, 0.8, 0.2]]
    rot_tan = [[0, 0, 0.9, 0.1], [0, 0, -1.5, 0.3], [0, 0, 0.4, 0.0]]
    tra_tan = [[2.0, 0.0, 1.0], [-3.0, 2.0, 0.0], [0.5, -1.0, 0.5]]

    def out(keys, tans):
        flat = []
        for k, v in enumerate(keys):
            if cubic:  # in-tangent, value, out-tangent (different in and out)
                flat += [0.5 * c for c in tans[k]] + v + tans[k]
            else:
                flat += v
        return flat

    parts = [('f', pos), ('H', idx), ('B', joints), ('f', weights), ('f', ibm), ('f', times),
             ('f', out(rot, rot_tan)), ('f', out(tra, tra_tan))]
    blob, views = b'', []
    for fmt, data in parts:
        while len(blob) % 4:
            blob += b'\0'
        chunk = struct.pack(f'<{len(data)}{fmt}', *data)
        views.append({'buffer': 0, 'byteOffset': len(blob), 'byteLength': len(chunk)})
        blob += chunk
    per_key = 3 if cubic else 1
    doc = {
        'asset': {'version': '2.0', 'copyright': 'CC0: isoskin test data'},
        'scene': 0, 'scenes': [{'nodes': [0, 1]}],
        'nodes': [{'name': 'strip', 'mesh': 0, 'skin': 0},
                  {'name': 'root', 'children': [2]},
                  {'name': 'tip', 'translation': [0, 1, 0]}],
        'meshes': [{'name': 'strip', 'primitives': [{'attributes': {'POSITION': 0, 'JOINTS_0': 2, 'WEIGHTS_0': 3},
                                                      'indices': 1}]}],
        'skins': [{'joints': [1, 2], 'inverseBindMatrices': 4}],
        'animations': [{'name': 'bend',
                        'samplers': [{'input': 5, 'output': 6, 'interpolation': a.interpolation},
                                     {'input': 5, 'output': 7, 'interpolation': a.interpolation}],
                        'channels': [{'sampler': 0, 'target': {'node': 2, 'path': 'rotation'}},
                                     {'sampler': 1, 'target': {'node': 2, 'path': 'translation'}}]}],
        'buffers': [{'byteLength': len(blob),
                     'uri': 'data:application/octet-stream;base64,' + base64.b64encode(blob).decode()}],
        'bufferViews': views,
        'accessors': [
            {'bufferView': 0, 'componentType': 5126, 'count': 10, 'type': 'VEC3',
             'min': [-0.2, 0, 0], 'max': [0.2, 2, 0]},
            {'bufferView': 1, 'componentType': 5123, 'count': len(idx), 'type': 'SCALAR'},
            {'bufferView': 2, 'componentType': 5121, 'count': 10, 'type': 'VEC4'},
            {'bufferView': 3, 'componentType': 5126, 'count': 10, 'type': 'VEC4'},
            {'bufferView': 4, 'componentType': 5126, 'count': 2, 'type': 'MAT4'},
            {'bufferView': 5, 'componentType': 5126, 'count': 3, 'type': 'SCALAR', 'min': [0], 'max': [1]},
            {'bufferView': 6, 'componentType': 5126, 'count': 3 * per_key, 'type': 'VEC4'},
            {'bufferView': 7, 'componentType': 5126, 'count': 3 * per_key, 'type': 'VEC3'}],
    }
    with open(a.output, 'w') as f:
        json.dump(doc, f, indent=1)


if __name__ == '__main__':
    main()
