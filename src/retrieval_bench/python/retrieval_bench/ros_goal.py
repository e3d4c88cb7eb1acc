"""One benchmark run through ROS (bench --through-ros): the scene loaded into the running system's
simulator (~generate_scene for gen: specs, ~load_scene for files: a fresh scene, the arm at home),
one /retrieve_object goal (reset_map, execute), the result as the same JSON row as
retrieval_bench_run. The target's name and the executed verdict come from ~ground_truth
(evaluation only: the server never reads it).
usage: python3 -m retrieval_bench.ros_goal SCENE METHOD SEED BUDGET TIME_LIMIT EXECUTE(0|1)"""
import json
import sys
import time

import actionlib
import rospy
import yaml
from retrieval_msgs.msg import RetrieveObjectAction, RetrieveObjectGoal
from retrieval_msgs.srv import GenerateScene, GroundTruth, LoadScene


def truth():
    return yaml.safe_load(rospy.ServiceProxy("/sim/ground_truth", GroundTruth)().scene_yaml)


def load(spec):
    if spec.startswith("file:"):
        r = rospy.ServiceProxy("/sim/load_scene", LoadScene)(spec[len("file:"):])
    else:
        _, style, size, seed = spec.split(":")
        r = rospy.ServiceProxy("/sim/generate_scene", GenerateScene)(int(seed), size, "", style)
    if not r.success:
        raise SystemExit(f"ros_goal: the driver refused the scene: {r.message}")


def main(argv):
    spec, method, seed, budget, time_limit, execute = argv
    rospy.init_node("bench_ros_goal", anonymous=True, disable_signals=True)
    for name in ("/sim/load_scene", "/sim/generate_scene", "/sim/ground_truth"):
        rospy.wait_for_service(name, 120.0)
    load(spec)
    scene = truth()
    target = next(o for o in scene["objects"] if o.get("target"))
    client = actionlib.SimpleActionClient("/retrieve_object", RetrieveObjectAction)
    if not client.wait_for_server(rospy.Duration(120.0)):
        raise SystemExit("ros_goal: no /retrieve_object server")
    variant, planner = method.split("/")
    goal = RetrieveObjectGoal(target=target["name"], variant=variant, planner=planner, call_budget=float(budget),
                              time_limit=float(time_limit), execute=execute == "1", reset_map=True, seed=int(seed))
    start = time.monotonic()
    client.send_goal(goal)
    client.wait_for_result(rospy.Duration(float(time_limit) + 600.0))
    res = client.get_result()
    total = time.monotonic() - start
    if res is None:
        raise SystemExit("ros_goal: no result")
    after = next(o for o in truth()["objects"] if o["name"] == target["name"])
    planned = res.success or res.executed  # execution is attempted only with a plan
    executed = bool(res.success and res.executed and after["x"] < 0.0)
    cab = scene["cabinet"]
    row = {
        "scene": spec, "method": method, "seed": int(seed), "objects": len(scene["objects"]),
        "cabinet_width": cab["width"], "cabinet_depth": cab["depth"], "plan_success": int(bool(planned)),
        "success": int(executed if execute == "1" else False),
        "failure_reason": "" if executed else (res.failure_reason or "not_retrieved"),
        "time": res.planning_time, "planner_time": sum(res.call_times), "total_time": total,
        "viewpoints": res.views, "ias_views": res.ias_views, "sas_views": res.sas_views, "fas_views": res.fas_views,
        "attempts": res.attempts, "objects_moved": res.objects_moved,
        "relocation_distance_cm": 100.0 * res.relocation_distance, "coverage": res.coverage, "route_fallbacks": 0,
        "max_rss_mb": 0.0, "message": res.message,  # the nodes' memory is not measured here
    }
    print(json.dumps(row))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
