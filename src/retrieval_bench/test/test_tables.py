#!/usr/bin/env python3
"""The tables builder on a tiny hand-made runs.csv: known means, population sds, medians, rates,
oracle ratios, and the paper's figures beside ours in tables.md."""
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "python"))
from retrieval_bench import tables  # noqa: E402

CSV = """scene,method,seed,objects,cabinet_width,cabinet_depth,plan_success,success,failure_reason,time,planner_time,total_time,viewpoints,ias_views,sas_views,fas_views,sas_uncovered,fas_uncovered,needed_unknown_at_plan,view_log,attempts,objects_moved,relocation_distance_cm,coverage,route_fallbacks,max_rss_mb,cpu_time,budget,time_limit,message
gen:easy:small:1,mas/or_mcts,1,7,0.9,0.6,1,1,,2.0,1.0,10,4,1,3,0,3000,0,0,ias:0/0 sas:2900/3100 sas:50/60 sas:50/55,1,2,40,0.5,0,100,1.5,30,120,ok
gen:easy:large:2,mas/or_mcts,2,8,1.1,0.8,1,0,execution_failed,4.0,3.0,20,6,1,4,1,400,20,5,ias:0/0 sas:300/500 sas:60/200 sas:30/120 sas:10/80 fas:20/70,2,3,60,0.6,1,110,1.5,30,120,"planned, execution failed: x"
gen:easy:small:3,mas/or_mcts,3,7,0.9,0.6,0,0,scene_exhausted,9.0,5.0,30,9,1,4,4,100,0,40,sas:100/900,3,0,0,0.7,0,120,1.5,30,120,no
gen:easy:small:1,oracle,1,7,0.9,0.6,1,1,,0.5,0.5,1,0,0,0,0,0,0,0,,0,1,30,0,0,90,1.5,30,120,
gen:easy:large:2,oracle,2,8,1.1,0.8,1,1,,0.5,0.5,1,0,0,0,0,0,0,0,,0,2,50,0,0,90,1.5,30,120,
gen:easy:small:3,oracle,3,7,0.9,0.6,1,1,,0.5,0.5,1,0,0,0,0,0,0,0,,0,1,20,0,0,90,1.5,30,120,
gen:easy:small:1,mas/or_mcts,1,7,0.9,0.6,0,0,duplicate,0,0,0,0,0,0,0,0,0,0,,0,0,0,0,0,0,1.5,30,120,a repeated row is ignored
"""


class Tables(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.csv = os.path.join(self.dir.name, "runs.csv")
        with open(self.csv, "w") as f:
            f.write(CSV)
        self.rows = tables.read_runs([self.csv])
        self.summary = tables.summarize(self.rows)

    def tearDown(self):
        self.dir.cleanup()

    def test_rows_are_unique_per_scene_and_method(self):
        self.assertEqual(len(self.rows), 6)
        self.assertNotIn("duplicate", [r["failure_reason"] for r in self.rows])

    def test_known_means_and_population_sds(self):
        s = self.summary["mas/or_mcts"]
        self.assertEqual(sorted(s), sorted(tables.SUMMARY_KEYS))
        self.assertEqual(s["n"], 3)
        self.assertAlmostEqual(s["success_rate"], 1 / 3)
        self.assertAlmostEqual(s["plan_success_rate"], 2 / 3)
        # Over the two runs that found a plan: times 2 and 4, views 4 and 6, attempts 1 and 2.
        self.assertAlmostEqual(s["time_mean"], 3.0)
        self.assertAlmostEqual(s["time_sd"], 1.0)
        self.assertAlmostEqual(s["time_median"], 3.0)
        self.assertAlmostEqual(s["viewpoints_mean"], 5.0)
        self.assertAlmostEqual(s["viewpoints_sd"], 1.0)
        self.assertAlmostEqual(s["attempts_mean"], 1.5)
        self.assertAlmostEqual(s["attempts_sd"], 0.5)
        self.assertAlmostEqual(s["objects_moved_mean"], 2.5)
        self.assertAlmostEqual(s["relocation_distance_cm_mean"], 50.0)
        # 2 / 1 on scene 1 and 3 / 2 on scene 2.
        self.assertAlmostEqual(s["oracle_objects_ratio"], (2.0 + 1.5) / 2)

    def test_no_plan_gives_null_statistics(self):
        rows = [r for r in self.rows if r["plan_success"] == "0"]
        s = tables.summarize(rows)["mas/or_mcts"]
        self.assertEqual(s["plan_success_rate"], 0.0)
        self.assertIsNone(s["time_mean"])
        self.assertIsNone(s["oracle_objects_ratio"])

    def test_tables_show_ours_beside_the_papers(self):
        md = tables.tables_markdown(self.rows, self.summary)
        self.assertIn("| MAS (IAS + SAS + FAS) | 67 (95) | 33 | 3.00 ± 1.00 (10.20 ± 9.71) | 5.00 ± 1.00 (3.71 ± 0.93)", md)
        self.assertIn("| OR-MCTS | 67 (95) | 33 |", md)
        self.assertIn("2.50 ± 0.50 (3.83 ± 0.95)", md)
        self.assertIn("execution_failed 1", md)
        self.assertNotIn("IAS + FAS", md)  # a method not run has no row

    def test_result_line(self):
        line = tables.result_line(self.summary)
        self.assertTrue(line.startswith("RESULT mas_sr=0.667 mas_exec_sr=0.333 mas_time=3.000"), line)
        self.assertIn("ias_fas_sr=-1.000", line)
        self.assertIn("mas_oracle_ratio=1.750", line)

    def test_scale_section_groups_by_objects_and_floor_area(self):
        md = tables.scale_markdown(self.rows)
        # 7 objects: scenes 1 (plan, 2 s, 10 s total) and 3 (no plan, 30 s total); the oracle left out.
        self.assertIn("| 7 | 2 | 50 | 2.00 ± 0.00 | 20.0 ± 10.0 | 1.5 ± 0.0 | 110 / 120 |", md)
        self.assertIn("| 8 | 1 | 100 | 4.00 ± 0.00 | 20.0 ± 0.0 | 1.5 ± 0.0 | 110 / 110 |", md)
        self.assertIn("| 0.5–0.7 | 2 |", md)  # 0.9 x 0.6 = 0.54 m²
        self.assertIn("| 0.7–0.9 | 1 |", md)  # 1.1 x 0.8 = 0.88 m²

    def test_views_by_stage(self):
        md = "\n".join(tables.stage_views_markdown(self.rows))
        # MAS runs that found a plan (scenes 1 and 2): IAS 1 + 1, SAS 3 + 4 views uncovering 3000 +
        # 400 cells, FAS 0 + 1 view uncovering 20, 0 and 5 cells left: 486 a SAS view, 20 a FAS one.
        self.assertIn("| MAS (IAS + SAS + FAS) | 2 | 1.00 | 3.50 | 486 | 0.50 | 20 | 2.5 |", md)
        older = [{k: v for k, v in r.items() if k != "sas_uncovered"} for r in self.rows]
        self.assertEqual(tables.stage_views_markdown(older), [])  # rows from before the columns: no table

    def test_write_and_read_back(self):
        out = io.StringIO()
        path = os.path.join(self.dir.name, "again.csv")
        tables.write_runs(path, self.rows)
        self.assertEqual(tables.read_runs([path]), self.rows)
        out.close()


if __name__ == "__main__":
    import rosunit
    rosunit.unitrun("retrieval_bench", "test_tables", Tables)
