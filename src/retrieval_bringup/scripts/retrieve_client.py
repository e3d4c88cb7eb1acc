#!/usr/bin/env python3
"""Send one goal to the /retrieve_object action server (retrieval_planner's retrieval_server), print
its feedback as it comes and the result's metrics and plan; exit status 0 on success, 1 otherwise.

  rosrun retrieval_bringup retrieve_client.py [target] [--variant mas] [--planner or_mcts] [--execute]
      [--call-budget S] [--time-limit S] [--seed N] [--reset-map] [--timeout S]

target: an object name or class from /label_table (default apple, the default scene's target)."""
import argparse
import sys

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from retrieval_msgs.msg import RetrieveObjectAction, RetrieveObjectGoal

STATES = {getattr(GoalStatus, n): n for n in ("PENDING", "ACTIVE", "PREEMPTED", "SUCCEEDED", "ABORTED", "REJECTED",
                                             "PREEMPTING", "RECALLING", "RECALLED", "LOST")}


def print_result(state, res):
    print("result: %s (%s)%s" % (STATES.get(state, state), "success" if res.success else res.failure_reason,
                                 "" if not res.message else ": " + res.message))
    print("  planning_time %.2f s, wall_time %.2f s, coverage %.1f %%"
          % (res.planning_time, res.wall_time, 100 * res.coverage))
    print("  views %d (ias %d, sas %d, fas %d), attempts %d, call_times [%s]"
          % (res.views, res.ias_views, res.sas_views, res.fas_views, res.attempts,
             ", ".join("%.2f" % t for t in res.call_times)))
    print("  objects_moved %d, relocation_distance %.3f m, target label %d"
          % (res.objects_moved, res.relocation_distance, res.target_label))
    for i, m in enumerate(res.moves):
        print("  move %d: label %d %s (%s) (%.3f, %.3f) -> (%.3f, %.3f), %.3f m"
              % (i, m.label, m.name, m.object_class, m.pick.x, m.pick.y, m.place.x, m.place.y, m.distance))
    if res.trajectories:
        print("  trajectories: %s" % ", ".join(
            "%s (%d pts, %.1f s)" % (n, len(t.points), t.points[-1].time_from_start.to_sec() if t.points else 0.0)
            for n, t in zip(res.trajectory_names, res.trajectories)))
    if res.executed:
        print("  execution: %s, %d relocations done, %d trajectories run, est. %.1f s%s"
              % ("succeeded" if res.execution_success else "FAILED", res.execution_steps_done,
                 len(res.executed_trajectories), res.execution_time,
                 "" if not res.execution_message else " (" + res.execution_message + ")"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("target", nargs="?", default="apple")
    parser.add_argument("--variant", default="mas", help="mas | ias_fas | ias_sas | dias | ias")
    parser.add_argument("--planner", default="or_mcts", help="or_mcts | ss_mcts | tsad | wtl")
    parser.add_argument("--call-budget", type=float, default=0.0, help="s per planner call (0: server default)")
    parser.add_argument("--time-limit", type=float, default=0.0, help="s for the run (0: server default)")
    parser.add_argument("--seed", type=int, default=0, help="0: server default")
    parser.add_argument("--execute", action="store_true", help="run the plan on the arm")
    parser.add_argument("--reset-map", action="store_true", help="clear octomap_fusion's map first")
    parser.add_argument("--timeout", type=float, default=900.0, help="s to wait for the result")
    args = parser.parse_args(rospy.myargv()[1:])

    rospy.init_node("retrieve_client", anonymous=True)
    client = actionlib.SimpleActionClient("/retrieve_object", RetrieveObjectAction)
    if not client.wait_for_server(rospy.Duration(60.0)):
        print("no /retrieve_object action server (is retrieve.launch running with planner:=true?)", file=sys.stderr)
        return 1
    goal = RetrieveObjectGoal(target=args.target, variant=args.variant, planner=args.planner,
                              call_budget=args.call_budget, time_limit=args.time_limit, execute=args.execute,
                              reset_map=args.reset_map, seed=max(0, args.seed))
    last = [None]

    def on_feedback(fb):
        line = "feedback: %-28s views %2d  coverage %5.1f %%  attempts %d  (%.1f s)" % (
            fb.stage, fb.views, 100 * fb.coverage, fb.attempts, fb.elapsed)
        if line != last[0]:
            print(line)
            sys.stdout.flush()
            last[0] = line

    print("goal: target %s, variant %s, planner %s, execute %s" % (args.target, args.variant, args.planner, args.execute))
    client.send_goal(goal, feedback_cb=on_feedback)
    if not client.wait_for_result(rospy.Duration(args.timeout)):
        client.cancel_goal()
        print("no result within %.0f s: goal cancelled" % args.timeout, file=sys.stderr)
        return 1
    state, res = client.get_state(), client.get_result()
    if res is None:
        print("no result (state %s)" % STATES.get(state, state), file=sys.stderr)
        return 1
    print_result(state, res)
    return 0 if state == GoalStatus.SUCCEEDED and res.success else 1


if __name__ == "__main__":
    sys.exit(main())
