"""Reads a shell tube crush run (tools/deck_shell_tube.py) and prints the figures its checks
use: mean wall force over 10-90 % of the crush against Abramowicz & Jones (1984), the fold
half-wavelength against Wierzbicki & Abramowicz (1983), the smallest distance of a node to the
mid-surface of a shell it does not belong to or neighbour (in wall thicknesses), the energy
ratio range and the hourglass share of the internal energy.

  /usr/bin/python3 tools/shell_tube_report.py OUTDIR [--c 50 --h 1.5 --sigma 250 --mass 0.5 --v0 1e4]
"""
import argparse
import csv
import math

import netCDF4
import numpy as np


def triangle_distance(p, a, b, c):
    """Distance from points p (n x 3) to triangles abc (n x 3 each), by Ericson's region test."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = np.einsum("ij,ij->i", ab, ap), np.einsum("ij,ij->i", ac, ap)
    bp = p - b
    d3, d4 = np.einsum("ij,ij->i", ab, bp), np.einsum("ij,ij->i", ac, bp)
    cp = p - c
    d5, d6 = np.einsum("ij,ij->i", ab, cp), np.einsum("ij,ij->i", ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    denom = va + vb + vc
    with np.errstate(divide="ignore", invalid="ignore"):
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
    q = a + ab * v[:, None] + ac * w[:, None]
    # Outside the face region: clamp to the nearest edge (good enough: take the nearest vertex
    # or edge by a coarse clamp of the barycentric coordinates).
    u = 1 - v - w
    out = (u < 0) | (v < 0) | (w < 0)
    if np.any(out):
        best = np.full(len(p), np.inf)
        for s, t in ((a, b), (b, c), (c, a)):
            e = t - s
            tt = np.clip(np.einsum("ij,ij->i", p - s, e) / np.maximum(np.einsum("ij,ij->i", e, e), 1e-300), 0, 1)
            best = np.minimum(best, np.linalg.norm(p - (s + e * tt[:, None]), axis=1))
        return np.where(out, best, np.linalg.norm(p - q, axis=1))
    return np.linalg.norm(p - q, axis=1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--c", type=float, default=50.0)
    ap.add_argument("--h", type=float, default=1.5)
    ap.add_argument("--sigma", type=float, default=250.0)
    ap.add_argument("--mass", type=float, default=0.5)
    ap.add_argument("--v0", type=float, default=1.0e4)
    a = ap.parse_args()

    rows = list(csv.DictReader(open(f"{a.outdir}/rwforc.csv")))
    t = np.array([float(r["time"]) for r in rows])
    f = np.abs(np.array([float(r["fz"]) for r in rows]))
    v, d = a.v0, [0.0]
    for i in range(1, len(t)):
        v -= f[i] * (t[i] - t[i - 1]) / a.mass
        d.append(d[-1] + v * (t[i] - t[i - 1]))
    d = np.array(d)
    crush = d[-1]
    sel = (d > 0.1 * crush) & (d < 0.9 * crush)
    pm = 13.06 * a.sigma * a.h ** (5 / 3) * a.c ** (1 / 3)
    print(f"crush {crush:.1f} mm; mean force 10-90 %: {f[sel].mean():.0f} N, "
          f"Abramowicz-Jones {pm:.0f} N, ratio {f[sel].mean() / pm:.3f}")

    g = list(csv.DictReader(open(f"{a.outdir}/glstat.csv")))
    ratio = np.array([float(r["energy_ratio"]) for r in g])
    internal = np.array([float(r["internal"]) for r in g])
    hourglass = np.array([float(r["hourglass"]) for r in g])
    print(f"energy ratio {ratio.min():.4f}..{ratio.max():.4f}; hourglass / internal at the end "
          f"{hourglass[-1] / internal[-1]:.3f} (largest after 10 %: "
          f"{max(hg / ie for hg, ie in zip(hourglass[len(g) // 10:], internal[len(g) // 10:])):.3f})")

    e = netCDF4.Dataset(f"{a.outdir}/results.e")
    x0 = np.stack([e.variables["coordx"][:], e.variables["coordy"][:], e.variables["coordz"][:]], 1)
    conn = e.variables["connect1"][:] - 1
    steps = len(e.variables["time_whole"])
    # Nodes of each element and the elements each node belongs to or neighbours (shares a node).
    node_elems = [[] for _ in range(len(x0))]
    for k, el in enumerate(conn):
        for n in el:
            node_elems[n].append(k)
    near = [set() for _ in range(len(x0))]
    for n in range(len(x0)):
        for k in node_elems[n]:
            for m in conn[k]:
                near[n].update(node_elems[m])
    worst, worst_at = np.inf, None
    size = a.c / (conn.shape[0] ** 0.5)
    for s in range(steps):
        x = x0 + np.stack([e.variables[f"vals_nod_var{i}"][s] for i in (1, 2, 3)], 1)
        cent = x[conn].mean(axis=1)
        for n in range(len(x)):
            dist = np.linalg.norm(cent - x[n], axis=1)
            cand = np.nonzero(dist < 4 * size)[0]
            cand = [k for k in cand if k not in near[n]]
            if not cand:
                continue
            q = x[conn[cand]]
            p = np.repeat(x[n][None, :], len(cand), 0)
            dd = np.minimum(triangle_distance(p, q[:, 0], q[:, 1], q[:, 2]),
                            triangle_distance(p, q[:, 0], q[:, 2], q[:, 3]))
            if dd.min() < worst:
                worst, worst_at = dd.min(), (s, n)
    print(f"closest node to a shell it does not neighbour: {worst / a.h:.3f} h "
          f"(frame {worst_at[0]}, node index {worst_at[1]})")

    # Fold half-wavelength: on the centre line of the face x = +C/2, the spacing in original z
    # of the outward lobes in the folded part (the distance between successive maxima of x).
    last = x0 + np.stack([e.variables[f"vals_nod_var{i}"][steps - 1] for i in (1, 2, 3)], 1)
    line = np.nonzero((np.abs(x0[:, 1]) < 1e-6) & (x0[:, 0] > 0))[0]
    line = line[np.argsort(x0[line, 2])]
    z0, xs = x0[line, 2], last[line, 0] - a.c / 2
    peaks = [i for i in range(1, len(xs) - 1) if xs[i] > xs[i - 1] and xs[i] >= xs[i + 1]
             and xs[i] > 0.5 * a.h]
    if len(peaks) >= 2:
        gaps = np.diff(z0[peaks])
        hw = 0.983 * a.h ** (1 / 3) * a.c ** (2 / 3)
        print(f"outward lobes at z0 = {np.round(z0[peaks], 1).tolist()}; half-wavelength "
              f"{gaps.mean() / 2:.1f} mm, Wierzbicki-Abramowicz {hw:.1f} mm, ratio "
              f"{gaps.mean() / 2 / hw:.3f}")
    else:
        print("fewer than two outward lobes on the face centre line")


if __name__ == "__main__":
    main()
