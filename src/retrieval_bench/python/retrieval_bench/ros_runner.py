"""bench --through-ros: the same runs as actionlib goals to a running system. Each worker brings up
the whole robot side (retrieval_bringup retrieve.launch, 4x real time) with a roscore of its own on
port base + worker, and runs its jobs there one after another (retrieval_bench.ros_goal: the scene
loaded fresh, one /retrieve_object goal); the rows are runs.csv rows like the in-process ones."""
import json
import os
import queue
import signal
import subprocess
import sys
import time

from . import tables


class RosSystem:
    def __init__(self, port, log_path, time_scale=4.0):
        self.env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost")
        self.env.pop("ROS_IP", None)
        self.log = open(log_path, "w")
        # -p: roslaunch starts its own master on that port.
        self.proc = subprocess.Popen(["roslaunch", "-p", str(port), "retrieval_bringup", "retrieve.launch",
                                      f"time_scale:={time_scale}", "size:=small", "seed:=1"],
                                     env=self.env, stdout=self.log, stderr=subprocess.STDOUT, start_new_session=True)

    def run(self, spec, seed, method, budget, time_limit, execute):
        cmd = [sys.executable, "-m", "retrieval_bench.ros_goal", spec, method, str(seed), str(budget), str(time_limit),
               "1" if execute else "0"]
        proc = subprocess.run(cmd, capture_output=True, text=True, env=self.env)
        try:
            row = json.loads(proc.stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            tail = (proc.stderr.strip().splitlines() or ["no output"])[-1]
            row = {c: 0 for c in tables.COLUMNS}
            row.update(scene=spec, method=method, seed=seed, failure_reason="crashed",
                       message=f"ros_goal exit {proc.returncode}: {tail}")
        row["budget"], row["time_limit"] = budget, time_limit
        row["cpu_time"] = 0.0  # the nodes' CPU time is not measured here
        return {k: row.get(k, "") for k in tables.COLUMNS}

    def stop(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)  # the launch's own process group (start_new_session)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
        self.log.close()


class RosPool:
    """One RosSystem per worker; run() borrows a free one."""

    def __init__(self, workers, base_port, log_dir):
        self.systems = [RosSystem(base_port + k, os.path.join(log_dir, f"ros_worker_{k}.log")) for k in range(workers)]
        self.free = queue.Queue()
        for s in self.systems:
            self.free.put(s)
        time.sleep(5.0)  # the masters up; each goal then waits for its services and the server

    def run(self, *job):
        system = self.free.get()
        try:
            return system.run(*job)
        finally:
            self.free.put(system)

    def stop(self):
        for s in self.systems:
            s.stop()
