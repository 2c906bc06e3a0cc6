"""The perception demo: run GapPerception over a synthetic scene and report what it saw.

Kept apart from the command line so tests and notebooks can call the same functions and
inspect numbers instead of parsing text.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from dynamic_gap._core import GapKind, GapPerception, PerceptionConfig, PerceptionInput, PerceptionOutput
from dynamic_gap.scene import Frame, ScanGeometry, Scene


@dataclass
class Step:
    """One frame of the run: the scan's truth and what perception made of it."""

    frame: Frame
    output: PerceptionOutput


@dataclass
class EdgeError:
    """Estimated vs true gap-only velocity of the gap points lying on one disc."""

    disc: int
    samples: int
    true_velocity: np.ndarray
    mean_estimate: np.ndarray
    mean_error: float  # mean over samples of ||v_est - v_true|| (m/s)
    rms_error: float


@dataclass
class Run:
    steps: list[Step] = field(default_factory=list)
    track_birth: dict[int, float] = field(default_factory=dict)  # track id -> first seen (s)


def run_perception(
    scene: Scene,
    geometry: ScanGeometry,
    duration: float = 3.0,
    rate: float = 25.0,
    noise_std: float = 0.0,
    seed: int = 0,
    config: PerceptionConfig | None = None,
) -> Run:
    """Simulates the scene and feeds every scan to one GapPerception, in order."""
    perception = GapPerception(config if config is not None else PerceptionConfig())
    run = Run()
    for frame in scene.simulate(geometry, duration, rate, noise_std, seed):
        out = perception.update(PerceptionInput(frame.scan, frame.ego, frame.time))
        run.steps.append(Step(frame, out))
        for gap in out.gaps:
            for p in (gap.right, gap.left):
                run.track_birth.setdefault(p.track_id, frame.time)
    return run


def disc_of_point(position: np.ndarray, frame: Frame, tolerance: float = 0.05) -> int:
    """Index of the disc whose rim the point lies on (robot frame), or -1."""
    if len(frame.disc_radii) == 0:
        return -1
    gaps = np.abs(np.linalg.norm(frame.disc_centers - position, axis=1) - frame.disc_radii)
    best = int(np.argmin(gaps))
    return best if gaps[best] <= tolerance else -1


def edge_errors(run: Run, settle: float = 1.0, min_track_age: float = 0.5, tolerance: float = 0.05) -> list[EdgeError]:
    """Compares tracked gap-only velocities of disc-edge gap points with the discs' true
    velocities, after the filters had time to converge: frames after ``settle`` s, and
    tracks at least ``min_track_age`` s old (a newborn filter still holds its prior)."""
    if not run.steps:
        return []
    t0 = run.steps[0].frame.time
    samples: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
    for step in run.steps:
        f = step.frame
        if f.time - t0 < settle:
            continue
        for gap in step.output.gaps:
            for p in (gap.right, gap.left):
                d = disc_of_point(np.asarray(p.position), f, tolerance)
                if d < 0 or f.time - run.track_birth[p.track_id] < min_track_age:
                    continue
                samples.setdefault(d, []).append((np.asarray(p.velocity), f.disc_velocities[d]))
    return [_summarise(d, pairs) for d, pairs in sorted(samples.items())]


def _summarise(disc: int, pairs: list[tuple[np.ndarray, np.ndarray]]) -> EdgeError:
    est = np.array([e for e, _ in pairs])
    true = np.array([t for _, t in pairs])
    err = np.linalg.norm(est - true, axis=1)
    rms = float(np.sqrt(np.mean(err**2)))
    return EdgeError(disc, len(pairs), true.mean(axis=0), est.mean(axis=0), float(err.mean()), rms)


def _vec(v: Iterable[float]) -> str:
    x, y = v
    return f"({x:+.2f},{y:+.2f})"


def format_point(p) -> str:
    """Bearing (deg), range (m), track id and gap-only velocity (m/s) of a gap point."""
    edge = " fov" if p.fov_edge else ""
    return f"{math.degrees(p.bearing):+7.1f}deg {p.range:4.2f}m #{p.track_id:<3d} v={_vec(p.velocity)}{edge}"


def format_step(index: int, step: Step) -> list[str]:
    """Human-readable lines for one frame: gaps, then ungaps."""
    out = step.output
    head = f"frame {index:3d}  t={step.frame.time:5.2f}s  {out.status}  gaps={len(out.gaps)}  ungaps={len(out.ungaps)}"
    lines = [head + (f"  ({out.reason})" if out.reason else "")]
    for k, gap in enumerate(out.gaps):
        kind = "radial" if gap.kind == GapKind.RADIAL else "swept"
        lines.append(f"  gap {k} {kind:6s} R {format_point(gap.right)} | L {format_point(gap.left)}")
    for u in out.ungaps:
        state = "receding" if u.receding else "approaching/not receding"
        lines.append(f"  ungap gap{u.right.gap}.{_side(u.right)} -> gap{u.left.gap}.{_side(u.left)}  {state}")
    return lines


def _side(ref) -> str:
    return "L" if str(ref.side).endswith("LEFT") else "R"


def format_errors(errors: list[EdgeError]) -> list[str]:
    """The final table: estimated vs true velocity per disc."""
    if not errors:
        return ["velocity check: no converged gap point lay on a disc edge"]
    lines = ["velocity of disc-edge gap points (gap-only, robot frame), estimated vs true:"]
    lines.append("  disc  samples  true v          mean est v      mean |err|  rms |err|  (m/s)")
    for e in errors:
        lines.append(
            f"  {e.disc:4d}  {e.samples:7d}  {_vec(e.true_velocity):14s}  {_vec(e.mean_estimate):14s}"
            f"  {e.mean_error:10.3f}  {e.rms_error:9.3f}"
        )
    return lines


def format_errors_short(errors: list[EdgeError]) -> list[str]:
    """The velocity check in a few narrow lines, for the figure."""
    lines = ["disc-edge velocity, est vs true", "(whole run after 1 s, m/s)"]
    for e in errors:
        lines.append(f"disc {e.disc}: {_vec(e.mean_estimate)} vs {_vec(e.true_velocity)}")
        lines.append(f"        mean |err| {e.mean_error:.3f}, n={e.samples}")
    return lines
