#!/usr/bin/python3
"""Which smooth-wall sites of the CA can carry every load that may reach them.

A grain beside a smooth wall has lost the support in direction j; the loads
that reach any grain lie in the cone K spanned by the three friction fans
n_m +- mu t_m (docs/ca.md). The site can split all of them within the
friction limits iff every extreme ray n_m + mu t_m of K lies in the cone of
its remaining fans and its wall contact (horizontal normal n_w, the grain
pushing the wall down with friction up to mu_w). Prints, for one and two
missing supports, the wall orientations (angle between n_w and the missing
support's horizontal direction) for which that holds, with the wall friction
in the vertical plane only (the model) and also along the wall. numpy only
(Debian's python3-numpy comes with python3-matplotlib).
usage: tools/smooth_wall_cones.py
"""
import itertools

import numpy as np

ALPHA = np.arccos(np.sqrt(2.0 / 3.0))
AZ = [np.pi / 6, 5 * np.pi / 6, 3 * np.pi / 2]


def normal_tangent(az):
    h = np.array([np.cos(az), np.sin(az), 0.0])
    return (np.sin(ALPHA) * h - np.cos(ALPHA) * np.array([0, 0, 1.0]),
            np.cos(ALPHA) * h + np.sin(ALPHA) * np.array([0, 0, 1.0]))


def in_cone(x, gens, tol=1e-12):
    """x a non-negative combination of at most three generators (Caratheodory)."""
    for k in (1, 2, 3):
        for sub in itertools.combinations(gens, k):
            G = np.array(sub).T
            a, *_ = np.linalg.lstsq(G, x, rcond=None)
            if np.all(a >= -tol) and np.linalg.norm(G @ a - x) <= tol * np.linalg.norm(x):
                return True
    return False


def safe(missing, theta, mu, mu_w, along=False):
    j = missing[0]
    hj = np.array([np.cos(AZ[j]), np.sin(AZ[j])])
    c, s = np.cos(theta), np.sin(theta)
    nw = np.array([c * hj[0] - s * hj[1], s * hj[0] + c * hj[1], 0.0])
    gens = []
    for m in range(3):
        if m not in missing:
            n, t = normal_tangent(AZ[m])
            gens += [n + mu * t, n - mu * t]
    gens += [nw, nw - mu_w * np.array([0, 0, 1.0])]
    if along:  # wall friction along the wall too (a Coulomb cone, not only the vertical plane)
        sw = np.cross(np.array([0, 0, 1.0]), nw)
        gens += [nw + mu_w * sw, nw - mu_w * sw]
    return all(in_cone(n + mu * t, gens) for n, t in map(normal_tangent, AZ))


for phi, phi_w in [(25, 15), (30, 0.5), (30, 20.8), (36, 25), (40, 30)]:
    mu, mu_w = np.tan(np.radians(phi)), np.tan(np.radians(phi_w))
    angles = np.radians(np.arange(-89, 90, 1))
    for along in (False, True):
        one = [np.degrees(th) for th in angles if safe((0,), th, mu, mu_w, along)]
        two = sum(safe((0, m), th, mu, mu_w, along) for m in (1, 2) for th in angles)
        span = f"{min(one):.0f}..{max(one):.0f} deg" if one else "none"
        print(f"phi {phi:4.1f} phi_w {phi_w:4.1f} {'vertical + along-wall' if along else 'vertical only'} wall friction: "
              f"one support missing: safe for {span}; two missing: safe at {two} of {2 * len(angles)} orientations")
