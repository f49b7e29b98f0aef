# report.figures' plotting and page writing (run by the stage with Debian's /usr/bin/python3 and
# python3-matplotlib; the stage writes this script and its input list into the report folder, so a
# user can edit the plots and run it again: python3 figures.py figures_input.json).
# Reads the recorded tables of the evaluation, agglomeration and prediction stages and the renders,
# draws the paper's Figs. 7-10 and Table I, and writes report.html beside them. Figures that show
# timings go under timings/ (they differ from run to run, as timings do).
import csv
import html
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Fixed metadata: the same tables give the same bytes.
PNG = {"metadata": {"Software": None}, "dpi": 110}
CATEGORY_COLOURS = {"Place": "#28aa3c", "Hang": "#f08c14", "Fill": "#1e6ee6", "Sit": "#d22828", "Ride": "#963cc8"}
# The paper's numbers (Ruiz & Mayol-Cuevas): Fig. 7 and Sec. IV-A.
PAPER_KEYPOINTS_BEFORE = 344000
PAPER_KEYPOINTS_1CM = 60000
PAPER_SINGLE_MS_84 = 644.0


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return None


def standard(p):
    """A run with the default kernel and normaliser (the ones timed against each other)."""
    return p.get("kernel", "authors") != "paper" and p.get("normaliser", "kept") == "kept"


