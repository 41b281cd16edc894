"""The fixed-wing point-mass model of the paper, Section 2.1, eqs. (1)-(3).

Frame: inertial x, y horizontal, z up; heading psi from +x toward +y; flight-path angle theta positive
climbing; bank phi positive toward increasing psi. Vectors are plain 3-tuples of floats: the guidance runs
once per step on 3-vectors, where Python floats are several times faster than numpy arrays.
"""

from __future__ import annotations

import math
from typing import NamedTuple

Vec3 = tuple[float, float, float]
Mat3 = tuple[Vec3, Vec3, Vec3]

G_MPS2 = 9.81


def rotation_R(theta: float, psi: float) -> Mat3:
    """Eq. (3): the matrix R(theta, psi) that maps u = [T, L cos phi, L sin phi] to inertial force.

    Its columns are the unit vectors along the flight path, the lift direction at zero bank and the
    horizontal right-hand normal, so R is orthogonal and R^-1 = R^T (used by (33) and (47)).
    """
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    return (
        (ct * cp, -st * cp, -sp),
        (ct * sp, -st * sp, cp),
        (st, ct, 0.0),
    )


def dot(a: Vec3, b: Vec3) -> float:
    """a . b for 3-tuples."""
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def mat_vec(R: Mat3, u: Vec3) -> Vec3:
    """R u for a 3x3 tuple matrix."""
    r0, r1, r2 = R
    return (
        r0[0] * u[0] + r0[1] * u[1] + r0[2] * u[2],
        r1[0] * u[0] + r1[1] * u[1] + r1[2] * u[2],
        r2[0] * u[0] + r2[1] * u[1] + r2[2] * u[2],
    )


def mat_T_vec(R: Mat3, v: Vec3) -> Vec3:
    """R^T v (= R^-1 v, R being orthogonal)."""
    r0, r1, r2 = R
    return (
        r0[0] * v[0] + r1[0] * v[1] + r2[0] * v[2],
        r0[1] * v[0] + r1[1] * v[1] + r2[1] * v[2],
        r0[2] * v[0] + r1[2] * v[1] + r2[2] * v[2],
    )


def alpha_vec(drag_N: float, theta: float, psi: float, mass_kg: float, g: float = G_MPS2) -> Vec3:
    """Eq. (3): alpha = (1/m) [-D cos(theta) cos(psi), -D cos(theta) sin(psi), -D sin(theta) - m g]."""
    ct, st = math.cos(theta), math.sin(theta)
    k = drag_N / mass_kg
    return (-k * ct * math.cos(psi), -k * ct * math.sin(psi), -k * st - g)


def rotation_and_alpha(theta: float, psi: float, drag_N: float, mass_kg: float, g: float = G_MPS2
                       ) -> tuple[Mat3, Vec3]:
    """(rotation_R(theta, psi), alpha_vec(drag_N, theta, psi, mass_kg, g)) with their sines and cosines computed
    once: the same numbers as the two calls (the guidance and the plant need both every step)."""
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    k = drag_N / mass_kg
    R = ((ct * cp, -st * cp, -sp), (ct * sp, -st * sp, cp), (st, ct, 0.0))
    return R, (-k * ct * cp, -k * ct * sp, -k * st - g)


class StateDisturbance(NamedTuple):
    """The six disturbance channels of eqs. (1)-(2) at one instant, and the time derivatives of d_x, d_y,
    d_z that the lumped disturbance (3) needs."""

    dx: float = 0.0
    dy: float = 0.0
    dz: float = 0.0
    dV: float = 0.0
    dtheta: float = 0.0
    dpsi: float = 0.0
    dx_dot: float = 0.0
    dy_dot: float = 0.0
    dz_dot: float = 0.0


def point_mass_rates(
    V: float, theta: float, psi: float, u: Vec3, drag_N: float, mass_kg: float,
    w: StateDisturbance, g: float = G_MPS2,
) -> tuple[Vec3, Vec3]:
    """Eqs. (1)-(2): returns (p_dot, [V_dot, theta_dot, psi_dot]).

    With u = [T, L cos phi, L sin phi]: L cos phi = u[1] and L sin phi = u[2], so (2) is affine in u.
    """
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    p_dot = (V * ct * cp + w.dx, V * ct * sp + w.dy, V * st + w.dz)
    V_dot = (u[0] - drag_N) / mass_kg - g * st + w.dV
    theta_dot = u[1] / (mass_kg * V) - g * ct / V + w.dtheta
    psi_dot = u[2] / (mass_kg * V * ct) + w.dpsi
    return p_dot, (V_dot, theta_dot, psi_dot)


def lumped_disturbance(V: float, theta: float, psi: float, w: StateDisturbance) -> Vec3:
    """Eq. (3): the lumped disturbance d acting on v_dot = R u / m + alpha + d."""
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    return (
        w.dx_dot + w.dV * ct * cp - V * w.dtheta * st * cp - V * w.dpsi * ct * sp,
        w.dy_dot + w.dV * ct * sp - V * w.dtheta * st * sp + V * w.dpsi * ct * cp,
        w.dz_dot + w.dV * st + V * w.dtheta * ct,
    )


def compact_accel(R: Mat3, u: Vec3, alpha: Vec3, d: Vec3, mass_kg: float) -> Vec3:
    """Eq. (3): v_dot = R u / m + alpha + d."""
    f = mat_vec(R, u)
    return (f[0] / mass_kg + alpha[0] + d[0], f[1] / mass_kg + alpha[1] + d[1], f[2] / mass_kg + alpha[2] + d[2])
