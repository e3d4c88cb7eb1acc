#!/usr/bin/env python3
"""Soak: many /retrieve_object goals against one running system (retrieve.launch), each on a new
generated scene loaded through the driver (~generate_scene), a seeded share of them cancelled while
they run. Records per goal the terminal state, its time and every node's resident memory; ends with
one summary line. Used by launch_scripts/soak.sh (the long run) and soak_test.py (the short one in
test.sh). Reads ~ground_truth only to name each scene's target, as an evaluation harness may."""
import argparse
import os
import random
import statistics
import sys
import time
import xmlrpc.client

import actionlib
import rosgraph
import rosnode
import rospy
import yaml
from actionlib_msgs.msg import GoalStatus
from retrieval_msgs.msg import RetrieveObjectAction, RetrieveObjectGoal
from retrieval_msgs.srv import GenerateScene, GroundTruth

NODES = ("/sim", "/octomap_fusion", "/viewpoint_selection_manager", "/retrieval_server")
STATE_NAMES = {getattr(GoalStatus, n): n for n in ("PENDING", "ACTIVE", "PREEMPTED", "SUCCEEDED", "ABORTED",
                                                   "REJECTED", "PREEMPTING", "RECALLING", "RECALLED", "LOST")}
TERMINAL = (GoalStatus.PREEMPTED, GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.REJECTED, GoalStatus.RECALLED)


def node_pids(names):
    """name -> pid of each node, asked over its XML-RPC API (None when it does not answer)."""
    master = rosgraph.Master(rospy.get_name())
    pids = {}
    for name in names:
        try:
            code, _, pid = xmlrpc.client.ServerProxy(rosnode.get_api_uri(master, name)).getPid(rospy.get_name())
            pids[name] = pid if code == 1 else None
        except Exception:  # not registered, or not answering
            pids[name] = None
    return pids


def rss_kib(pid):
    """Resident memory of a process in KiB, None when it is gone."""
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except (OSError, TypeError):
        return None
    return None


