"""Checks the beam variables of results.e written for beam_results.k (see the deck): at the last
frame the cantilever's shear_force_t is the tip load, its moment_s at each element's middle is
the load times the lever arm, and the truss's axial_force and stress_xx are the load and the load
over its area, each within 1 %; and that elout.csv beside it has the same resultants of the
history beams 1, 5 and 3 (in that order) at each of its 26 times, the last ones equal to
results.e's to 1e-6 (results.e holds single precision).

usage: beam_results.py RESULTS.e
"""
import csv
import os
import sys

import netCDF4

P, A_TRUSS, L = 1000.0, 1e-4, 1.0


def main(path):
    d = netCDF4.Dataset(path)
    names = ["".join(c.decode() for c in row if c).strip() for row in d["name_elem_var"][:]]
    for n in ("axial_force", "shear_force_s", "shear_force_t", "torque", "moment_s", "moment_t"):
        assert n in names, (n, names)

    def var(name, block):
        return d[f"vals_elem_var{names.index(name) + 1}eb{block}"][-1, :]

    def near(value, expected, what):
        assert abs(value - expected) <= 0.01 * abs(expected), (what, value, expected)

    shear = var("shear_force_t", 1)
    moment = var("moment_s", 1)
    for e in range(4):
        x_mid = (e + 0.5) * L / 4
        near(abs(shear[e]), P, f"shear force of beam {e + 1}")
        near(abs(moment[e]), P * (L - x_mid), f"moment of beam {e + 1}")
    near(var("axial_force", 2)[0], P, "axial force of the truss")
    near(var("stress_xx", 2)[0], P / A_TRUSS, "stress of the truss")
    print(f"{path}: beam shear {abs(shear[0]):.6g}, moments {[round(abs(m), 3) for m in moment]}, "
          f"truss axial force {var('axial_force', 2)[0]:.6g}")

    with open(os.path.join(os.path.dirname(path), "elout.csv")) as f:
        rows = list(csv.DictReader(f))
    times = sorted({float(r["time"]) for r in rows})
    assert len(times) == 26 and abs(times[-1] - 0.25) < 1e-12, times
    last = [r for r in rows if float(r["time"]) == times[-1]]
    assert [int(float(r["beam"])) for r in last] == [1, 5, 3], last
    expected = {1: ("shear_force_t", shear[0], "moment_s", moment[0]),
                3: ("shear_force_t", shear[2], "moment_s", moment[2]),
                5: ("axial_force", var("axial_force", 2)[0], None, None)}
    for r in last:
        name, value, mname, mvalue = expected[int(float(r["beam"]))]
        assert abs(float(r[name]) - value) <= 1e-6 * abs(value), (r, name, value)
        if mname:
            assert abs(float(r[mname]) - mvalue) <= 1e-6 * abs(mvalue), (r, mname, mvalue)
    near(abs(float(last[0]["moment_s"])), P * (L - 0.125), "elout moment of beam 1")
    print(f"elout.csv: {len(rows)} rows, beam 1 moment {float(last[0]['moment_s']):.6g}, "
          f"truss axial force {float(last[1]['axial_force']):.6g}")


if __name__ == "__main__":
    main(sys.argv[1])
