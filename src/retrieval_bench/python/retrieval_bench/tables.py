"""runs.csv -> summary.json and tables.md (laid out like the paper's Tables I and II, its figures beside ours).

Means and population standard deviations are over the runs that found a plan (the paper's success),
as the paper's; `success_rate` is ours, stricter: the plan executed in the simulator with the target
held out of the cabinet and no collision. Rates are fractions, times seconds, distances centimetres.
"""
import csv
import json
import math
import statistics

from . import paper

COLUMNS = ["scene", "method", "seed", "objects", "cabinet_width", "cabinet_depth", "plan_success", "success",
           "failure_reason", "time", "planner_time", "total_time", "viewpoints", "ias_views", "sas_views",
           "fas_views", "sas_uncovered", "fas_uncovered", "needed_unknown_at_plan", "view_log", "attempts", "objects_moved", "relocation_distance_cm", "coverage", "route_fallbacks",
           "max_rss_mb", "cpu_time", "budget", "time_limit", "message"]
SUMMARY_KEYS = ["n", "success_rate", "plan_success_rate", "time_mean", "time_sd", "time_median", "viewpoints_mean",
                "viewpoints_sd", "attempts_mean", "attempts_sd", "objects_moved_mean", "relocation_distance_cm_mean",
                "oracle_objects_ratio"]


def read_runs(paths):
    """The rows of one or more runs.csv files, one per (scene, method): the first seen wins."""
    rows, seen = [], set()
    for path in paths:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                key = (row["scene"], row["method"])
                if key not in seen:
                    seen.add(key)
                    rows.append(row)
    return rows


