"""The runs of a benchmark: which scenes (a folder of scene files, or seeded generated ones), which
methods, which shard; each run is one retrieval_bench_run process (a scene x method through the same
RetrievalSession as /retrieve_object), up to --jobs side by side; rows are appended to runs.csv as
they finish, so an interrupted benchmark resumes where it stopped."""
import csv
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from . import tables

# The generator style of the default scenes: the paper's distribution (retrieval_core::SceneStyle).
DEFAULT_STYLE = "paper"


def find_binary(name="retrieval_bench_run"):
    """The run tool: the workspace's build of retrieval_bench, else PATH."""
    try:
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(project="retrieval_bench", path=name, first_match_only=True)
        if found:
            return found[0]
    except ImportError:
        pass
    path = shutil.which(name)
    if path is None:
        raise SystemExit(f"bench: {name} not found (build the workspace and source catkin_ws/devel/setup.bash)")
    return path


def scene_specs(scenes_dir=None, n=100, seed=1, style=DEFAULT_STYLE, objects=None):
    """Scene specs with their run seeds: every *.yaml of `scenes_dir` (sorted by name; seeds seed,
    seed + 1, ...), or n generated scenes, alternately small and large, seeds seed .. seed + n - 1;
    with `objects` (counts), those n scenes once per count, each with that many objects."""
    if scenes_dir:
        files = sorted(pathlib.Path(scenes_dir).glob("*.yaml"))
        if not files:
            raise SystemExit(f"bench: no *.yaml scene file in {scenes_dir}")
        return [(f"file:{f.resolve()}", seed + i) for i, f in enumerate(files)]
    plain = [(f"gen:{style}:{'large' if i % 2 else 'small'}:{seed + i}", seed + i) for i in range(n)]
    if not objects:
        return plain
    return [(f"{spec}:{count}", run_seed) for count in objects for spec, run_seed in plain]


def parse_objects(text):
    """'5-12' or '5,8,12' -> the object counts of a scale sweep (2..16 each)."""
    counts = []
    try:
        for part in text.split(","):
            lo, _, hi = part.partition("-")
            counts += range(int(lo), int(hi or lo) + 1)
    except ValueError:
        raise SystemExit(f"bench: --objects must be counts like 5-12 or 5,8,12 (got '{text}')")
    if not counts or min(counts) < 2 or max(counts) > 16:
        raise SystemExit(f"bench: --objects must be counts from 2 to 16 (got '{text}')")
    return sorted(set(counts))


def parse_shard(text):
    m = re.fullmatch(r"(\d+)/(\d+)", text or "")
    if not m or int(m.group(2)) < 1 or int(m.group(1)) >= int(m.group(2)):
        raise SystemExit(f"bench: --shard must be i/n with 0 <= i < n (got '{text}')")
    return int(m.group(1)), int(m.group(2))


def shard(specs, index, count):
    """Every count-th scene from the index-th: all methods of a scene stay in one shard."""
    return [s for k, s in enumerate(specs) if k % count == index]


def sort_key(row_or_pair, methods=None):
    scene, method = row_or_pair
    numbers = [int(x) for x in re.findall(r"\d+", scene.rsplit(":", 1)[-1])]
    rank = methods.index(method) if methods and method in methods else 99
    return (re.sub(r"\d+$", "", scene), numbers, rank, method)


class Progress:
    """Runs done, per-method success so far and the ETA, on stderr."""

    def __init__(self, total, methods, stream=sys.stderr):
        self.total, self.methods, self.stream = total, methods, stream
        self.done, self.start = 0, time.monotonic()
        self.ok = {m: [0, 0] for m in methods}
        self.lock = threading.Lock()

    def finished(self, row):
        with self.lock:
            self.done += 1
            tally = self.ok.setdefault(row["method"], [0, 0])
            tally[0] += int(row["plan_success"])
            tally[1] += 1
            elapsed = time.monotonic() - self.start
            eta = elapsed / self.done * (self.total - self.done)
            so_far = " ".join(f"{m}:{k}/{n}" for m, (k, n) in self.ok.items() if n)
            verdict = "ok" if int(row["plan_success"]) else row["failure_reason"] or "failed"
            print(f"[{self.done}/{self.total}] {row['scene']} {row['method']} {verdict} "
                  f"({float(row['total_time']):.1f} s) | plans so far {so_far} | elapsed {elapsed / 60:.1f} min, "
                  f"ETA {eta / 60:.1f} min", file=self.stream, flush=True)


def check(binary, spec, method, noise=""):
    """None when retrieval_bench_run accepts the scene, the method and the noise, else its reason."""
    proc = subprocess.run([binary, "--scene", spec, "--method", method, "--check"] + (["--noise", noise] if noise else []),
                          capture_output=True, text=True)
    return None if proc.returncode == 0 else (proc.stderr.strip().splitlines() or ["refused"])[0]


def run_one(binary, spec, seed, method, budget, time_limit, execute, noise=""):
    """One run in a process of its own; a crash becomes a failed row that says so. `noise`:
    retrieval_bench_run's --noise SIGMA,DROPOUT,LABEL_ERROR ("" = none)."""
    cmd = [binary, "--scene", spec, "--method", method, "--seed", str(seed), "--budget", str(budget),
           "--time-limit", str(time_limit)] + ([] if execute else ["--no-execute"]) + (["--noise", noise] if noise else [])
    # wait4 gives this child's own CPU time (the runs are side by side: no process-wide counter will do).
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stdout = proc.stdout.read()  # one JSON line; stderr holds at most a usage line
    stderr = proc.stderr.read()
    proc.stdout.close()
    proc.stderr.close()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    row = None
    if proc.returncode == 0:
        try:
            row = json.loads(stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            row = None
    if row is None:
        tail = (stderr.strip().splitlines() or ["no output"])[-1]
        row = {c: 0 for c in tables.COLUMNS}
        row.update(scene=spec, method=method, seed=seed, failure_reason="crashed",
                   message=f"retrieval_bench_run exit {proc.returncode}: {tail}")
    row["budget"], row["time_limit"] = budget, time_limit
    row["cpu_time"] = round(usage.ru_utime + usage.ru_stime, 3)
    return {k: row.get(k, "") for k in tables.COLUMNS}


def done_runs(csv_path):
    """(scene, method) of the rows already in runs.csv (resume skips them). Rows of runs whose
    process crashed (the tool's failure, e.g. a binary replaced by a rebuild mid-run, not the
    method's) are dropped from the file first, so that they run again."""
    if not os.path.exists(csv_path):
        return set()
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    kept = [r for r in rows if r["failure_reason"] != "crashed"]
    if len(kept) < len(rows):
        tables.write_runs(csv_path, kept)
    return {(r["scene"], r["method"]) for r in kept}


def run_all(jobs, csv_path, workers, run, methods):
    """Runs `jobs` ((spec, seed, method) triples) with `run`, `workers` at a time, appending each
    finished row to csv_path (header first when the file is new)."""
    progress = Progress(len(jobs), methods)
    lock = threading.Lock()
    new = not os.path.exists(csv_path)
    with open(csv_path, "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=tables.COLUMNS)
        if new:
            writer.writeheader()
            f.flush()

        def one(job):
            row = run(*job)
            with lock:
                writer.writerow(row)
                f.flush()
            progress.finished(row)

        with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
            for future in [pool.submit(one, j) for j in jobs]:
                future.result()
    return progress
