#!/usr/bin/env python3
"""End-to-end latency of dynamic_gap_node: scan publication -> cmd_vel arrival, and the
node's CPU share, on a recorded crowd scene played at sensor rates.

    . install/setup.sh && python3 benchmarks/node_latency.py [--scenario factory --agents 15]
        [--seconds 30] [--master http://localhost:11311] [--json out/node_latency.json]

1. Records a scene in the embedded simulator (dynamic_gap.trial.make_simulator): the robot
   driven by an in-process Planner at 10 Hz through the scenario with its agents, odometry
   every 0.02 s physics step (50 Hz) and a scan every second step (25 Hz).
2. Starts a roscore on a free port (unless --master is given) and dynamic_gap_node
   (plan_rate 10 Hz, launch_configs/sim/dynamic_gap_node.yaml, the robot model of the scene).
3. Plays the recording open loop in wall time: the global path once on `plan` (latched),
   odometry at 50 Hz and scans at 25 Hz, each stamped with the wall time of its publication,
   in `laser`, with the simulator's laser mount as a static base_link -> laser transform (the
   node looks the mount up in tf, as on a robot).

Latency, exactly: for each planning cycle, the node publishes cmd_vel and then ~local_plan,
whose header stamp is the stamp of the scan it planned on (the newest it perceived). The
latency of that cycle is (arrival time of that cycle's cmd_vel at this process) - (wall
time just before this process called publish() on that scan). A cycle's cmd_vel is the
one that arrived closest to its local_plan, within 20 ms (cycles are 100 ms apart). So it
includes serialisation and transport both ways, the node's wait until its schedule lets a
cycle start, perception of every waiting scan, planning, and rospy's delivery here.

CPU share: utime + stime of the node's process (/proc/PID/stat) over the wall time of the
measured part (after --warmup s), in % of one core.
"""

import argparse
import gc
import json
import math
import os
import socket
import subprocess
import sys
import threading
import time

import numpy as np

STEP = 0.02         # s, physics step = odometry period (50 Hz)
SCAN_EVERY = 2      # steps: scans at 25 Hz
PLAN_EVERY = 5      # steps: the recording's own planner at 10 Hz
PAIRING = 0.02      # s: a cmd_vel belongs to the local_plan that arrived this close to it
HERE = os.path.dirname(os.path.abspath(__file__))
NODE_YAML = os.path.join(HERE, "..", "launch_configs", "sim", "dynamic_gap_node.yaml")


def record_scene(scenario_name, agents, robot, seconds, seed):
    """(times, odometry [(pose, twist)], scans {step: ranges}, lidar, path) of one trial."""
    import dynamic_gap as dg
    from dynamic_gap.scenarios import load_scenario
    from dynamic_gap.scenarios.global_path import PathFollower
    from dynamic_gap.trial import make_simulator, trial_config

    scenario = load_scenario(scenario_name, agents)
    start, goal = scenario.trials()[0]
    config = trial_config(scenario, "dgap+", robot)
    sim = make_simulator(scenario, start, robot, config, seed)
    path = scenario.global_path(start, goal)
    follower = PathFollower(path)
    planner = dg.Planner(config)
    obs, command = sim.observe(), (0.0, 0.0, 0.0)
    odometry, scans = [], {}
    for k in range(int(round(seconds / STEP))):
        if k % PLAN_EVERY == 0:
            x, y, yaw = obs.pose
            out = planner.update(dg.PlannerInput(obs.scan, obs.odom_twist, obs.odom_pose,
                                                 follower.remaining(x, y, yaw), obs.time))
            v = np.asarray(out.command.linear_velocity).reshape(-1)
            command = (float(v[0]), float(v[1]), float(out.command.angular_velocity))
        p, t = obs.odom_pose, obs.odom_twist
        odometry.append(((float(p.position[0]), float(p.position[1]), float(p.yaw)),
                         (*(float(c) for c in np.asarray(t.linear_velocity).reshape(-1)[:2]), float(t.angular_velocity))))
        if k % SCAN_EVERY == 0:
            scans[k] = np.asarray(obs.ranges, float)
        obs = sim.step(command, STEP)
    return odometry, scans, sim, path


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def cpu_seconds(pid):
    """utime + stime of a process (s); fields 14 and 15 of /proc/PID/stat."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def percentile(values, q):
    return float(np.percentile(np.asarray(values), q)) if values else math.nan


class Listener:
    """Arrival times of cmd_vel and ~local_plan, and the node's diagnostics."""

    def __init__(self, rospy, nodelay):
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import Twist
        from nav_msgs.msg import Path

        self.lock = threading.Lock()
        self.cmds, self.plans, self.diagnostics, self.statuses = [], [], [], []
        from std_msgs.msg import String
        rospy.Subscriber("dynamic_gap_node/status", String, self.on_status, queue_size=100)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=100, tcp_nodelay=nodelay)
        rospy.Subscriber("dynamic_gap_node/local_plan", Path, self.on_plan, queue_size=100, tcp_nodelay=nodelay)
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics, queue_size=100)

    def on_cmd(self, msg):
        t = time.time()
        with self.lock:
            self.cmds.append(t)

    def on_plan(self, msg):
        t = time.time()
        with self.lock:
            self.plans.append((t, msg.header.stamp.to_nsec()))

    def on_status(self, msg):
        t = time.time()
        with self.lock:
            self.statuses.append((t, msg.data))

    def on_diagnostics(self, msg):
        for s in msg.status:
            if s.name == "dynamic_gap: planning cycle":
                with self.lock:
                    self.diagnostics.append({kv.key: kv.value for kv in s.values})


