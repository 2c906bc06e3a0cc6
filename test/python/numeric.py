"""Numerical helpers shared by the tests: an independent integrator to check closed forms."""

import numpy as np


def rk4(f, x0, dt, steps=2000):
    """Integrates x' = f(x) from x0 over dt with `steps` classical Runge-Kutta steps."""
    x = np.asarray(x0, dtype=float)
    h = dt / steps
    for _ in range(steps):
        k1 = f(x)
        k2 = f(x + 0.5 * h * k1)
        k3 = f(x + 0.5 * h * k2)
        k4 = f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x
