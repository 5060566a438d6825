#!/usr/bin/python3
"""Checks rw::sweep::fit_law against numpy: the least-squares coefficients of
F = a + b D + c V + d D V, their standard errors sqrt(diag(s^2 (X^T X)^-1))
with s^2 = RSS / (n - 4), the correlation coefficient R (here computed as the
Pearson correlation of measured and fitted values, which equals
sqrt(1 - RSS/TSS) for least squares with an intercept) and the residuals.
numpy's lstsq uses an SVD (LAPACK gelsd), not the QR of the C++ code.
Usage: check_fit.py SWEEP_FIT_TOOL"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

# Relative agreement of two double-precision solutions of a least-squares
# problem with condition number ~1e5 (columns 1, D ~ 0.1, V ~ 300, D V ~ 30):
# both lose at most ~1e-11; 1e-8 leaves margin and still catches any formula slip.
RTOL = 1e-8


def main():
    tool = sys.argv[1]
    rng = np.random.RandomState(20261214)
    depths = [0.1, 0.2, 0.3, 0.4]
    speeds = [250.0, 300.0, 350.0, 400.0]
    rows = []
    for d in depths:
        for v in speeds:
            f = 60.0 + 150.0 * d + 0.08 * v + 0.9 * d * v + rng.normal(0.0, 3.0)
            rows.append((f"speed_kmh={v:g}__depth={d:g}", d, v, f))
    with tempfile.TemporaryDirectory() as tmp:
        points = os.path.join(tmp, "points.csv")
        out = os.path.join(tmp, "fit.json")
        with open(points, "w") as fh:
            fh.write("id,depth_mm,speed_kmh,force_kN\n")
            for r in rows:
                fh.write(f"{r[0]},{r[1]!r},{r[2]!r},{r[3]!r}\n")
        subprocess.run([tool, points, out], check=True)
        with open(out) as fh:
            fit = json.load(fh)["fits"][0]

    D = np.array([r[1] for r in rows])
    V = np.array([r[2] for r in rows])
    F = np.array([r[3] for r in rows])
    X = np.column_stack([np.ones_like(D), D, V, D * V])
    beta, _, rank, _ = np.linalg.lstsq(X, F, rcond=None)
    assert rank == 4
    fitted = X @ beta
    resid = F - fitted
    n, p = X.shape
    s2 = resid @ resid / (n - p)
    se = np.sqrt(np.diag(s2 * np.linalg.inv(X.T @ X)))
    R = np.corrcoef(F, fitted)[0, 1]

    names = ["a_kN", "b_kN_per_mm", "c_kN_per_kmh", "d_kN_per_mm_kmh"]
    got_beta = np.array([fit["coefficients"][k] for k in names])
    got_se = np.array([fit["standard_errors"][k] for k in names])
    got_resid = np.array([q["residual_kN"] for q in fit["points"]])
    failures = []
    if not fit["fitted"]:
        failures.append("not fitted: " + str(fit["reason"]))
    if not np.allclose(got_beta, beta, rtol=RTOL, atol=0):
        failures.append(f"coefficients {got_beta} != numpy {beta}")
    if not np.allclose(got_se, se, rtol=RTOL, atol=0):
        failures.append(f"standard errors {got_se} != numpy {se}")
    if abs(fit["R"] - R) > RTOL * R:
        failures.append(f"R {fit['R']!r} != numpy {R!r}")
    # Residuals are ~3 kN; absolute tolerance relative to the data scale (~300 kN).
    if not np.allclose(got_resid, resid, rtol=0, atol=RTOL * np.abs(F).max()):
        failures.append(f"residuals {got_resid} != numpy {resid}")
    if failures:
        print("\n".join(failures))
        return 1
    print(f"fit matches numpy: beta {beta}, se {se}, R {R:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