class Soak:
    def __init__(self, goals, seed=1, cancel_fraction=0.1, time_limit=120.0, margin=240.0, execute=True,
                 variant="mas", planner="or_mcts", log=print):
        self.goals, self.seed, self.cancel_fraction = goals, seed, cancel_fraction
        self.time_limit, self.margin, self.execute = time_limit, margin, execute
        self.variant, self.planner, self.log = variant, planner, log
        self.rng = random.Random(seed)  # which goals are cancelled, and when
        self.records = []

    def connect(self, timeout=120.0):
        self.client = actionlib.SimpleActionClient("/retrieve_object", RetrieveObjectAction)
        if not self.client.wait_for_server(rospy.Duration(timeout)):
            raise RuntimeError("no /retrieve_object action server within %.0f s" % timeout)
        rospy.wait_for_service("/sim/generate_scene", timeout)
        self.generate = rospy.ServiceProxy("/sim/generate_scene", GenerateScene)
        self.truth = rospy.ServiceProxy("/sim/ground_truth", GroundTruth)
        self.pids = node_pids(NODES)
        missing = [n for n, p in self.pids.items() if p is None]
        if missing:
            raise RuntimeError("nodes not up: %s" % ", ".join(missing))

    def one_goal(self, i):
        scene_seed, size = self.seed + i, ("small", "large")[i % 2]
        rec = {"goal": i + 1, "scene": "%s %d" % (size, scene_seed)}
        res = self.generate(seed=scene_seed, size=size, save_path="")
        if not res.success:
            rec.update(state="SCENE_REFUSED", seconds=0.0, message=res.message)
            return rec
        scene = yaml.safe_load(self.truth().scene_yaml)
        target = next(o["name"] for o in scene["objects"] if o.get("target"))
        cancel_at = self.rng.uniform(1.0, 10.0) if self.rng.random() < self.cancel_fraction else None
        goal = RetrieveObjectGoal(target=target, variant=self.variant, planner=self.planner, execute=self.execute,
                                  reset_map=True, time_limit=self.time_limit)
        deadline = self.time_limit + self.margin
        start = time.monotonic()
        self.client.send_goal(goal)
        rec.update(target=target, cancelled=False, cancelled_while_active=False)
        while time.monotonic() - start < deadline:
            if self.client.wait_for_result(rospy.Duration(0.05)):
                break
            if cancel_at is not None and not rec["cancelled"] and time.monotonic() - start >= cancel_at:
                rec["cancelled"] = True
                rec["cancelled_while_active"] = self.client.get_state() == GoalStatus.ACTIVE
                self.client.cancel_goal()
        state = self.client.get_state()
        result = self.client.get_result()
        rec["seconds"] = time.monotonic() - start
        rec["terminal"] = state in TERMINAL
        rec["state"] = STATE_NAMES.get(state, str(state))
        rec["success"] = bool(result and result.success)
        rec["reason"] = result.failure_reason if result else ""
        rec["message"] = (result.message if result else "no result")[:160]
        if not rec["terminal"]:
            self.client.cancel_goal()  # never leave it running into the next goal
            self.client.wait_for_result(rospy.Duration(30.0))
        return rec

    def run(self):
        for i in range(self.goals):
            rec = self.one_goal(i)
            rec["rss_kib"] = {n: rss_kib(p) for n, p in self.pids.items()}
            rec["dead"] = [n for n, kib in rec["rss_kib"].items() if kib is None]
            self.records.append(rec)
            self.log("soak goal %3d/%d %-10s %-9s %6.1f s %s%s%s" % (
                i + 1, self.goals, rec["scene"], rec["state"], rec.get("seconds", 0.0),
                "cancelled " if rec.get("cancelled") else "", rec.get("reason", ""),
                (" DEAD: " + ", ".join(rec["dead"])) if rec["dead"] else ""))
            sys.stdout.flush()
        return self.summary()

    def summary(self):
        recs = self.records
        n = len(recs)
        states = {}
        for r in recs:
            states[r["state"]] = states.get(r["state"], 0) + 1
        uncancelled = [r for r in recs if not r.get("cancelled")]
        succeeded = sum(r["success"] for r in uncancelled)
        deaths = sorted({d for r in recs for d in r["dead"]})
        # Memory after the reference goal (10, or a fifth of a short run) against after the last.
        ref = 10 if n >= 20 else max(1, n // 5)
        growth = {}
        if n > ref:
            for name in NODES:
                a, b = recs[ref - 1]["rss_kib"].get(name), recs[-1]["rss_kib"].get(name)
                if a and b:
                    growth[name] = 100.0 * (b - a) / a
        worst = max(growth.items(), key=lambda kv: kv[1]) if growth else ("-", 0.0)
        # A node's memory after one goal follows that goal's scene (the server's swings 29-136 MB over
        # 100 goals with no trend): also the median of the ten goals from the reference on against the
        # median of the last ten, where the run is long enough for the two not to overlap.
        window_growth = {}
        if n >= ref + 19:
            for name in NODES:
                a = [r["rss_kib"].get(name) for r in recs[ref - 1:ref + 9]]
                b = [r["rss_kib"].get(name) for r in recs[-10:]]
                if all(a) and all(b):
                    window_growth[name] = 100.0 * (statistics.median(b) - statistics.median(a)) / statistics.median(a)
        window_worst = max(window_growth.items(), key=lambda kv: kv[1]) if window_growth else None
        s = {
            "goals": n,
            "terminal": sum(1 for r in recs if r.get("terminal")),
            "states": states,
            "cancels": sum(1 for r in recs if r.get("cancelled")),
            "cancelled_while_active": sum(1 for r in recs if r.get("cancelled_while_active")),
            "uncancelled": len(uncancelled),
            "succeeded_uncancelled": succeeded,
            "node_deaths": deaths,
            "rss_ref_goal": ref,
            "rss_growth_pct": growth,
            "rss_window_growth_pct": window_growth,
            "max_goal_seconds": max((r.get("seconds", 0.0) for r in recs), default=0.0),
        }
        s["line"] = ("SOAK goals=%d terminal=%d %s cancels=%d (active %d) success_uncancelled=%d/%d (%.2f) "
                     "node_deaths=%d%s rss_growth_max=%+.1f%% (%s, goal %d -> %d) max_goal_s=%.0f" % (
                         n, s["terminal"], " ".join("%s=%d" % kv for kv in sorted(states.items())), s["cancels"],
                         s["cancelled_while_active"], succeeded, len(uncancelled),
                         succeeded / len(uncancelled) if uncancelled else 0.0, len(deaths),
                         (" (" + ", ".join(deaths) + ")") if deaths else "", worst[1], worst[0], ref, n,
                         s["max_goal_seconds"]))
        if window_worst:
            s["line"] += " rss_window_growth_max=%+.1f%% (%s, median of goals %d-%d -> %d-%d)" % (
                window_worst[1], window_worst[0], ref, ref + 9, n - 9, n)
        return s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--goals", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1, help="first scene seed; also seeds which goals are cancelled")
    parser.add_argument("--cancel-fraction", type=float, default=0.1)
    parser.add_argument("--time-limit", type=float, default=120.0, help="s per goal (the goal's time_limit)")
    parser.add_argument("--margin", type=float, default=240.0,
                        help="s beyond the time limit (execution) before a goal counts as hung")
    parser.add_argument("--no-execute", action="store_true")
    parser.add_argument("--csv", default="", help="also write one row per goal here")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("soak", anonymous=True)
    soak = Soak(args.goals, args.seed, args.cancel_fraction, args.time_limit, args.margin, not args.no_execute)
    soak.connect()
    summary = soak.run()
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("goal,scene,target,state,seconds,cancelled,success,reason," +
                    ",".join("rss_kib" + n.replace("/", "_") for n in NODES) + "\n")
            for r in soak.records:
                f.write("%d,%s,%s,%s,%.2f,%d,%d,%s,%s\n" % (
                    r["goal"], r["scene"], r.get("target", ""), r["state"], r.get("seconds", 0.0),
                    r.get("cancelled", False), r.get("success", False), r.get("reason", ""),
                    ",".join(str(r["rss_kib"].get(n) or "") for n in NODES)))
    print(summary["line"])
    ok = (summary["terminal"] == summary["goals"] and not summary["node_deaths"])
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
