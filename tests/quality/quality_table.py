#!/usr/bin/env python3
"""The real-characters quality table (issue: implicit skinning that beats LBS, DQS and Delta Mush).

For each clip, `isoskin-cli compare --json` with default parameters (or --params) gives, per method (LBS, DQS,
Delta Mush, implicit): mean new self-intersecting triangle pairs per frame, volume error, mean and
max edge distortion. The volume error is read two ways, V the volume of the closed components: the
mean over frames of |V/V0 - 1|, and (in brackets) |mean over frames of V/V0 - 1|. The targets for
implicit:
  si     mean self-intersections strictly the fewest of the four (or 0);
  vol    volume error at most DQS's + 0.5 points, in both readings;
  emax   max edge distortion at most 1.25 x the larger of LBS's and DQS's;
  emean  mean edge distortion at most DQS's + 0.01.

usage: quality_table.py CLI MODELS_DIR [--case NAME] [--jobs N] [--params P.json] [--stateless-too]
  Without --case: prints the whole table (a row per clip, the misses at the end of each row).
  With --case NAME: checks that clip only and exits 1 when implicit misses a target (CTest).
  --stateless-too: implicit is also measured with stateless.json (beside this script: the
  stateless correction), and more self-intersections than that is a miss too ("si>stateless"):
  what correction.mode = tracking, the default, must not have.
Clips whose model is absent are skipped with a message.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

# name, model file, clip, frames (subsampled where the clip is long)
CASES = [
    ("male_RunningJump", "quaternius_smooth_male/Smooth_Male_Casual.fbx", "6", None),
    ("male_Sitting", "quaternius_smooth_male/Smooth_Male_Casual.fbx", "7", "0:250:10"),
    ("male_Punch", "quaternius_smooth_male/Smooth_Male_Casual.fbx", "4", None),
    ("male_Death", "quaternius_smooth_male/Smooth_Male_Casual.fbx", "1", None),
    ("horse_lay_to_idle", "mesh2motion_horse/horse-animations.glb", "5", None),
    ("horse_Sleep", "mesh2motion_horse/horse-animations.glb", "9", None),
    ("cesium_man_walk", "cesium_man/cesium_man.gltf", "0", None),
    ("fox_Run", "fox/Fox.glb", "2", None),
    ("mannequiny_run", "mannequiny/mannequiny.glb", "5", None),
    ("mannequiny_air_land", "mannequiny/mannequiny.glb", "1", None),
    ("robot_Punch", "quaternius_robot/robot.glb", "5", None),
    ("robot_Sitting", "quaternius_robot/robot.glb", "7", None),
]
METHODS = ["lbs", "dqs", "deltamush", "implicit"]


def measure(cli, models, case, params, methods=METHODS):
    name, model, clip, frames = case
    path = os.path.join(models, model)
    if not os.path.exists(path):
        return None, f"SKIPPED: {path} absent"
    cmd = [cli, "compare", path, "--clip", clip, "--json", "--methods", ",".join(methods)]
    if frames:
        cmd += ["--frames", frames]
    if params:
        cmd += ["--params", params]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        return None, f"compare failed ({run.returncode}): {run.stderr.strip()[-400:]}"
    return {m["method"]: m for m in json.loads(run.stdout)["methods"]}, ""


def misses(m):
    si = {k: v["mean_self_intersections"] for k, v in m.items() if k in METHODS}
    out = []
    if si["implicit"] > 0 and si["implicit"] >= min(si[k] for k in METHODS if k != "implicit"):
        out.append("si")
    if any(vi is not None and vd is not None and vi > vd + 0.005
           for vi, vd in zip(volume_errors(m["implicit"]), volume_errors(m["dqs"]))):
        out.append("vol")
    if m["implicit"]["max_edge_distortion"] > 1.25 * max(m["lbs"]["max_edge_distortion"],
                                                         m["dqs"]["max_edge_distortion"]):
        out.append("emax")
    if m["implicit"]["mean_edge_distortion"] > m["dqs"]["mean_edge_distortion"] + 0.01:
        out.append("emean")
    if "stateless" in m and si["implicit"] > m["stateless"]["mean_self_intersections"]:
        out.append("si>stateless")
    return out


def volume_errors(x):
    """The mean of |V/V0 - 1| and |mean V/V0 - 1| (None without a closed component)."""
    r = x["mean_volume_ratio"]
    return x["mean_volume_error"], None if r is None else abs(r - 1)


def cell(x):
    v, r = volume_errors(x)
    vol = "n/a" if v is None else f"{100 * v:.2f}% ({100 * r:.2f}%)"
    return (f"{x['mean_self_intersections']:.1f} / {vol} / {x['mean_edge_distortion']:.3f} / "
            f"{x['max_edge_distortion']:.2f}")


def row(name, m):
    return f"| {name} | " + " | ".join(cell(m[k]) for k in METHODS) + \
        f" | {', '.join(misses(m)) or 'meets'} |"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("cli")
    ap.add_argument("models")
    ap.add_argument("--case")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--params")
    ap.add_argument("--stateless-too", action="store_true")
    a = ap.parse_args()
    header = ("cells: mean new self-intersecting pairs per frame / volume error "
              "(|mean V/V0 - 1|) / "
              "mean edge distortion / max edge distortion\n\n"
              "| clip | LBS | DQS | Delta Mush | implicit | misses |\n"
              "|---|---|---|---|---|---|")
    if a.case:
        case = next((c for c in CASES if c[0] == a.case), None)
        if case is None:
            print(f"unknown case {a.case}")
            return 2
        m, why = measure(a.cli, a.models, case, a.params)
        if m is not None and a.stateless_too:
            stateless = os.path.join(os.path.dirname(os.path.abspath(__file__)), "stateless.json")
            s, why = measure(a.cli, a.models, case, stateless, ["implicit"])
            if s is not None:
                m["stateless"] = s["implicit"]
                print(f"stateless: {cell(m['stateless'])}")
            else:
                m = None
        if m is None:
            print(why)
            return 0 if why.startswith("SKIPPED") else 1
        print(header.splitlines()[2])
        print(row(case[0], m))
        return 1 if misses(m) else 0
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda c: (c, measure(a.cli, a.models, c, a.params)), CASES))
    print(header)
    met = 0
    for case, (m, why) in results:
        if m is None:
            print(f"| {case[0]} | {why} |")
            continue
        print(row(case[0], m))
        met += not misses(m)
    print(f"\nimplicit meets every target on {met} of {len(results)} clips")
    return 0


if __name__ == "__main__":
    sys.exit(main())
