"""MANO's forward pass in numpy, written from MANO's formulas (Romero et al. 2017;
MANO's webuser/lbs.py and smplx/lbs.py compute the same), independently of hoikit's
C++ (hand/mesh_skinning.h), for the test that compares the two on .hkm files.

  usage: lbs_reference.py MODEL.hkm CASES.json OUT.json

CASES.json: {"cases": [{"global_rotation": [3], "hand_pose": [45 or n],
  "pca_components": n (0 = axis-angles), "flat_hand_mean": bool, "betas": [S],
  "translation": [3]}, ...]}
OUT.json: {"cases": [{"vertices": [[x, y, z], ...V], "joints": [...16],
  "keypoints": [...21]}]}, metres, shortest round-trip decimals.
Exits 10 when numpy is missing (the test then skips).
"""

import json
import os
import sys

try:
    import numpy as np
except ImportError:
    sys.stderr.write("numpy is missing\n")
    sys.exit(10)

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hkm  # noqa: E402

# hoikit keypoint k (MediaPipe order) = MANO-21 index (16 joints, then the 5 tips).
MANO21_OF_KEYPOINT = [0, 13, 14, 15, 16, 1, 2, 3, 17, 4, 5, 6, 18, 10, 11, 12, 19, 7, 8,
                      9, 20]


def rodrigues(r):
    """R = I + sin(t) K + (1 - cos(t)) K^2 for the unit axis k = r / t, t = |r|."""
    theta = np.linalg.norm(r)
    if theta == 0.0:
        return np.eye(3)
    kx, ky, kz = r / theta
    k = np.array([[0.0, -kz, ky], [kz, 0.0, -kx], [-ky, kx, 0.0]])
    return np.eye(3) + np.sin(theta) * k + (1.0 - np.cos(theta)) * (k @ k)


def homogeneous(rotation, translation):
    m = np.eye(4)
    m[:3, :3] = rotation
    m[:3, 3] = translation
    return m


def forward(model, case):
    n = case["pca_components"]
    hand = np.asarray(case["hand_pose"], dtype=np.float64)
    if n > 0:
        hand = hand @ model["hands_components"][:n]
    if not case["flat_hand_mean"]:
        hand = hand + model["hands_mean"]
    full_pose = np.concatenate([case["global_rotation"], hand]).reshape(16, 3)
    betas = np.asarray(case["betas"], dtype=np.float64)
    parents = model["parents"]

    v_shaped = model["v_template"] + np.einsum("vks,s->vk", model["shapedirs"], betas)
    joints = model["J_regressor"] @ v_shaped
    rotations = [rodrigues(full_pose[j]) for j in range(16)]
    pose_feature = np.concatenate([(rotations[j] - np.eye(3)).ravel()
                                   for j in range(1, 16)])
    v_posed = v_shaped + np.einsum("vkp,p->vk", model["posedirs"], pose_feature)

    chain = [homogeneous(rotations[0], joints[0])]
    for j in range(1, 16):
        p = parents[j]
        chain.append(chain[p] @ homogeneous(rotations[j], joints[j] - joints[p]))
    skinning = []
    for j in range(16):
        g = chain[j].copy()
        g[:3, 3] -= g[:3, :3] @ joints[j]  # G'_j = G_j - [0 | G_j J_j]
        skinning.append(g)
    blended = np.einsum("vj,jab->vab", model["weights"], np.stack(skinning))
    homogeneous_rest = np.concatenate([v_posed, np.ones((len(v_posed), 1))], axis=1)
    vertices = np.einsum("vab,vb->va", blended, homogeneous_rest)[:, :3]
    translation = np.asarray(case["translation"], dtype=np.float64)
    vertices = vertices + translation
    posed_joints = np.stack([g[:3, 3] for g in chain]) + translation
    mano21 = np.concatenate([posed_joints, vertices[model["tip_vertices"]]])
    return vertices, posed_joints, mano21[MANO21_OF_KEYPOINT]


def main():
    model_path, cases_path, out_path = sys.argv[1:4]
    model = hkm.read_hkm(model_path)
    with open(cases_path) as f:
        cases = json.load(f)["cases"]
    out = []
    for case in cases:
        vertices, joints, keypoints = forward(model, case)
        out.append({"vertices": vertices.tolist(), "joints": joints.tolist(),
                    "keypoints": keypoints.tolist()})
    with open(out_path, "w") as f:
        json.dump({"cases": out}, f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
