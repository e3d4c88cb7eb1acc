#!/usr/bin/env python3
"""The bench front on real runs (retrieval_bench_run, in-process sessions): a 3-scene run produces
every output file; a second start resumes (runs only what runs.csv lacks, keeps its rows); two
shards merged equal the single run. Two cheap methods keep it to a few minutes."""
import csv
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

HERE = pathlib.Path(__file__).resolve().parent
BENCH = HERE.parent / "scripts" / "bench"
# One planner call each and no FAS, on easy-style scenes: short runs whose decisions no wall-clock
# budget cuts, even on a loaded machine (a run that hits a budget may decide differently when run
# again; on paper-style scenes f_orp's own budget cut some at load 8).
METHODS = "ias/or_mcts,dias/or_mcts"
COMMON = ["--seed", "1", "--style", "easy", "--methods", METHODS, "--budget", "30", "--time-limit", "300"]
# What a run decides (its times are wall clock and differ between runs).
DECIDED = ["plan_success", "success", "failure_reason", "viewpoints", "ias_views", "sas_views", "fas_views",
           "attempts", "objects_moved", "relocation_distance_cm"]


def bench(*args):
    env = dict(os.environ, PYTHONPATH=str(HERE.parent / "python") + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, str(BENCH), *args], capture_output=True, text=True, env=env, check=False)


def runner_binary():
    sys.path.insert(0, str(HERE.parent / "python"))
    from retrieval_bench import runner
    return runner.find_binary()


def rows(folder):
    with open(pathlib.Path(folder) / "runs.csv", newline="") as f:
        return list(csv.DictReader(f))


def decided(table):
    return {(r["scene"], r["method"]): [r[k] for k in DECIDED] for r in table}


class BenchRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.single = pathlib.Path(cls.tmp.name) / "single"
        # Two scenes first, then three: the second start must resume.
        cls.first = bench("--n", "2", "--out", str(cls.single), "--jobs", "2", *COMMON)
        cls.first_rows = rows(cls.single) if (cls.single / "runs.csv").exists() else []
        # A run whose process crashed (the tool's failure, not the method's) is run again on resume.
        if cls.first_rows:
            lines = (cls.single / "runs.csv").read_text().splitlines()
            header = lines[0].split(",")
            last = next(csv.reader([lines[-1]]))
            last[header.index("failure_reason")] = "crashed"
            with open(cls.single / "runs.csv", "w", newline="") as f:
                f.write("\n".join(lines[:-1]) + "\n")
                csv.writer(f).writerow(last)
        cls.second = bench("--n", "3", "--out", str(cls.single), "--jobs", "2", *COMMON)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_a_run_produces_every_output(self):
        self.assertEqual(self.first.returncode, 0, self.first.stderr[-2000:])
        self.assertEqual(self.second.returncode, 0, self.second.stderr[-2000:])
        for name in ["runs.csv", "summary.json", "tables.md", "success.png", "time_boxplot.png",
                     "viewpoints_hist.png", "attempts_hist.png", "objects_vs_oracle.png"]:
            path = self.single / name
            self.assertTrue(path.is_file() and path.stat().st_size > 0, name)
        table = rows(self.single)
        self.assertEqual(sorted((r["scene"], r["method"]) for r in table),
                         sorted((f"gen:easy:{size}:{seed}", m) for seed, size in ((1, "small"), (2, "large"), (3, "small"))
                                for m in METHODS.split(",")))
        for r in table:
            self.assertNotEqual(r["failure_reason"], "crashed", r["message"])
            self.assertEqual(r["budget"], "30.0")
        summary = json.loads((self.single / "summary.json").read_text())
        self.assertEqual(sorted(summary), sorted(METHODS.split(",")))
        self.assertEqual(summary["dias/or_mcts"]["n"], 3)
        self.assertIn("Table I", (self.single / "tables.md").read_text())
        self.assertIn("RESULT mas_sr=", self.second.stdout)
        self.assertIn("[3/3]", self.second.stderr, "progress lines")
        self.assertIn("ETA", self.second.stderr)

    def test_resume_runs_only_what_is_missing(self):
        self.assertIn("4 runs to do (0 already", self.first.stderr)
        self.assertIn("3 runs to do (3 already", self.second.stderr, "the third scene's two runs and the crashed one")
        table = rows(self.single)
        self.assertEqual(table[:3], self.first_rows[:3], "the first start's rows are kept as they were")
        self.assertEqual(len(table), 6)
        self.assertNotIn("crashed", [r["failure_reason"] for r in table])

    def test_shards_merged_equal_the_single_run(self):
        shards = [pathlib.Path(self.tmp.name) / f"shard{i}" for i in range(2)]
        for i, folder in enumerate(shards):
            r = bench("--n", "3", "--out", str(folder), "--shard", f"{i}/2", *COMMON)
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertEqual({r["scene"] for r in rows(shards[0])}, {"gen:easy:small:1", "gen:easy:small:3"})
        self.assertEqual({r["scene"] for r in rows(shards[1])}, {"gen:easy:large:2"})
        merged = pathlib.Path(self.tmp.name) / "merged"
        m = bench("merge", "--out", str(merged), *map(str, shards))
        self.assertEqual(m.returncode, 0, m.stderr[-2000:])
        self.assertEqual(decided(rows(merged)), decided(rows(self.single)))
        # The summaries agree in everything but the wall-clock times.
        for method in METHODS.split(","):
            a = json.loads((merged / "summary.json").read_text())[method]
            b = json.loads((self.single / "summary.json").read_text())[method]
            self.assertEqual({k: v for k, v in a.items() if not k.startswith("time_")},
                             {k: v for k, v in b.items() if not k.startswith("time_")}, method)

    def test_a_scale_sweep_runs_each_count_of_objects(self):
        out = pathlib.Path(self.tmp.name) / "sweep"
        r = bench("--n", "1", "--objects", "5,7", "--methods", "ias/or_mcts", "--no-execute", "--out", str(out))
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        table = rows(out)
        self.assertEqual(sorted((row["scene"], row["objects"]) for row in table),
                         [("gen:paper:small:1:5", "5"), ("gen:paper:small:1:7", "7")])
        scale = (out / "tables.md").read_text().split("| objects |")[1]
        self.assertIn("\n| 5 | 1 |", scale)
        self.assertIn("\n| 7 | 1 |", scale)

    def test_bad_arguments_are_refused_with_the_reason(self):
        r = bench("--n", "1", "--shard", "2/2", "--out", str(pathlib.Path(self.tmp.name) / "bad"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--shard must be i/n", r.stderr)
        r = bench("--n", "1", "--methods", "mas/astar", "--out", str(pathlib.Path(self.tmp.name) / "bad2"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("astar", r.stderr)
        r = bench("--n", "1", "--noise", "0.5,0,0", "--out", str(pathlib.Path(self.tmp.name) / "bad3"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("depth_sigma must be in [0, 0.1] m", r.stderr)
        r = bench("--n", "1", "--objects", "1-3", "--out", str(pathlib.Path(self.tmp.name) / "bad4"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--objects must be counts from 2 to 16", r.stderr)
        r = bench("--n", "1", "--objects", "6", "--style", "easy", "--out", str(pathlib.Path(self.tmp.name) / "bad5"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--objects is for generated paper- and authors-style scenes", r.stderr)
        # The run binary checks a scene spec's count itself.
        for spec, why in (("gen:paper:small:1:40", "objects must be from 2 to 16"),
                          ("gen:easy:small:1:6", "a count of objects is for the paper and authors styles"),
                          ("gen:paper:small:1:x", "objects must be a non-negative integer")):
            r = subprocess.run([str(runner_binary()), "--scene", spec, "--method", "mas/or_mcts", "--check"],
                               capture_output=True, text=True, check=False)
            self.assertNotEqual(r.returncode, 0, spec)
            self.assertIn(why, r.stderr, spec)


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("retrieval_bench", "test_bench_run", BenchRun)
