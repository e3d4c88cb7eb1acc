"""The bench's plots (matplotlib, headless): success per method, time box plots, viewpoint and attempt
histograms, objects moved against the oracle. One PNG each into the output folder."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)

PLOTS = ["success.png", "time_boxplot.png", "viewpoints_hist.png", "attempts_hist.png", "objects_vs_oracle.png"]


def _methods(rows):
    order = []
    for r in rows:
        if r["method"] != "oracle" and r["method"] not in order:
            order.append(r["method"])
    return order


def _ok(rows, method):
    return [r for r in rows if r["method"] == method and int(r["plan_success"])]


def write_plots(rows, summary, out_dir):
    methods = _methods(rows)
    x = range(len(methods))
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.bar([i - 0.2 for i in x], [100 * summary[m]["plan_success_rate"] for m in methods], 0.4, label="plan found (paper)")
    ax.bar([i + 0.2 for i in x], [100 * summary[m]["success_rate"] for m in methods], 0.4, label="executed (ours)")
    ax.set_xticks(list(x), methods, rotation=30, ha="right")
    ax.set_ylabel("success rate %")
    ax.set_ylim(0, 100)
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out_dir}/success.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 4))
    ax.boxplot([[float(r["time"]) for r in _ok(rows, m)] or [0.0] for m in methods])
    ax.set_xticks([i + 1 for i in x], methods, rotation=30, ha="right")
    ax.set_ylabel("planning time s (runs that found a plan)")
    fig.tight_layout()
    fig.savefig(f"{out_dir}/time_boxplot.png", dpi=100)
    plt.close(fig)

    for key, name in (("viewpoints", "viewpoints_hist.png"), ("attempts", "attempts_hist.png")):
        fig, ax = plt.subplots(figsize=(9, 4))
        values = [[int(r[key]) for r in _ok(rows, m)] for m in methods]
        top = max([max(v) for v in values if v] + [1])
        ax.hist(values, bins=range(0, top + 2), label=methods, align="left")
        ax.set_xlabel(f"#{key} (runs that found a plan)")
        ax.set_ylabel("runs")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(f"{out_dir}/{name}", dpi=100)
        plt.close(fig)

    oracle = {r["scene"]: int(r["objects_moved"]) for r in rows if r["method"] == "oracle" and int(r["plan_success"])}
    fig, ax = plt.subplots(figsize=(6, 5))
    for m in methods:
        pairs = [(oracle[r["scene"]], int(r["objects_moved"])) for r in _ok(rows, m) if r["scene"] in oracle]
        if pairs:
            ax.scatter([p[0] for p in pairs], [p[1] for p in pairs], label=m, alpha=0.5, s=18)
    top = max(list(oracle.values()) + [1]) + 2
    ax.plot([0, top], [0, top], "k--", linewidth=0.8, label="= oracle")
    ax.set_xlabel("oracle's fewest objects moved")
    ax.set_ylabel("objects moved")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{out_dir}/objects_vs_oracle.png", dpi=100)
    plt.close(fig)
