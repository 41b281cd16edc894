"""Transformed error, eq. (17), and its partial derivatives omega, omega_u, omega_l (Section 3.2)."""

from __future__ import annotations

import math
from typing import NamedTuple

# NamedTuple's generated __new__ costs ~0.4 us; building through tuple.__new__ is 3x cheaper per step
_new = tuple.__new__


class TransformedError(NamedTuple):
    """One axis of eq. (17) and the diagonal entries of omega = d eps/d e, omega_u = d eps/d E_u,
    omega_l = d eps/d E_l; a = e - E_l > 0 and b = E_u - e > 0 are kept for the derivatives of (28)."""

    eps: float
    omega: float
    omega_u: float
    omega_l: float
    a: float
    b: float


def transformed_error(e: float, E_u: float, E_l: float) -> TransformedError:
    """Eq. (17): eps = ln((e - E_l) / (E_u - e)), defined for E_l < e < E_u.

    omega = 1/a + 1/b > 0, omega_u = -1/b < 0, omega_l = -1/a < 0 with a = e - E_l, b = E_u - e.
    FloatingPointError (an ArithmeticError: the simulation's `diverged`) otherwise: the guidance clips e into
    the band first (`clip_into_bounds`), so e outside it means the band itself has collapsed or gone non-finite,
    relaxation signals grown past what a float separates.
    """
    a = e - E_l
    b = E_u - e
    if not (a > 0.0 and b > 0.0):
        raise FloatingPointError(f"eq. (17) needs E_l < e < E_u, got E_l={E_l}, e={e}, E_u={E_u}")
    return _new(TransformedError, (math.log(a / b), 1.0 / a + 1.0 / b, -1.0 / b, -1.0 / a, a, b))


def clip_into_bounds(e: float, E_u: float, E_l: float, fraction: float = 1e-3) -> tuple[float, bool]:
    """Move e inside (E_l, E_u) by `fraction` of the band when it has left it, so (17) stays finite.

    Returns (e_used, clipped). This is not part of the paper: its Theorem 2 assumes the error never
    leaves the relaxed bounds; on a sampled system it can, and a NaN would end the run.
    """
    margin = fraction * (E_u - E_l)
    if e <= E_l + margin:
        return E_l + margin, True
    if e >= E_u - margin:
        return E_u - margin, True
    return e, False
