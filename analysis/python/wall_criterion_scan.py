"""First failure of the effective stress (8) / (8f) around an unperforated hole.

Usage: wall_criterion_scan.py   (prints one line per case)

Kirsch in-situ field (sigma_H along x, sigma_h along y, compressive) plus the
Lame field of the wellbore pressure p, tension positive, at r/a = 1, 1.05,
1.1, 1.2, 1.5, 2, 3 and every degree of theta in [0, 90]; planes every 0.25
degrees. p rises in steps of 10 kPa until the largest effective stress
reaches T = 2.9 MPa (deterministic strength). Prints the pressure, where
(r/a, theta) and the plane's normal angle from the radial direction (90 =
a radial crack), next to Hubbert-Willis p_b = 3 sigma_h - sigma_H + T.
Cases: (8) as printed ("paper") and the frictional drive ("frictional"),
docs/fracture.md, "Effective stress: the frictional shear drive".
"""
import numpy as np

SIGMA_H_MIN, T, A = 2.425e6, 2.9e6, 0.1


def effective_stress(sn, st, beta, mu, drive):
    shear = np.abs(st) if drive == "paper" else np.maximum(np.abs(st) - mu * np.maximum(-sn, 0.0), 0.0)
    return np.hypot(np.maximum(sn, 0.0), beta * shear)


def field(r, theta, sigma_H, sigma_h, p):
    P, Q = -(sigma_H + sigma_h) / 2, -(sigma_H - sigma_h) / 2  # far field: mean and deviator
    q = (A / r) ** 2
    srr = P * (1 - q) + Q * (1 - 4 * q + 3 * q * q) * np.cos(2 * theta) - p * q
    stt = P * (1 + q) - Q * (1 + 3 * q * q) * np.cos(2 * theta) + p * q
    srt = -Q * (1 + 2 * q - 3 * q * q) * np.sin(2 * theta)
    return srr, stt, srt


def first_failure(drive, beta, mu, r_s):
    r, theta = np.meshgrid(A * np.array([1, 1.05, 1.1, 1.2, 1.5, 2, 3]), np.radians(np.arange(0, 91)), indexing="ij")
    alpha = np.radians(np.arange(0, 180, 0.25))[:, None, None]
    c, s = np.cos(alpha), np.sin(alpha)
    for p in np.arange(0, 20e6, 1e4):
        srr, stt, srt = field(r, theta, r_s * SIGMA_H_MIN, SIGMA_H_MIN, p)
        sn = srr * c * c + stt * s * s + 2 * srt * s * c
        st = (stt - srr) * s * c + srt * (c * c - s * s)
        v = effective_stress(sn, st, beta, mu, drive)
        if v.max() >= T:
            k, i, j = np.unravel_index(np.argmax(v), v.shape)
            return p, r[i, j] / A, np.degrees(theta[i, j]), np.degrees(alpha[k, 0, 0])
    return None


if __name__ == "__main__":
    for drive, beta, mu in [("paper", 1, 0), ("paper", 0, 0), ("paper", 0.35, 0), ("frictional", 1, 0.6),
                            ("frictional", 0.6, 0.6), ("frictional", 0.5, 0.6), ("frictional", 0.35, 0.6)]:
        for r_s in (1.0, 1.5):
            p_b = 3 * SIGMA_H_MIN - r_s * SIGMA_H_MIN + T
            f = first_failure(drive, beta, mu, r_s)
            where = (f"p = {f[0] / 1e6:.2f} MPa at r/a = {f[1]:.2f}, theta = {f[2]:.0f} deg, "
                     f"plane normal {f[3]:.1f} deg from radial") if f else "no failure below 20 MPa"
            print(f"{drive:10s} beta_s = {beta:4.2f} mu_s = {mu:3.1f} r_s = {r_s}: p_b = {p_b / 1e6:.3f} MPa; {where}")
