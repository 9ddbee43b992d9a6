#!/usr/bin/env python3
"""Checks scripts/convergence.py's grid convergence index against series whose answers are known:
f(h) = 1 + h^2 at h = 1, 2/3, 4/9 (ratio 1.5) converges at order 2 to 1, and its GCI is
1.25 |e21 / f1| / (r^2 - 1) by Roache's definition; at the transom's T/dx = 3, 4.5, 6 (unequal ratios 1.5
and 4/3) f(h) = 1 + h^p converges at order p to 1 for p = 0.5, 1.3 and 3, and at T/dx = 3, 4, 6 (the
finer ratio the larger) for p = 0.5 and 2 (Celik et al. 2008's fixed point recovers the exact order); a series that turns back is oscillating and one whose changes grow is
diverging, neither with a GCI."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import convergence  # noqa: E402

failures = []


def expect(condition, what):
    if not condition:
        failures.append(what)
    print(("ok: " if condition else "FAIL: ") + what)


h = [1.0, 2.0 / 3.0, 4.0 / 9.0]
f3, f2, f1 = (1.0 + x * x for x in h)
verdict, p, extrapolated, index = convergence.gci(f1, f2, f3, 1.5)
expect(verdict == "monotonic", "1 + h^2 converges monotonically (%s)" % verdict)
expect(abs(p - 2.0) < 1e-12, "its observed order is 2 (%r)" % p)
expect(abs(extrapolated - 1.0) < 1e-12, "it extrapolates to 1 (%r)" % extrapolated)
expected = 1.25 * abs((f1 - f2) / f1) / (1.5 ** 2 - 1.0)
expect(abs(index - expected) < 1e-12, "its GCI is Roache's %.6f (%r)" % (expected, index))
for order in (0.5, 1.3, 3.0):
    f3, f2, f1 = (1.0 + (1.0 / n) ** order for n in (3.0, 4.5, 6.0))
    verdict, p, extrapolated, index = convergence.gci(f1, f2, f3, 6.0 / 4.5, 4.5 / 3.0)
    expect(verdict == "monotonic" and abs(p - order) < 1e-9 and abs(extrapolated - 1.0) < 1e-9,
           "1 + h^%g at T/dx 3, 4.5, 6: order %r, extrapolated %r" % (order, p, extrapolated))
    expected = 1.25 * abs((f1 - f2) / f1) / ((6.0 / 4.5) ** order - 1.0)
    expect(abs(index - expected) < 1e-9, "its GCI is %.6f (%r)" % (expected, index))
for order in (0.5, 2.0):  # T/dx 3, 4, 6: the finer step the larger (r21 1.5, r32 4/3), e32 < e21 at 0.5
    f3, f2, f1 = (1.0 + (1.0 / n) ** order for n in (3.0, 4.0, 6.0))
    verdict, p, extrapolated, index = convergence.gci(f1, f2, f3, 6.0 / 4.0, 4.0 / 3.0)
    expect(verdict == "monotonic" and p is not None and abs(p - order) < 1e-9,
           "1 + h^%g at T/dx 3, 4, 6: %s, order %r" % (order, verdict, p))
f3, f2, f1 = (1.0 + (1.0 / n) ** -0.5 for n in (3.0, 4.5, 6.0))
expect(convergence.gci(f1, f2, f3, 6.0 / 4.5, 4.5 / 3.0)[0] == "diverging",
       "1 + h^-0.5 at unequal ratios diverges")
expect(convergence.gci(1.0, 1.1, 1.05, 1.5)[0] == "oscillating", "a series that turns back oscillates")
expect(convergence.gci(1.0, 1.0, 0.87, 1.5)[0] == "unchanged at the two finest", "no change at the finest two")
expect(convergence.gci(1.0, 1.1, 1.15, 1.5)[0] == "diverging", "changes that grow toward the finest diverge")
sys.exit(1 if failures else 0)
