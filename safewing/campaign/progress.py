"""Progress: a tqdm bar (runs done, failures, ETA) on a terminal; plain periodic lines otherwise (CI logs)."""

from __future__ import annotations

import sys
import time
from typing import TextIO

from safewing.campaign.store import is_success


def _eta(seconds: float) -> str:
    if seconds != seconds or seconds == float("inf"):  # NaN or inf
        return "?"
    m, s = divmod(int(seconds + 0.5), 60)
    h, m = divmod(m, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class Progress:
    """Counts finished runs; `update(row)` after each one, `close()` at the end."""

    def __init__(self, total: int, already: int = 0, stream: TextIO | None = None, interval_s: float = 10.0,
                 bar: bool | None = None, already_failed: int = 0):
        # already / already_failed: runs stored before (--resume) and how many of them were not successful
        self.total, self.done, self.failed, self.new = total, already, already_failed, 0
        self.stream = stream or sys.stdout
        self.interval_s = interval_s
        self.t0 = self._last = time.monotonic()
        self._bar = None
        use_bar = self.stream.isatty() if bar is None else bar
        if use_bar:
            try:
                from tqdm import tqdm
            except ImportError:  # tqdm is a dependency; plain lines still work without it
                tqdm = None
            if tqdm is not None:
                self._bar = tqdm(total=total, initial=already, unit="run", file=self.stream, dynamic_ncols=True,
                                 smoothing=0.1)
                self._bar.set_postfix(failed=already_failed)

    def update(self, row: dict) -> None:
        self.done += 1
        self.new += 1
        if not is_success(row):
            self.failed += 1
        if self._bar is not None:
            self._bar.update(1)
            self._bar.set_postfix(failed=self.failed, refresh=False)
            return
        now = time.monotonic()
        if now - self._last >= self.interval_s or self.done == self.total:
            self._last = now
            self.stream.write(self.line() + "\n")
            self.stream.flush()

    def line(self) -> str:
        elapsed = time.monotonic() - self.t0
        rate = self.new / elapsed if elapsed > 0 else float("nan")
        left = (self.total - self.done) / rate if rate > 0 else float("nan")
        pct = 100.0 * self.done / self.total if self.total else 100.0
        return (f"campaign: {self.done}/{self.total} runs ({pct:.0f} %), {self.failed} not successful, "
                f"{rate:.2f} runs/s, ETA {_eta(left)}")

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
