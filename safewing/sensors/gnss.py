"""A GNSS receiver model: position and velocity fixes at a fixed rate, with white noise, a slowly varying
(first-order Gauss-Markov) position error, latency and outage windows. Seeded from a numpy Generator, so the
same seed gives the same fixes.

Error model per receiver epoch t_e (period T = 1 / rate_hz), per ENU axis (h = east/north, v = up):

    pos_fix = pos_true(t_e) + m(t_e) + n_p,   n_p ~ N(0, sigma_white^2)
    vel_fix = vel_true(t_e) + n_v,            n_v ~ N(0, sigma_vel^2)
    m(t_e + T) = exp(-T/tau) m(t_e) + sigma_gm sqrt(1 - exp(-2T/tau)) w,   w ~ N(0, 1), m(0) ~ N(0, sigma_gm^2)

(the exact discretisation of a first-order Gauss-Markov process of stationary std sigma_gm and correlation
time tau: Brown & Hwang, "Introduction to Random Signals and Applied Kalman Filtering", 4th ed., ch. 2; the
GNSS use: Groves, "Principles of GNSS, Inertial, and Multisensor Integrated Navigation Systems", 2nd ed.,
ch. 9). The fix for epoch t_e reaches the user at the first call with t >= t_e + latency_s; epochs inside an
outage window [t0, t1) give no fix (their random draws are still made, so an outage changes no other fix).
The grades' numbers and their sources: :data:`GNSS_GRADES` and docs/navigation.md.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field, replace

import numpy as np

from safewing.sensors.bodyframe import Vec3
from safewing.sensors.types import GnssFix

_EPS_S = 1e-9  # time comparisons: epochs are k * period, steps are the caller's floats


@dataclass(frozen=True)
class GnssParams:
    """One receiver's numbers (SI; 1-sigma per axis). rate_hz None = a fix at every call (ideal)."""

    rate_hz: float | None
    latency_s: float = 0.0
    pos_white_h_m: float = 0.0
    pos_white_v_m: float = 0.0
    pos_gm_h_m: float = 0.0
    pos_gm_v_m: float = 0.0
    pos_gm_tau_s: float = 60.0
    vel_h_mps: float = 0.0
    vel_v_mps: float = 0.0
    outages_s: tuple[tuple[float, float], ...] = field(default_factory=tuple)

    @property
    def sigma_pos_h_m(self) -> float:
        """Total horizontal 1-sigma per axis (white and Gauss-Markov), what the receiver reports."""
        return math.hypot(self.pos_white_h_m, self.pos_gm_h_m)

    @property
    def sigma_pos_v_m(self) -> float:
        return math.hypot(self.pos_white_v_m, self.pos_gm_v_m)

    def validate(self, guidance_rate_hz: float | None = None, duration_s: float | None = None,
                 key: str = "sensors.gnss") -> None:
        """Raise ValueError with one line naming the key, the value and what is allowed."""
        for name in ("latency_s", "pos_white_h_m", "pos_white_v_m", "pos_gm_h_m", "pos_gm_v_m", "vel_h_mps",
                     "vel_v_mps"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{key}.{name}: {value!r} is not allowed; allowed: a finite number >= 0")
        if not (math.isfinite(self.pos_gm_tau_s) and self.pos_gm_tau_s > 0.0):
            raise ValueError(f"{key}.pos_gm_tau_s: {self.pos_gm_tau_s!r} is not allowed; allowed: a number > 0")
        if self.rate_hz is not None:
            if not (math.isfinite(self.rate_hz) and self.rate_hz > 0.0):
                raise ValueError(f"{key}.rate_hz: {self.rate_hz!r} is not allowed; allowed: a number > 0")
            if guidance_rate_hz is not None and self.rate_hz > guidance_rate_hz * (1.0 + 1e-9):
                raise ValueError(f"{key}.rate_hz: {self.rate_hz:g} Hz is above the guidance rate "
                                 f"{guidance_rate_hz:g} Hz; allowed: 0 < rate_hz <= {guidance_rate_hz:g}")
        if duration_s is not None and self.latency_s >= duration_s:
            raise ValueError(f"{key}.latency_s: {self.latency_s:g} s is not shorter than the run "
                             f"({duration_s:g} s), so no fix would ever arrive; allowed: 0 <= latency_s < "
                             f"{duration_s:g}")
        for i, window in enumerate(self.outages_s):
            if len(window) != 2 or not all(math.isfinite(x) for x in window) or not window[0] < window[1]:
                raise ValueError(f"{key}.outages_s[{i}]: {window!r} is not allowed; allowed: [t0, t1] with "
                                 "t0 < t1 (seconds)")


#: The grades. Sources (docs/navigation.md has the full list):
#: - rate 5 Hz: ArduPilot SITL SIM_GPS_HZ default 5 (libraries/SITL/SITL.cpp) and PX4 SITL's Gazebo GPS plugin
#:   kDefaultUpdateRate 5 Hz; latency 0.1 s: ArduPilot SIM_GPS_LAG_MS default 100 (PX4 SITL uses 0.12 s);
#: - position: u-blox NEO-M9N data sheet (UBX-19014285), horizontal accuracy 1.5 m CEP (open sky). CEP is
#:   1.1774 sigma per axis for a circular error, so sigma_h = 1.27 m per axis, split into a Gauss-Markov part
#:   1.2 m (correlation time 60 s: PX4 SITL GPS plugin kGpsCorrelationTime) and a white part 0.4 m;
#:   vertical twice horizontal (PX4 SITL: gpsZNoiseDensity and gpsZRandomWalk are twice the XY ones);
#: - velocity: u-blox NEO-M9N / NEO-M8 data sheets, 0.05 m/s; vertical twice that (PX4 SITL VZ/VXY = 2).
#: - poor: u-blox NEO-M8N data sheet (UBX-15031086) 2.5 m CEP doubled for a degraded sky (our choice, not a
#:   datasheet figure), 0.2 m/s velocity, 0.2 s latency.
GNSS_GRADES: dict[str, GnssParams] = {
    "ideal": GnssParams(rate_hz=None),
    "typical": GnssParams(rate_hz=5.0, latency_s=0.1, pos_white_h_m=0.4, pos_white_v_m=0.8, pos_gm_h_m=1.2,
                          pos_gm_v_m=2.4, pos_gm_tau_s=60.0, vel_h_mps=0.05, vel_v_mps=0.1),
    "poor": GnssParams(rate_hz=5.0, latency_s=0.2, pos_white_h_m=1.5, pos_white_v_m=3.0, pos_gm_h_m=4.0,
                       pos_gm_v_m=8.0, pos_gm_tau_s=60.0, vel_h_mps=0.2, vel_v_mps=0.4),
}


def gnss_params(grade: str, key: str = "sensors.grade", **overrides) -> GnssParams:
    """The parameters of a named grade, with individual figures overridden (same names as GnssParams)."""
    if grade not in GNSS_GRADES:
        raise ValueError(f"{key}: unknown grade {grade!r}; allowed: {', '.join(GNSS_GRADES)}")
    unknown = sorted(set(overrides) - set(GnssParams.__dataclass_fields__))
    if unknown:
        raise ValueError(f"sensors.gnss: unknown key(s) {', '.join(unknown)}; allowed: "
                         f"{', '.join(GnssParams.__dataclass_fields__)}")
    return replace(GNSS_GRADES[grade], **overrides) if overrides else GNSS_GRADES[grade]


class GnssReceiver:
    """Samples fixes from the true trajectory. Call :meth:`sample` once per guidance step with the true
    ENU position and velocity at time t (increasing); it keeps the short truth history the latency needs."""

    def __init__(self, params: GnssParams, rng: np.random.Generator, guidance_rate_hz: float | None = None,
                 duration_s: float | None = None) -> None:
        params.validate(guidance_rate_hz, duration_s)
        self.params = params
        self._rng = rng
        self._period = None if params.rate_hz is None else 1.0 / params.rate_hz
        self._lat = params.latency_s
        self._fast_ideal = (params.rate_hz is None and params.latency_s == 0.0 and self._noiseless(params)
                            and not params.outages_s)
        self._due = -math.inf  # the next time a fix can be due
        self._t0: float | None = None
        self._k = 0  # index of the next epoch (fixed rate)
        self._pending: deque[float] = deque()  # epochs not yet delivered (a fix per call: rate_hz None)
        self._last_epoch: float | None = None
        self._hist: deque[tuple[float, Vec3, Vec3]] = deque()
        self._gm = [0.0, 0.0, 0.0]
        if params.pos_gm_h_m > 0.0 or params.pos_gm_v_m > 0.0:
            z = rng.standard_normal(3)  # the stationary distribution
            self._gm = [params.pos_gm_h_m * z[0], params.pos_gm_h_m * z[1], params.pos_gm_v_m * z[2]]
        self.fixes_dropped = 0  # epochs that fell in an outage window

    @staticmethod
    def _noiseless(p: GnssParams) -> bool:
        return not any((p.pos_white_h_m, p.pos_white_v_m, p.pos_gm_h_m, p.pos_gm_v_m, p.vel_h_mps, p.vel_v_mps))

    def sample(self, t: float, pos_enu_m: Vec3, vel_enu_mps: Vec3) -> GnssFix | None:
        """The fix that reaches the user at time t, or None (between epochs, before the first fix has had
        time to arrive, or in an outage)."""
        if self._fast_ideal:
            return GnssFix(t, t, tuple(pos_enu_m), tuple(vel_enu_mps), 0.0, 0.0, 0.0, 0.0)
        self._hist.append((t, tuple(pos_enu_m), tuple(vel_enu_mps)))
        if self._period is None:
            self._pending.append(t)
        elif self._t0 is None:
            self._t0 = t
        elif t < self._due:  # the common case, between epochs: nothing else to do
            return None
        fix = None
        t_epoch = self._next_epoch()
        # deliver every epoch that is due (one per call when rate_hz <= the call rate); the last one wins
        while t_epoch is not None and t >= t_epoch + self._lat - _EPS_S:
            fix = self._make_fix(t_epoch, t)
            if self._period is None:
                self._pending.popleft()
            else:
                self._k += 1
            t_epoch = self._next_epoch()
        if t_epoch is not None:
            self._due = t_epoch + self._lat - _EPS_S
        self._trim(t)
        return fix

    def _next_epoch(self) -> float | None:
        if self._period is None:
            return self._pending[0] if self._pending else None
        return self._t0 + self._k * self._period

    def _trim(self, t: float) -> None:
        """Drop the truth samples that no later epoch's interpolation can need."""
        keep_from = t - self._lat - 2.0 * (self._period or 0.0) - 1e-6
        while len(self._hist) > 2 and self._hist[1][0] < keep_from:
            self._hist.popleft()

    def _truth_at(self, t_e: float) -> tuple[Vec3, Vec3]:
        """Truth at t_e, linear interpolation between the bracketing samples."""
        hist = self._hist
        for i in range(len(hist) - 1, -1, -1):
            ti, pi, vi = hist[i]
            if ti <= t_e + _EPS_S:
                if abs(ti - t_e) <= _EPS_S or i == len(hist) - 1:
                    return pi, vi
                tj, pj, vj = hist[i + 1]
                w = (t_e - ti) / (tj - ti)
                return (tuple(a + w * (b - a) for a, b in zip(pi, pj)),
                        tuple(a + w * (b - a) for a, b in zip(vi, vj)))
        return hist[0][1], hist[0][2]  # the epoch precedes the first sample: the receiver's first fix

    def _make_fix(self, t_e: float, t_rx: float) -> GnssFix | None:
        p = self.params
        pos, vel = self._truth_at(t_e)
        if self._noiseless(p):
            n = None
        else:
            # always drawn, so an outage changes no other fix; Python floats (numpy scalars are slower)
            n = self._rng.standard_normal(9).tolist()
            if self._last_epoch is not None:
                phi = math.exp(-(t_e - self._last_epoch) / p.pos_gm_tau_s)
                s = math.sqrt(1.0 - phi * phi)
                gm_sig = (p.pos_gm_h_m, p.pos_gm_h_m, p.pos_gm_v_m)
                self._gm = [phi * m + sg * s * w for m, sg, w in zip(self._gm, gm_sig, n[6:9])]
        self._last_epoch = t_e
        if any(t0 <= t_e < t1 for t0, t1 in p.outages_s):
            self.fixes_dropped += 1
            return None
        if n is not None:
            wp = (p.pos_white_h_m, p.pos_white_h_m, p.pos_white_v_m)
            wv = (p.vel_h_mps, p.vel_h_mps, p.vel_v_mps)
            pos = tuple(x + m + s * w for x, m, s, w in zip(pos, self._gm, wp, n[0:3]))
            vel = tuple(x + s * w for x, s, w in zip(vel, wv, n[3:6]))
        return GnssFix(t_e, t_rx, (float(pos[0]), float(pos[1]), float(pos[2])),
                       (float(vel[0]), float(vel[1]), float(vel[2])),
                       p.sigma_pos_h_m, p.sigma_pos_v_m, p.vel_h_mps, p.vel_v_mps)


__all__ = ["GNSS_GRADES", "GnssParams", "GnssReceiver", "gnss_params"]