def latencies(cmds, plans, published, since):
    """Per cycle: (cmd_vel arrival - publication of the scan it used) in ms, for the first
    cycle on each scan published after `since`; and how many had no pairable cmd_vel."""
    cmds = np.asarray(sorted(cmds))
    stamps = np.asarray(sorted(published))
    out, unpaired, used = [], 0, set()
    for arrival, stamp in sorted(plans):
        if len(cmds) == 0:
            break
        # The node keeps a stamp as double seconds and rebuilds ros::Time from it: a few ns off.
        j = int(np.argmin(np.abs(stamps - stamp)))
        if abs(stamps[j] - stamp) > 10_000:  # ns
            continue
        sent = published[int(stamps[j])]
        # Only the first cycle on a scan: a cycle after a period without a new scan (after
        # the last one) plans on the same scan again, and its age is not a latency.
        if sent < since or int(stamps[j]) in used:
            continue
        used.add(int(stamps[j]))
        i = int(np.argmin(np.abs(cmds - arrival)))
        if abs(cmds[i] - arrival) > PAIRING:
            unpaired += 1
            continue
        out.append(1000.0 * (cmds[i] - sent))
    return out, unpaired


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="factory")
    ap.add_argument("--agents", type=int, default=15)
    ap.add_argument("--robot", default="diffdrive", choices=("holonomic", "diffdrive"))
    ap.add_argument("--seconds", type=float, default=30.0, help="scene length played (s)")
    ap.add_argument("--warmup", type=float, default=3.0, help="first seconds not measured")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--master", help="ROS master URI; default: a roscore of our own on a free port")
    ap.add_argument("--nodelay-inputs", action="store_true",
                    help="this process's scan and odometry publishers set TCP_NODELAY (as the node may ask)")
    ap.add_argument("--nodelay-commands", action="store_true",
                    help="this process subscribes to cmd_vel with TCP_NODELAY (what a base driver may ask)")
    ap.add_argument("--no-gc", action="store_true", help="Python's garbage collector off while playing")
    ap.add_argument("--json", default="out/node_latency.json")
    args = ap.parse_args()

    print(f"recording {args.seconds:g} s of {args.scenario} with {args.agents} agents ({args.robot}) ...", flush=True)
    odometry, scans, sim, path = record_scene(args.scenario, args.agents, args.robot, args.seconds, args.seed)

    procs = []
    env = dict(os.environ)
    if args.master:
        env["ROS_MASTER_URI"] = args.master
    else:
        port = free_port()
        env["ROS_MASTER_URI"] = f"http://localhost:{port}"
        procs.append(subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
    os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
    try:
        return run(args, env, procs, odometry, scans, sim, path)
    finally:
        for p in reversed(procs):  # only the processes this script started
            p.terminate()
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()


def run(args, env, procs, odometry, scans, sim, path):
    import rosgraph
    import rospy
    import yaml
    from dynamic_gap.ros import messages
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import LaserScan

    deadline = time.time() + 30.0
    while not rosgraph.is_master_online():
        if time.time() > deadline:
            sys.exit(f"node_latency: no ROS master at {env['ROS_MASTER_URI']} after 30 s")
        time.sleep(0.2)
    params = yaml.safe_load(open(NODE_YAML))
    params["robot"]["model"] = "differential_drive" if args.robot == "diffdrive" else "holonomic"
    params["markers"]["enabled"] = False
    rospy.set_param("/dynamic_gap_node", params)
    node = subprocess.Popen(["rosrun", "dynamic_gap", "dynamic_gap_node", "__name:=dynamic_gap_node"], env=env)
    procs.append(node)
    rospy.init_node("node_latency", anonymous=True, disable_signals=True)
    listener = Listener(rospy, args.nodelay_commands)
    scan_pub = rospy.Publisher("scan", LaserScan, queue_size=5, tcp_nodelay=args.nodelay_inputs)
    odom_pub = rospy.Publisher("odom", Odometry, queue_size=20, tcp_nodelay=args.nodelay_inputs)
    plan_pub = rospy.Publisher("plan", messages.Path, queue_size=1, latch=True)
    while scan_pub.get_num_connections() == 0 or odom_pub.get_num_connections() == 0:
        if time.time() > deadline + 30.0:
            sys.exit("node_latency: dynamic_gap_node did not subscribe within 60 s")
        time.sleep(0.1)
    # rosrun execs the binary: the Popen's pid is the node's process.
    pid = node.pid
    plan_pub.publish(messages.path(path, "odom"))
    import tf2_ros
    mount = tf2_ros.StaticTransformBroadcaster()
    mount.sendTransform(messages.transform("base_link", "laser", sim.lidar.mount, time.time()))
    time.sleep(0.5)

    published = {}  # scan stamp (ns) -> wall time just before publish()
    lidar = sim.lidar
    if args.no_gc:
        gc.disable()
    start = time.time()
    measure_from = start + args.warmup
    cpu0, behind = None, 0.0  # behind: the playback's worst lateness (s)
    for k, (pose, twist) in enumerate(odometry):
        target = start + k * STEP
        delay = target - time.time()
        if delay > 0:
            time.sleep(delay)
        if cpu0 is None and time.time() >= measure_from:
            cpu0, wall0 = cpu_seconds(pid), time.time()
        now = time.time()
        behind = max(behind, now - target)
        odom_pub.publish(messages.odometry(pose, twist, now, "odom", "base_link"))
        if k in scans:
            msg = messages.laser_scan(lidar, scans[k], now, "laser", SCAN_EVERY * STEP)
            sent = time.time()
            msg.header.stamp = rospy.Time.from_sec(sent)
            published[msg.header.stamp.to_nsec()] = sent
            scan_pub.publish(msg)
    time.sleep(0.3)  # the last cycles' commands
    cpu1, wall1 = cpu_seconds(pid), time.time()
    gc.enable()

    with listener.lock:
        cmds, plans, diags = list(listener.cmds), list(listener.plans), list(listener.diagnostics)
        stale = sum(1 for t, text in listener.statuses if t >= measure_from and text.startswith("refused"))
    lat, unpaired = latencies(cmds, plans, published, measure_from)
    if not lat:
        sys.exit("node_latency: no cycle could be matched to a scan (did the node plan?)")
    cpu = 100.0 * (cpu1 - cpu0) / (wall1 - wall0)
    measured = wall1 - wall0
    cycles = [float(d["cycle max (ms)"]) for d in diags if "cycle max (ms)" in d]
    result = {
        "scenario": args.scenario, "agents": args.agents, "robot": args.robot, "seconds": args.seconds,
        "warmup": args.warmup, "nodelay_inputs": args.nodelay_inputs,
        "nodelay_commands": args.nodelay_commands, "gc_disabled": args.no_gc,
        "scan_rate_hz": 1.0 / (SCAN_EVERY * STEP), "odom_rate_hz": 1.0 / STEP, "plan_rate_hz": 10.0,
        "cycles_measured": len(lat), "cycles_unpaired": unpaired,
        "commands_per_s": len([c for c in cmds if c >= measure_from]) / measured,
        "latency_ms": {"median": percentile(lat, 50), "p90": percentile(lat, 90), "p99": percentile(lat, 99),
                       "max": max(lat), "min": min(lat)},
        "cpu_percent": cpu,
        # A loaded machine shows here: cycles the node refused (a scan older than scan_timeout
        # when it planned) and how late this process published against its schedule.
        "cycles_refused": stale, "playback_behind_max_s": behind,
        "node_cycle_max_ms_per_window": cycles,
        "latencies_ms": lat,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    with open(args.json, "w") as f:
        json.dump(result, f, indent=1)
    L = result["latency_ms"]
    print(f"{args.scenario}, {args.agents} agents, {args.robot}: scans 25 Hz, odometry 50 Hz, plan_rate 10 Hz, "
          f"{measured:.1f} s measured")
    print("| cycles | latency median | p90 | p99 | max | node CPU |")
    print("|---|---|---|---|---|---|")
    print(f"| {len(lat)} | {L['median']:.1f} ms | {L['p90']:.1f} ms | {L['p99']:.1f} ms | {L['max']:.1f} ms "
          f"| {cpu:.1f} % |")
    print(f"cycles refused (stale data): {stale}; playback at most {1000 * behind:.0f} ms behind schedule")
    if cycles:
        print(f"node's own cycle (diagnostics, max per 1 s window): median {np.median(cycles):.2f} ms, "
              f"max {max(cycles):.2f} ms")
    print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