def write_runs(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow(row)


def mean_sd(values):
    """(mean, population sd), or (None, None) for no values."""
    if not values:
        return None, None
    return statistics.fmean(values), statistics.pstdev(values)


def _num(row, key):
    return float(row[key])


def summarize(rows):
    """method -> the SUMMARY_KEYS statistics (None where no run found a plan)."""
    oracle = {r["scene"]: int(r["objects_moved"]) for r in rows
              if r["method"] == "oracle" and int(r["plan_success"]) and int(r["objects_moved"]) > 0}
    out = {}
    for method in sorted({r["method"] for r in rows}):
        mine = [r for r in rows if r["method"] == method]
        ok = [r for r in mine if int(r["plan_success"])]
        time = [_num(r, "time") for r in ok]
        views = [_num(r, "viewpoints") for r in ok]
        attempts = [_num(r, "attempts") for r in ok]
        ratios = [int(r["objects_moved"]) / oracle[r["scene"]] for r in ok if r["scene"] in oracle]
        s = {
            "n": len(mine),
            "success_rate": sum(int(r["success"]) for r in mine) / len(mine),
            "plan_success_rate": len(ok) / len(mine),
            "time_median": statistics.median(time) if time else None,
            "objects_moved_mean": mean_sd([_num(r, "objects_moved") for r in ok])[0],
            "relocation_distance_cm_mean": mean_sd([_num(r, "relocation_distance_cm") for r in ok])[0],
            "oracle_objects_ratio": statistics.fmean(ratios) if ratios else None,
        }
        s["time_mean"], s["time_sd"] = mean_sd(time)
        s["viewpoints_mean"], s["viewpoints_sd"] = mean_sd(views)
        s["attempts_mean"], s["attempts_sd"] = mean_sd(attempts)
        out[method] = {k: s[k] for k in SUMMARY_KEYS}
    return out


def write_summary(path, summary):
    with open(path, "w") as f:
        json.dump(summary, f, indent=2, sort_keys=True)
        f.write("\n")


def _pm(mean, sd, digits=2):
    if mean is None:
        return "–"
    return f"{mean:.{digits}f} ± {sd:.{digits}f}"


def _paper_pm(pair):
    return f"{pair[0]:.2f} ± {pair[1]:.2f}"


def _extra(rows, method):
    """Per method: planner-call time, total time, distance sd, failures (not in summary.json)."""
    mine = [r for r in rows if r["method"] == method]
    ok = [r for r in mine if int(r["plan_success"])]
    reasons = {}
    for r in mine:
        if not int(r["success"]) and r["failure_reason"]:
            reasons[r["failure_reason"]] = reasons.get(r["failure_reason"], 0) + 1
    return {
        "planner": mean_sd([_num(r, "planner_time") for r in ok]),
        "total": mean_sd([_num(r, "total_time") for r in mine]),
        "moved": mean_sd([_num(r, "objects_moved") for r in ok]),
        "distance": mean_sd([_num(r, "relocation_distance_cm") for r in ok]),
        "failures": ", ".join(f"{k} {v}" for k, v in sorted(reasons.items(), key=lambda kv: -kv[1])) or "–",
    }


def tables_markdown(rows, summary, header_lines=()):
    """Tables I and II as the paper lays them out; the paper's figure in brackets after ours."""
    lines = list(header_lines)
    scenes = len({r["scene"] for r in rows})
    lines += [f"{scenes} scenes. SR = plan found (the paper's success); exec = ours, executed in the simulator "
              "(target held out of the cabinet, no collision). Means ± population sd over the runs that found a plan. "
              "time = planning time (everything the robot computes but captures and arm motion); planner = the "
              "planner calls alone; total = the whole session's wall clock, mean over all runs. "
              "Paper's figures in brackets.", ""]
    lines += ["Table I: sensing, all with OR-MCTS", "",
              "| method | SR % | exec % | time s | #viewpoints | #attempts | planner s | total s | failures |",
              "|---|---|---|---|---|---|---|---|---|"]
    for method, label, p in paper.TABLE_I:
        s = summary.get(method)
        if s is None:
            continue
        e = _extra(rows, method)
        lines.append(f"| {label} | {100 * s['plan_success_rate']:.0f} ({p['sr']}) | {100 * s['success_rate']:.0f} | "
                     f"{_pm(s['time_mean'], s['time_sd'])} ({_paper_pm(p['time'])}) | "
                     f"{_pm(s['viewpoints_mean'], s['viewpoints_sd'])} ({_paper_pm(p['views'])}) | "
                     f"{_pm(s['attempts_mean'], s['attempts_sd'])} ({_paper_pm(p['attempts'])}) | "
                     f"{_pm(*e['planner'])} | {_pm(*e['total'], 1)} | {e['failures']} |")
    lines += ["", "Table II: planning, all with MAS", "",
              "| method | SR % | exec % | time s | #attempts | #objects moved | relocation cm | moved / oracle | failures |",
              "|---|---|---|---|---|---|---|---|---|"]
    for method, label, p in paper.TABLE_II:
        s = summary.get(method)
        if s is None:
            continue
        e = _extra(rows, method)
        ratio = "–" if s["oracle_objects_ratio"] is None else f"{s['oracle_objects_ratio']:.2f}"
        lines.append(f"| {label} | {100 * s['plan_success_rate']:.0f} ({p['sr']}) | {100 * s['success_rate']:.0f} | "
                     f"{_pm(s['time_mean'], s['time_sd'])} ({_paper_pm(p['time'])}) | "
                     f"{_pm(s['attempts_mean'], s['attempts_sd'])} ({_paper_pm(p['attempts'])}) | "
                     f"{_pm(*e['moved'])} ({_paper_pm(p['moved'])}) | "
                     f"{_pm(*e['distance'], 1)} ({_paper_pm(p['distance'])}) | {ratio} | {e['failures']} |")
    lines += stage_views_markdown(rows)
    if "oracle" in summary:
        s = summary["oracle"]
        e = _extra(rows, "oracle")
        lines += ["", f"Oracle (fewest moves on the true scene, our lower bound): plans {100 * s['plan_success_rate']:.0f} % "
                  f"of the scenes, {_pm(*e['moved'])} objects moved, {_pm(*e['distance'], 1)} cm."]
    return "\n".join(lines) + "\n"


def stage_views_markdown(rows):
    """Where each sensing variant's views go (runs that found a plan): views per stage, and per SAS
    and FAS view the cells of V_target and the pick volumes it observed; the needed cells still
    unobserved at the last planner call. Rows from before these columns existed are left out."""
    lines = ["", "Views by stage (runs that found a plan; gain = cells of V_target and the pick volumes a view "
             "observed; left = such cells unobserved at the last planner call)", "",
             "| method | runs | IAS | SAS | SAS gain/view | FAS | FAS gain/view | left |", "|---|---|---|---|---|---|---|---|"]
    shown = 0
    for method, label, _ in paper.TABLE_I:
        ok = [r for r in rows if r["method"] == method and int(r["plan_success"]) and r.get("sas_uncovered") not in (None, "")]
        if not ok:
            continue
        shown += 1

        def total(key):
            return sum(_num(r, key) for r in ok)

        def gain(uncovered, views):
            return "–" if total(views) == 0 else f"{total(uncovered) / total(views):.0f}"

        lines.append(f"| {label} | {len(ok)} | {total('ias_views') / len(ok):.2f} | {total('sas_views') / len(ok):.2f} | "
                     f"{gain('sas_uncovered', 'sas_views')} | {total('fas_views') / len(ok):.2f} | "
                     f"{gain('fas_uncovered', 'fas_views')} | {total('needed_unknown_at_plan') / len(ok):.1f} |")
    return lines if shown else []


def result_line(summary):
    """The one RESULT line of the run (success rates as fractions, -1 for a method not run)."""
    def rate(method, key="plan_success_rate"):
        s = summary.get(method)
        return -1.0 if s is None else s[key]

    def val(method, key):
        s = summary.get(method)
        v = None if s is None else s[key]
        return -1.0 if v is None or (isinstance(v, float) and math.isnan(v)) else v

    parts = [f"mas_sr={rate('mas/or_mcts'):.3f}", f"mas_exec_sr={rate('mas/or_mcts', 'success_rate'):.3f}",
             f"mas_time={val('mas/or_mcts', 'time_mean'):.3f}", f"mas_views={val('mas/or_mcts', 'viewpoints_mean'):.3f}",
             f"mas_attempts={val('mas/or_mcts', 'attempts_mean'):.3f}"]
    for method in ("ias_fas/or_mcts", "ias_sas/or_mcts", "dias/or_mcts", "ias/or_mcts", "mas/ss_mcts", "mas/tsad",
                   "mas/wtl"):
        name = method.split("/")[0] if method.endswith("or_mcts") else method.split("/")[1]
        parts.append(f"{name}_sr={rate(method):.3f}")
    parts.append(f"mas_oracle_ratio={val('mas/or_mcts', 'oracle_objects_ratio'):.3f}")
    return "RESULT " + " ".join(parts)


def scale_markdown(rows):
    """Scale and cost: how a run's time and memory grow with the number of objects and the cabinet's
    floor area (every method but the oracle), from the runs.csv columns objects, cabinet_* and max_rss_mb."""
    runs = [r for r in rows if r["method"] != "oracle"]
    if not runs:
        return ""
    lines = ["", "Scale and cost (all methods but the oracle; time over the runs that found a plan, total, CPU "
             "(the run's process, user + system) and memory over all runs; max RSS is the run's process)", "",
             "| objects | runs | SR % | time s | total s | CPU s | max RSS MB (mean / max) |", "|---|---|---|---|---|---|---|"]

    def row(label, group):
        ok = [r for r in group if int(r["plan_success"])]
        t = mean_sd([_num(r, "time") for r in ok])
        total = mean_sd([_num(r, "total_time") for r in group])
        cpu = mean_sd([float(r.get("cpu_time") or 0.0) for r in group])
        rss = [_num(r, "max_rss_mb") for r in group]
        return (f"| {label} | {len(group)} | {100 * len(ok) / len(group):.0f} | {_pm(*t)} | {_pm(*total, 1)} | "
                f"{_pm(*cpu, 1)} | {statistics.fmean(rss):.0f} / {max(rss):.0f} |")

    for n in sorted({int(r["objects"]) for r in runs}):
        lines.append(row(str(n), [r for r in runs if int(r["objects"]) == n]))
    lines += ["", "| cabinet floor m² | runs | SR % | time s | total s | CPU s | max RSS MB (mean / max) |",
              "|---|---|---|---|---|---|---|"]
    area = lambda r: _num(r, "cabinet_width") * _num(r, "cabinet_depth")  # noqa: E731
    edges = [0.0, 0.5, 0.7, 0.9, 1.1, 99.0]
    for lo, hi in zip(edges, edges[1:]):
        group = [r for r in runs if lo <= area(r) < hi]
        if group:
            lines.append(row(f"{lo:.1f}–{hi:.1f}" if hi < 99 else f"≥ {lo:.1f}", group))
    return "\n".join(lines) + "\n"