def save(fig, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    fig.savefig(path, **PNG)
    plt.close(fig)


def fig7(inputs, out):
    """Keypoints before and after agglomeration per cell size, ms per test point above the bars."""
    rows = []
    for a in inputs["agglomerations"]:
        for s in a["summaries"]:
            with open(s["file"]) as f:
                d = json.load(f)
            rows.append((d["cell_size"], d["keypoints_before"], d["keypoints_kept"], d["centroids"], d["pairs"]))
    if not rows:
        return None
    rows.sort()
    # Per cell size, the time of the agglomerated run with the most pairs, the default kernel and normaliser.
    ms, best = {}, {}
    for p in inputs["predictions"]:
        if (standard(p) and p["mode"] == "agglomerated" and p["cell_size"] is not None
                and p["ms_per_test_point"] is not None):
            cell = round(p["cell_size"], 6)
            if p["pairs"] > best.get(cell, -1):
                best[cell] = p["pairs"]
                ms[cell] = p["ms_per_test_point"]
    labels = ["all (%d pairs)" % rows[0][4]] + ["%.2g cm" % (100 * r[0]) for r in rows]
    kept = [rows[0][1]] + [r[2] for r in rows]
    centroids = [None] + [r[3] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    x = range(len(labels))
    bars = ax.bar([i - 0.2 for i in x], kept, width=0.4, color="#4c72b0", label="keypoints")
    ax.bar([i + 0.2 for i in x][1:], centroids[1:], width=0.4, color="#dd8452", label="centroids")
    for i, b in enumerate(bars):
        if i == 0:
            single = [p["ms_per_test_point"] for p in inputs["predictions"] if p["mode"] == "single"]
            text = ("%.1f ms (one by one)" % single[0]) if single and single[0] is not None else ""
        else:
            v = ms.get(round(rows[i - 1][0], 6))
            text = "%.1f ms" % v if v is not None else ""
        ax.text(b.get_x() + b.get_width() / 2, b.get_height(), text, ha="center", va="bottom", fontsize=8)
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels)
    ax.set_ylabel("count")
    ax.set_title("Fig. 7: descriptor size per cell size (paper: %dK keypoints, %dK at 1 cm)"
                 % (PAPER_KEYPOINTS_BEFORE // 1000, PAPER_KEYPOINTS_1CM // 1000), fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(out, "timings", "fig7.png")
    save(fig, path)
    return {"file": "timings/fig7.png", "title": "Fig. 7: descriptor size and prediction time",
            "caption": "Keypoints of every trained pair (left) and kept by agglomeration, with the centroids searched, "
                       "per cell size; above the bars, milliseconds per test point of the agglomerated prediction at "
                       "that cell size (left: the single baseline, one pair after another). Timings are this run's."}


def fig8(inputs, out):
    """ms per test point against the number of pairs, agglomerated and one by one."""
    points = {"single": []}  # and "agglomerated <cell size>" for each cell size
    for p in inputs["predictions"]:
        if p["ms_per_test_point"] is None or not standard(p):
            continue
        if p["mode"] == "single":
            points["single"].append((p["pairs"], p["ms_per_test_point"], p["tag"]))
        elif p["cell_size"] is not None:
            points.setdefault("%.2g cm" % (100 * p["cell_size"]), []).append(
                (p["pairs"], p["ms_per_test_point"], p["tag"]))
    if not any(points.values()):
        return None
    # A single run's time per pair gives the one-by-one time of its first k pairs for every k.
    for p in inputs["predictions"]:
        per_pair = p.get("seconds_per_pair")
        if p["mode"] == "single" and per_pair and p.get("test_points"):
            total = 0.0
            points["single"] = [q for q in points["single"] if q[2] != p["tag"]]
            for k, pair in enumerate(sorted(per_pair), start=1):
                total += per_pair[pair]
                points["single"].append((k, 1e3 * total / p["test_points"], p["tag"]))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    greens = ["#28aa3c", "#7cc47f", "#0b6623"]
    for k, mode in enumerate(sorted(m for m in points if m != "single")):
        pts = sorted(points[mode])
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=greens[k % 3],
                label="agglomerated descriptor, %s cells" % mode)
    if points["single"]:
        pts = sorted(points["single"])
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="#1e6ee6", markersize=3,
                label="one pair after another")
    ax.plot([1, 84], [PAPER_SINGLE_MS_84 / 84, PAPER_SINGLE_MS_84], "--", color="#1e6ee6", alpha=0.45,
            label="paper, one after another (644 ms at 84, linear)")
    ax.set_xlabel("affordance-object pairs predicted")
    ax.set_ylabel("ms per test point")
    ax.set_yscale("log")
    ax.set_title("Fig. 8: prediction time against the number of pairs", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(out, "timings", "fig8.png"))
    return {"file": "timings/fig8.png", "title": "Fig. 8: prediction time against the number of pairs",
            "caption": "Milliseconds per test point of every agglomerated prediction stage of the run, by how many "
                       "pairs it predicts at once, and of the single baseline for its first k pairs one after another "
                       "(from its time per pair); the paper's "
                       "one-by-one time (644 ms for 84 pairs, on its machine) dashed. Timings are this run's."}


def fig9(evaluation, out):
    rows = read_csv(os.path.join(evaluation["dir"], "fig9.csv"))
    if not rows:
        return None
    runs = [k[len("precision_"):] for k in rows[0] if k.startswith("precision_")]
    rows = [r for r in rows if any(number(r["precision_" + run]) is not None for run in runs)]
    if not rows:
        return None
    rows.sort(key=lambda r: (r["category"], r["pair"]))
    height = max(3.0, 0.16 * len(rows) * max(1, len(runs)) / 2 + 1.2)
    fig, ax = plt.subplots(figsize=(7.5, height))
    bar = 0.8 / len(runs)
    cmap = plt.get_cmap("tab10")
    for j, run in enumerate(runs):
        ys = [i + j * bar for i in range(len(rows))]
        vals = [number(r["precision_" + run]) or 0 for r in rows]
        tag, _, cell = run.rpartition("_")
        label = "%s (%.2g cm)" % (tag, 100 * float(cell)) if number(cell) is not None else run
        ax.barh(ys, vals, height=bar, color=cmap(j % 10), label=label)
    ax.set_yticks([i + 0.4 - bar / 2 for i in range(len(rows))])
    ax.set_yticklabels([r["pair"] for r in rows], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(0, 1)
    ax.set_xlabel("precision against the single baseline")
    ax.set_title("Fig. 9: precision per pair (%s)" % evaluation["tag"], fontsize=9)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.08 - 0.6 / height), ncol=min(3, len(runs)))
    fig.tight_layout()
    name = "fig9_%s.png" % evaluation["tag"]
    save(fig, os.path.join(out, name))
    return {"file": name, "title": "Fig. 9: precision per pair",
            "caption": "Per affordance-object pair with predictions: the share of the agglomerated descriptor's "
                       "predictions that the single baseline also makes at the same test point, per run (cell size "
                       "in the run's name). Pairs with no predictions in any run are left out."}


