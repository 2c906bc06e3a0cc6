"""Command line: ``python3 -m dynamic_gap <command> [options]``.

Each command is one small function registered in ``COMMANDS``; adding one (e.g. a
benchmark) means writing its ``add_*_arguments`` and ``run_*`` pair, nothing else.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Callable

from dynamic_gap import __version__
from dynamic_gap.scene import ScanGeometry, demo_scene


def add_perception_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--duration", type=float, default=3.0, help="simulated time (s)")
    p.add_argument("--rate", type=float, default=25.0, help="scan rate (Hz)")
    p.add_argument("--beams", type=int, default=512, help="beams of the 360 degree scan")
    p.add_argument("--range-max", type=float, default=5.0, help="laser range_max (m)")
    p.add_argument("--noise", type=float, default=0.01, help="range noise std (m); 0 for exact scans")
    p.add_argument("--seed", type=int, default=0, help="seed of the range noise")
    p.add_argument("--every", type=int, default=5, help="print every Nth frame (the last is always printed)")
    p.add_argument("--png", type=Path, default=Path("out/perception_last_frame.png"), help="figure of the last frame")
    p.add_argument("--no-png", action="store_true", help="skip the figure")


def run_perception_command(args: argparse.Namespace) -> int:
    """Runs the demo scene through GapPerception, prints frames and the velocity check."""
    from dynamic_gap import perception_demo as demo

    if args.every < 1 or args.beams < 2 or args.rate <= 0 or args.duration < 0:
        print("--every and --rate must be > 0, --beams >= 2, --duration >= 0", file=sys.stderr)
        return 2
    scene = demo_scene()
    geometry = ScanGeometry.full_circle(args.beams, args.range_max)
    run = demo.run_perception(scene, geometry, args.duration, args.rate, args.noise, args.seed)
    last = len(run.steps) - 1
    for i, step in enumerate(run.steps):
        if i % args.every == 0 or i == last:
            print("\n".join(demo.format_step(i, step)))
    print()
    errors = demo.format_errors(demo.edge_errors(run))
    print("\n".join(errors))
    if not args.no_png:
        from dynamic_gap.plotting import plot_perception

        args.png.parent.mkdir(parents=True, exist_ok=True)
        note = "\n".join(demo.format_errors_short(demo.edge_errors(run)))
        plot_perception(scene, run.steps[-1].frame, run.steps[-1].output, args.png, note=note)
        print(f"saved {args.png}")
    return 0


BENCHMARKS = {
    "montecarlo": ("Experiment One: single random gaps through pursuit guidance", "dynamic_gap.montecarlo"),
    "sim": ("simulator throughput: steps/s with 15 agents, 512 beams, a factory hall", "dynamic_gap.sim.throughput"),
    "scenarios": ("Experiment Two: the canonical scenarios, every planner mode and robot", "dynamic_gap.bench_scenarios"),
    "envs": ("Experiment Three: Empty, Factory, Hospital with 0 and 15 agents, every planner mode and robot",
             "dynamic_gap.bench_envs"),
    "sweep": ("bench envs' trials once per combination of planner parameter values (PARAM=v1,v2,...)",
              "dynamic_gap.bench_sweep"),
    "timing": ("stage times of the core's timers: Factory, scenarios, sweeps of beams/gaps/horizon/agents",
               "dynamic_gap.bench_timing"),
    "faults": ("faults in simulation (dropped/delayed scans, odometry jumps, noise, ...)", "dynamic_gap.bench_faults"),
    "headon": ("a person walking straight at the robot (open room, corridor, doorway) against the physical bound",
               "dynamic_gap.bench_headon"),
    "soak": ("long run: >= 1,000 short trials in one process; crashes, memory, outcomes", "dynamic_gap.bench_soak"),
}


#: The benchmarks that build PlannerConfigs (the others test one stage or the simulator).
PARAMS_BENCHMARKS = ("scenarios", "envs", "timing", "faults", "soak")


def add_params_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--params", type=Path, default=None, metavar="FILE",
                   help="a planner YAML (as `params` prints it) whose values apply over the defaults, the planner "
                        "mode and the scenario's robot")


def with_params(command: str, args: argparse.Namespace, run: Callable[[argparse.Namespace], int]) -> int:
    """Runs a command with its --params file in force; a bad file is one line, exit code 2."""
    if getattr(args, "params", None) is not None:
        from dynamic_gap._core import InvalidConfig
        from dynamic_gap.parameter_overrides import use_parameter_file

        try:
            use_parameter_file(args.params)
        except InvalidConfig as e:
            print(f"{command}: {e}", file=sys.stderr)
            return 2
    return run(args)


def add_bench_arguments(p: argparse.ArgumentParser) -> None:
    import importlib

    sub = p.add_subparsers(dest="benchmark", required=True, metavar="BENCHMARK")
    for name, (help_text, module) in BENCHMARKS.items():
        b = sub.add_parser(name, help=help_text, description=help_text)
        importlib.import_module(module).add_arguments(b)
        if name in PARAMS_BENCHMARKS:
            add_params_option(b)


def run_bench_command(args: argparse.Namespace) -> int:
    import importlib

    from dynamic_gap.bench_backend import BackendError

    try:
        return with_params("bench", args, importlib.import_module(BENCHMARKS[args.benchmark][1]).run)
    except BackendError as e:  # Dask missing, scheduler unreachable, mismatched workers
        print(f"bench {args.benchmark}: {e}", file=sys.stderr)
        return 2


def add_drive_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robot", choices=["holonomic", "diffdrive"], default="holonomic")
    p.add_argument("--planner", choices=["dgap+", "dgap+social", "dgap", "static-gap"], default="dgap+")
    p.add_argument("--rate", type=float, default=10.0, help="planning and scan rate (Hz)")
    p.add_argument("--timeout", type=float, default=40.0, help="give up after this long (s)")
    p.add_argument("--png", type=Path, default=Path("out/drive.png"), help="figure of the run")


def run_drive_command(args: argparse.Namespace) -> int:
    """Drives the Planner through a doorway with an agent crossing behind it."""
    from dynamic_gap import closed_loop
    from dynamic_gap.modes import planner_config
    from dynamic_gap.plot_drive import plot_drive
    from dynamic_gap.scene import Disc, Pose, Scene, Wall, box

    walls = box(-1.5, -2.5, 6.0, 2.5) + (Wall((2.0, -2.5), (2.0, -0.5)), Wall((2.0, 0.5), (2.0, 2.5)))
    scene = Scene(walls=walls, discs=(Disc((3.5, -2.2), 0.25, (0.0, 0.25)),), start=Pose(0.0, -1.5, 0.5))
    goal = (4.5, 0.0)
    result = closed_loop.run(scene, goal, planner_config(args.planner, args.robot), args.rate, args.timeout)
    print(f"{args.planner} on {args.robot}: {'reached' if result.reached else 'did not reach'} the goal "
          f"in {result.time:.1f} s, {result.collisions} contacts, min clearance {result.min_clearance:.2f} m")
    print(f"saved {plot_drive(scene, result, goal, args.png, args.rate)}")
    return 0 if result.reached and result.collisions == 0 else 1


def add_params_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--yaml", type=Path, help="show the values this planner YAML file (dynamic_gap_node's or the "
                   "move_base plugin's) gives instead of the defaults")


def run_params_command(args: argparse.Namespace) -> int:
    """Prints every parameter with its value as a planner YAML file (it loads back)."""
    from dynamic_gap._core import InvalidConfig
    from dynamic_gap.parameter_dump import dump_parameters
    from dynamic_gap.ros.planner_params import planner_parameters, read_planner_yaml

    try:
        config, ros = read_planner_yaml(args.yaml, "any") if args.yaml else planner_parameters({}, "any")
    except InvalidConfig as e:
        print(f"params: {e}", file=sys.stderr)
        return 2
    sys.stdout.write(dump_parameters(config, ros))
    return 0


def _module(name: str):
    import importlib

    return importlib.import_module(name)


COMMANDS: dict[str, tuple[str, Callable[[argparse.ArgumentParser], None], Callable[[argparse.Namespace], int]]] = {
    "perception": (
        "run the scan half (gaps, tracking, ungaps) over synthetic scans of moving discs and walls",
        add_perception_arguments,
        run_perception_command,
    ),
    "run": ("run one trial of a scenario in the simulator, print its metrics, optionally write a GIF",
            lambda p: (_module("dynamic_gap.run_scenario").add_arguments(p), add_params_option(p)),
            lambda a: with_params("run", a, _module("dynamic_gap.run_scenario").run)),
    "bench": ("run a benchmark and save its numbers", add_bench_arguments, run_bench_command),
    "drive": ("drive the planner through a doorway with a moving agent (closed loop)", add_drive_arguments,
              run_drive_command),
    "params": ("list every planner parameter (dotted name = value)", add_params_arguments, run_params_command),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python3 -m dynamic_gap", description="Dynamic Gap local planner tools")
    parser.add_argument("--version", action="version", version=f"dynamic_gap {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (help_text, add_arguments, run) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        add_arguments(p)
        p.set_defaults(run=run)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