def fig10(evaluation, out):
    rows = read_csv(os.path.join(evaluation["dir"], "roc.csv"))
    if not rows:
        return None
    runs = []
    for r in rows:
        if r["run"] not in runs:
            runs.append(r["run"])
    threshold = evaluation["threshold"]
    cols = min(3, len(runs))
    nrows = (len(runs) + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.6 * nrows), squeeze=False)
    for k, run in enumerate(runs):
        ax = axes[k // cols][k % cols]
        for category in sorted({r["category"] for r in rows if r["run"] == run}):
            pts = [r for r in rows if r["run"] == run and r["category"] == category]
            xs = [number(p["recall"]) for p in pts]
            ys = [number(p["precision"]) for p in pts]
            keep = [(x, y) for x, y in zip(xs, ys) if x is not None and y is not None]
            if not keep:
                continue
            colour = CATEGORY_COLOURS.get(category, "black")
            ax.plot([p[0] for p in keep], [p[1] for p in keep], "--" if category == "all" else "-",
                    color="black" if category == "all" else colour, label=category, linewidth=1.2)
            at = [p for p in pts if abs(float(p["threshold"]) - threshold) < 1e-6]
            if at and number(at[0]["recall"]) is not None and number(at[0]["precision"]) is not None:
                ax.plot(number(at[0]["recall"]), number(at[0]["precision"]), "o",
                        color="black" if category == "all" else colour, markersize=5)
        ax.set_xlim(0, 1.02)
        ax.set_ylim(0, 1.02)
        ax.set_xlabel("recall (valid predictions found)", fontsize=8)
        ax.set_ylabel("oracle precision", fontsize=8)
        ax.set_title(run, fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    for k in range(len(runs), nrows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("Fig. 10's role: the oracle's ROC over the threshold (dots: threshold %.2f)" % threshold,
                 fontsize=10)
    fig.tight_layout()
    name = "fig10_%s.png" % evaluation["tag"]
    save(fig, os.path.join(out, name))
    return {"file": name, "title": "Oracle ROC (the role of the paper's Fig. 10)",
            "caption": "For each run that wrote scores below its threshold: the geometric oracle's precision against "
                       "recall (the share of the valid predictions among all scored rows that a threshold keeps) as "
                       "the threshold moves, per category; the dots mark the evaluation's threshold (%.2f)." % threshold}


def markdown_tables_to_html(text):
    """The evaluation's table_1.md: headings, paragraphs and pipe tables."""
    out, table = [], []

    def flush():
        if not table:
            return
        out.append("<table>")
        for i, row in enumerate(table):
            if set(row.replace("|", "").strip()) <= set("-: "):
                continue
            cells = [c.strip() for c in row.strip().strip("|").split("|")]
            tag = "th" if i == 0 else "td"
            out.append("<tr>" + "".join("<%s>%s</%s>" % (tag, html.escape(c), tag) for c in cells) + "</tr>")
        out.append("</table>")
        table.clear()

    for line in text.splitlines():
        if line.startswith("|"):
            table.append(line)
            continue
        flush()
        if line.startswith("## "):
            out.append("<h3>%s</h3>" % html.escape(line[3:]))
        elif line.startswith("# "):
            out.append("<h3>%s</h3>" % html.escape(line[2:]))
        elif line.strip():
            out.append("<p>%s</p>" % html.escape(line))
    flush()
    return "\n".join(out)


def relative(path, inputs):
    return os.path.relpath(path, inputs["link_dir"])


def fidelity_html(evaluation):
    """The oracle's precision per category and the afforded places reached, per run, and per
    furniture model (the evaluation's summary.json)."""
    path = os.path.join(evaluation["dir"], "summary.json")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        summary = json.load(f)
    parts = ["<h2>Fidelity (%s, the oracle at %.2f)</h2>" % (html.escape(evaluation["tag"]),
                                                            summary.get("threshold", 0.7)),
             "<table><tr><th>run</th><th>category</th><th>valid / judged</th><th>precision</th>"
             "<th>places reached / afforded</th></tr>"]
    for tag, run in sorted(summary.get("runs", {}).items()):
        oracle, places = run.get("oracle", {}), run.get("surface_recall", {})
        for cat in sorted(set(oracle) | set(places)):
            if cat == "all":
                continue
            o, p = oracle.get(cat, {}), places.get(cat, {})
            prec = o.get("precision")
            parts.append("<tr><td>%s</td><td>%s</td><td>%s / %s</td><td>%s</td><td>%s / %s</td></tr>"
                         % (html.escape(tag), html.escape(cat), o.get("valid", 0), o.get("predictions", 0),
                            "%.3f" % prec if prec is not None else "-", p.get("reached", 0), p.get("afforded", 0)))
        above = run.get("place_above_floor", {})
        if above.get("predictions"):
            parts.append("<tr><td>%s</td><td>Place above the floor</td><td>%s / %s</td><td>%.3f</td><td></td></tr>"
                         % (html.escape(tag), above["valid"], above["predictions"], above["precision"]))
    parts.append("</table>")
    for tag, run in sorted(summary.get("runs", {}).items()):
        by_model = run.get("by_model", {})
        if not by_model:
            continue
        parts.append("<details><summary>%s: per furniture model</summary><table><tr><th>model</th><th>category</th>"
                     "<th>places reached / afforded</th><th>valid / landed</th></tr>" % html.escape(tag))
        for model, cats in sorted(by_model.items()):
            for cat, t in sorted(cats.items()):
                parts.append("<tr><td>%s</td><td>%s</td><td>%s / %s</td><td>%s / %s</td></tr>"
                             % (html.escape(model), html.escape(cat), t["reached"], t["places"], t["valid"],
                                t["predictions"]))
        parts.append("</table></details>")
    return parts


def audit_html(audit, inputs):
    """A gallery of the oracle's sampled verdicts, grouped by category and verdict."""
    meta = audit["audit"]
    parts = ["<h2>Oracle audit (%s: %s)</h2>" % (html.escape(audit["tag"]), html.escape(meta["run"])),
             "<p>A seeded sample of %d judged predictions per category and verdict (of the counts shown), "
             "rendered for a person to check: green, the oracle accepts it; red, it does not.</p>" % meta["per_group"]]
    groups = {}
    for image in meta["images"]:
        landed = bool(image.get("lands_on"))  # sampled apart: most predictions are on the floor
        groups.setdefault((image["category"], image["reason"], landed), []).append(image)
    for (category, reason, landed), images in sorted(groups.items()):
        parts.append("<h3>%s: %s%s (%d judged)</h3><div class='gallery'>"
                     % (html.escape(category), html.escape(reason), ", landed on a place of the ground truth"
                        if landed else "", images[0]["of"]))
        for image in images:
            caption = "%s, %s, test point %s, score %.3f; %s" % (image["pair"], image["scene"], image["test_point"],
                                                                image["score"], image["measures"])
            parts.append("<figure><img src='%s' alt='%s'><figcaption>%s</figcaption></figure>"
                         % (html.escape(relative(image["file"], inputs)), html.escape(category + " " + reason),
                            html.escape(caption)))
        parts.append("</div>")
    return parts


def write_html(inputs, figures, out):
    run = {}
    if os.path.exists(inputs["run"]):
        with open(inputs["run"]) as f:
            run = json.load(f)
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Affordance report</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
             "img{max-width:100%;border:1px solid #ccc}figure{margin:1.5em 0}figcaption{font-size:0.9em;color:#333}"
             "table{border-collapse:collapse;font-size:0.85em;margin:0.5em 0}td,th{border:1px solid #bbb;"
             "padding:2px 6px}pre{background:#f4f4f4;padding:0.6em;overflow-x:auto;font-size:0.8em}"
             ".gallery{display:flex;flex-wrap:wrap;gap:8px}.gallery figure{width:48%;margin:0.3em 0}</style>",
             "</head><body>",
             "<h1>One-shot multiple-affordance detection: report</h1>",
             "<p>Run folder <code>%s</code>, config <code>%s</code>, git revision <code>%s</code>.</p>"
             % (html.escape(inputs["run_dir"]), html.escape(str(run.get("config_file"))),
                html.escape(str(run.get("git_revision"))))]
    parts.append("<h2>Figures</h2>")
    for fig in figures:
        parts.append("<figure><img src='%s' alt='%s'><figcaption><b>%s.</b> %s</figcaption></figure>"
                     % (html.escape(fig["file"]), html.escape(fig["title"]), html.escape(fig["title"]),
                        html.escape(fig["caption"])))
    for evaluation in inputs["evaluations"]:
        table = os.path.join(evaluation["dir"], "table_1.md")
        if os.path.exists(table):
            parts.append("<h2>Table I (%s)</h2>" % html.escape(evaluation["tag"]))
            with open(table) as f:
                parts.append(markdown_tables_to_html(f.read()))
    for evaluation in inputs["evaluations"]:
        parts.extend(fidelity_html(evaluation))
    for audit in inputs.get("audits", []):
        parts.extend(audit_html(audit, inputs))
    renders = [(s, img) for s in inputs["scene_renders"] for img in s["images"]]
    if renders:
        parts.append("<h2>Scenes</h2><div class='gallery'>")
        for scene, img in renders:
            parts.append("<figure><img src='%s' alt='%s'><figcaption>%s</figcaption></figure>"
                         % (html.escape(relative(img["file"], inputs)), html.escape(scene["scene"] + " " + img["view"]),
                            html.escape(img["caption"])))
        parts.append("</div>")
    for p in inputs["pair_renders"]:
        parts.append("<h2>Training pairs (%s)</h2>" % html.escape(p["tag"]))
        if p.get("montage"):
            parts.append("<figure><img src='%s' alt='montage'><figcaption>Every trained pair's Interaction Tensor "
                         "(paper Figs. 2-3): objects at the training pose, the query in green, IBS points by weight, "
                         "keypoints with provenance vectors in red.</figcaption></figure>"
                         % html.escape(relative(p["montage"], inputs)))
    parts.append("<h2>Provenance</h2><table>")
    parts.append("<tr><th>command</th><td>%s</td></tr>" % html.escape(str(run.get("command"))))
    parts.append("<tr><th>started</th><td>%s</td></tr>" % html.escape(str(run.get("started"))))
    parts.append("<tr><th>threads</th><td>%s</td></tr>" % html.escape(str(run.get("threads"))))
    for name, version in sorted(run.get("libraries", {}).items()):
        parts.append("<tr><th>%s</th><td>%s</td></tr>" % (html.escape(name), html.escape(str(version))))
    parts.append("</table><h3>Stage timings (seconds, stages before this report)</h3><table>"
                 "<tr><th>stage</th><th>type</th><th>status</th><th>seconds</th></tr>")
    for s in run.get("stages", []):
        if s.get("status"):
            parts.append("<tr><td>%s</td><td>%s</td><td>%s</td><td>%.1f</td></tr>"
                         % tuple(html.escape(str(v)) if i < 3 else v for i, v in
                                 enumerate((s["tag"], s["type"], s["status"], float(s.get("seconds", 0))))))
    parts.append("</table><h3>Resolved config</h3><pre>%s</pre>"
                 % html.escape(json.dumps(run.get("resolved_config"), indent=2)))
    # Lets a headless browser (and a reader) see whether every image loaded.
    parts.append("<script>window.addEventListener('load',function(){var i=document.images,b=0;"
                 "for(var k=0;k<i.length;k++)if(!i[k].complete||i[k].naturalWidth==0)b++;"
                 "document.body.setAttribute('data-images',b==0?'ok':b+' broken');});</script>")
    parts.append("</body></html>\n")
    with open(os.path.join(out, "report.html"), "w") as f:
        f.write("\n".join(parts))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: figures.py FIGURES_INPUT.json")
    with open(sys.argv[1]) as f:
        inputs = json.load(f)
    out = inputs["report_dir"]
    figures = []
    for make in (fig7, fig8):
        f = make(inputs, out)
        if f:
            figures.append(f)
    for evaluation in inputs["evaluations"]:
        for make in (fig9, fig10):
            f = make(evaluation, out)
            if f:
                figures.append(f)
    write_html(inputs, figures, out)
    with open(os.path.join(out, "figures.json"), "w") as f:
        json.dump(figures, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    main()
