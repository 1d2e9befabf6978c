"""Tables, Pareto fronts, plots, the settings recommender and the report of the accuracy-against-time
benchmark (issue 6). Plain Python (numpy, csv, matplotlib): it runs under python3 as well as under
pvpython, needs no ParaView, and is what `scripts/bench.sh --recommend` calls.

The measuring driver is accuracy_vs_time.py (pvpython). It writes, into one output directory:

- points.csv: one row per measured point of every sweep, columns POINT_COLUMNS;
- scaling.csv: the cost-scaling table (volume resampled 1x, 2x, 4x per axis), SCALING_COLUMNS;
- storage.csv: bundle bytes per precision and compression beside the volume's bytes, STORAGE_COLUMNS;
- meta.json: machine, date, commit, load average, mode, notes;

and this module turns them into accuracy-vs-time.md with plots.

    python3 Testing/Benchmarks/accuracy_report.py --recommend --psnr 35 --frame-ms 30 [--table points.csv]
    python3 Testing/Benchmarks/accuracy_report.py --check OUTDIR      # report well formed?
    python3 Testing/Benchmarks/accuracy_report.py --self-test         # recommender on a synthetic table
    python3 Testing/Benchmarks/accuracy_report.py --report OUTDIR --doc X.md --images DIR
"""
import argparse
import csv
import json
import math
import os
import sys


def _views():
    """Python/proxyimages_views.py (OpenImageIO image files), imported on first use."""
    here = os.path.dirname(os.path.abspath(__file__))
    path = os.path.join(here, "..", "..", "Python")
    if path not in sys.path:
        sys.path.insert(0, path)
    import proxyimages_views
    return proxyimages_views

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.abspath(os.path.join(HERE, "..", ".."))
DEFAULT_TABLE = os.path.join(SOURCE, "Documentation", "accuracy-vs-time", "points.csv")

# Every point of every sweep. Settings first, then costs, then accuracy.
POINT_COLUMNS = [
    "dataset", "stage", "image_size", "intervals", "spacing", "clusters", "training_images",
    "angle_deg", "synthesis", "precision", "compression", "effects", "variant",
    "generation_s", "fit_s", "frame_ms", "io_s", "proxy_bytes",
    "psnr_db", "ssd", "depth_corr", "psnr_vs_paraview_db", "accuracy_of",
]
SETTING_COLUMNS = POINT_COLUMNS[:13]
NUMERIC_COLUMNS = ["image_size", "intervals", "clusters", "training_images", "angle_deg",
                   "generation_s", "fit_s", "frame_ms", "io_s", "proxy_bytes", "psnr_db", "ssd",
                   "depth_corr", "psnr_vs_paraview_db"]
SCALING_COLUMNS = ["dataset", "factor", "dims", "voxels", "volume_bytes", "image_size",
                   "generation_s", "proxy_frame_ms", "paraview_frame_ms", "proxy_bytes"]
STORAGE_COLUMNS = ["dataset", "volume_dims", "volume_type", "volume_bytes", "image_size",
                   "intervals", "layers", "precision", "compression", "proxy_bytes",
                   "proxy_over_volume", "psnr_db"]
STAGES = ["generation", "rotation", "storage", "effects", "colour model"]
# Settings chosen at the proxies' own camera: their psnr_db is the shown (or rebuilt) image against
# ground truth. Rotation is not a setting but how far the user turns: the recommender reports, per
# synthesis mode, up to which measured angle both budgets hold. Effects change the image on purpose.
RECOMMEND_STAGES = ["generation", "storage", "colour model", "intervals"]  # intervals: stage_intervals.py
FRONT_STAGES = ["generation", "rotation", "storage", "colour model"]  # rotation: angles > 0 only
PLOT_PSNR_CAP = 60.0  # plots clip PSNR here: exact points (99 dB in the tables) would flatten the rest

PSNR_CAP = 99.0  # identical images: PSNR is infinite; tables store this cap so that CSVs hold no inf


# A points.csv row's defaults ("-1" in a numeric column: not applicable).
ROW_DEFAULTS = dict(dataset="", stage="", image_size=0, intervals=0, spacing="-", clusters=0,
                    training_images=0, angle_deg=0.0, synthesis="none", precision="Float",
                    compression="None", effects="none", variant="", generation_s=0.0, fit_s=0.0,
                    frame_ms=0.0, io_s=0.0, proxy_bytes=0.0, psnr_db=0.0, ssd=0.0, depth_corr=-1.0,
                    psnr_vs_paraview_db=-1.0, accuracy_of="")


def point_row(**kw):
    """A points.csv row: ROW_DEFAULTS updated by kw, the numeric columns as floats; ValueError
    for a non-finite one (CSV cells hold no NaN or inf)."""
    r = dict(ROW_DEFAULTS)
    r.update(kw)
    for k in NUMERIC_COLUMNS:
        r[k] = float(r[k])
        if not math.isfinite(r[k]):
            raise ValueError("%s %s: %s is %r" % (r["dataset"], r["stage"], k, r[k]))
    return r


def fmt(v, digits=4):
    if isinstance(v, float):
        if math.isnan(v) or math.isinf(v):
            raise ValueError("non-finite value %r in a table" % v)
        return ("%%.%dg" % digits) % v
    return str(v)


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([fmt(r[c], 6) if isinstance(r[c], float) else r[c] for c in columns])


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in list(r.items()):
            if k in NUMERIC_COLUMNS or k in ("factor", "voxels", "volume_bytes", "proxy_frame_ms",
                                             "paraview_frame_ms", "proxy_over_volume", "layers"):
                try:
                    r[k] = float(v)
                except (TypeError, ValueError):
                    pass
    return rows


# ---------------------------------------------------------------------------------------------
# Pareto fronts and the recommender

def pareto_front(rows, cost, quality="psnr_db"):
    """Rows not dominated in (lower cost, higher quality), sorted by cost."""
    ordered = sorted(rows, key=lambda r: (cost(r), -r[quality]))
    front, best = [], -float("inf")
    for r in ordered:
        if r[quality] > best:
            front.append(r)
            best = r[quality]
    return front


def total_cost(r):
    """Cheapness order of the recommender: bytes to keep, then the one-off seconds (generation + fit),
    then the frame time. Settings that meet both budgets are ranked by this tuple."""
    return (r["proxy_bytes"], r["generation_s"] + r["fit_s"], r["frame_ms"])


def recommend(rows, psnr, frame_ms, dataset=None, stages=RECOMMEND_STAGES):
    """{dataset: [rows meeting PSNR >= psnr and frame <= frame_ms, cheapest first]}."""
    out = {}
    for r in rows:
        if dataset and r["dataset"] != dataset:
            continue
        if stages and r["stage"] not in stages:
            continue
        if r["psnr_db"] >= psnr and r["frame_ms"] <= frame_ms:
            out.setdefault(r["dataset"], []).append(r)
    for k in out:
        out[k].sort(key=total_cost)
    return out


def rotation_reach(rows, psnr, frame_ms, dataset=None):
    """{dataset: {synthesis: largest measured angle such that every measured angle up to it meets
    both budgets (None if not even 0 does)}}."""
    out = {}
    for r in rows:
        if r["stage"] != "rotation" or (dataset and r["dataset"] != dataset):
            continue
        out.setdefault(r["dataset"], {}).setdefault(r["synthesis"], []).append(r)
    reach = {}
    for ds, modes in out.items():
        reach[ds] = {}
        for mode, rs in modes.items():
            best = None
            for r in sorted(rs, key=lambda r: r["angle_deg"]):
                if r["psnr_db"] >= psnr and r["frame_ms"] <= frame_ms:
                    best = r["angle_deg"]
                else:
                    break
            reach[ds][mode] = best
    return reach


TURNED_STAGE = "turned views"  # Testing/Benchmarks/stage_turned_views.py


def recommend_set(rows, psnr, dataset=None):
    """Camera sets (stage 'turned views', one `variant` per set and setting) whose PSNR meets
    `psnr` at every measured angle: {dataset: [(variant, worst PSNR, bytes, median frame ms,
    views), ...] cheapest first (proxy bytes of the whole set, then frame time)}."""
    sets = {}
    for r in rows:
        if r["stage"] != TURNED_STAGE or (dataset and r["dataset"] != dataset):
            continue
        sets.setdefault((r["dataset"], r["variant"]), []).append(r)
    out = {}
    for (ds, variant), rs in sets.items():
        worst = min(r["psnr_db"] for r in rs)
        if worst < psnr:
            continue
        frames = sorted(r["frame_ms"] for r in rs)
        out.setdefault(ds, []).append((variant, worst, max(r["proxy_bytes"] for r in rs),
                                       frames[len(frames) // 2], len(rs)))
    for ds in out:
        out[ds].sort(key=lambda t: (t[2], t[3]))
    return out


def print_set_recommendation(rows, psnr, dataset=None, stream=sys.stdout):
    """'Cheapest set meeting `psnr` dB anywhere on the ring' (every measured angle)."""
    if not any(r["stage"] == TURNED_STAGE for r in rows):
        return {}
    found = recommend_set(rows, psnr, dataset)
    print("\nCheapest camera set with PSNR >= %g dB at every measured angle (stage '%s'; "
          "cheapest = fewest bytes of the whole set, then frame time):" % (psnr, TURNED_STAGE),
          file=stream)
    datasets = sorted({r["dataset"] for r in rows if r["stage"] == TURNED_STAGE and
                       (not dataset or r["dataset"] == dataset)})
    for ds in datasets:
        cands = found.get(ds, [])
        if not cands:
            rs = [r for r in rows if r["stage"] == TURNED_STAGE and r["dataset"] == ds]
            worst = {}
            for r in rs:
                worst[r["variant"]] = min(worst.get(r["variant"], 1e9), r["psnr_db"])
            best = max(worst.items(), key=lambda kv: kv[1])
            print("  %s: no measured set meets it; best worst-angle PSNR %.1f dB (%s)"
                  % (ds, best[1], best[0]), file=stream)
            continue
        v, worst, nbytes, fm, n = cands[0]
        print("  %s: -> %s: worst %.1f dB over %d angles, %.2f MiB, %.1f ms/frame (median)"
              % (ds, v, worst, n, nbytes / 2.0 ** 20, fm), file=stream)
    return found


def describe(r):
    parts = ["%s %dpx" % (r["stage"], r["image_size"]), "L=%d %s" % (r["intervals"], r["spacing"])]
    if r["stage"] == "colour model":
        parts.append("K=%d, %d training image%s" % (r["clusters"], r["training_images"],
                                                     "" if r["training_images"] == 1 else "s"))
    if r["stage"] == "rotation":
        parts.append("%g deg %s synthesis" % (r["angle_deg"], r["synthesis"]))
    if r["stage"] == "storage":
        parts.append("%s/%s" % (r["precision"], r["compression"]))
    if r["effects"] not in ("", "none"):
        parts.append("effects: %s" % r["effects"])
    if r.get("variant"):
        parts.append(r["variant"])
    return ", ".join(parts)


def print_recommendation(rows, psnr, frame_ms, dataset=None, top=3, stream=sys.stdout):
    found = recommend(rows, psnr, frame_ms, dataset=dataset)
    reach = rotation_reach(rows, psnr, frame_ms, dataset=dataset)
    datasets = sorted({r["dataset"] for r in rows if not dataset or r["dataset"] == dataset})
    print("Cheapest measured settings with PSNR >= %g dB and frame time <= %g ms at the proxies' "
          "camera (cheapest = fewest proxy bytes, then generation + fit seconds, then frame time):"
          % (psnr, frame_ms), file=stream)

    def line(mark, r):
        print("  %s %s\n      %.1f dB, %.1f ms/frame, %.2f MiB, generation %.2f s, fit %.2f s" % (
            mark, describe(r), r["psnr_db"], r["frame_ms"], r["proxy_bytes"] / 2.0 ** 20,
            r["generation_s"], r["fit_s"]), file=stream)

    for ds in datasets:
        cands = found.get(ds, [])
        print("\n%s:" % ds, file=stream)
        if not cands:
            near = [r for r in rows if r["dataset"] == ds and r["stage"] in RECOMMEND_STAGES]
            print("  nothing measured meets both budgets.", file=stream)
            if near:
                best_q = max(near, key=lambda r: r["psnr_db"])
                fastest = min(near, key=lambda r: r["frame_ms"])
                print("  most accurate measured: %.1f dB at %.1f ms (%s)" % (
                    best_q["psnr_db"], best_q["frame_ms"], describe(best_q)), file=stream)
                print("  fastest measured:       %.1f dB at %.1f ms (%s)" % (
                    fastest["psnr_db"], fastest["frame_ms"], describe(fastest)), file=stream)
        for i, r in enumerate(cands[:top]):
            line("->" if i == 0 else "  ", r)
        # Each sweep varies its own settings with the others fixed: its cheapest point that meets both.
        per_stage = [(st, [r for r in cands if r["stage"] == st]) for st in RECOMMEND_STAGES]
        per_stage = [(st, c[0]) for st, c in per_stage if c]
        if len(per_stage) > 1:
            print("  cheapest per sweep:", file=stream)
            for st, r in per_stage:
                line("  %-12s" % st, r)
        for mode, angle in sorted(reach.get(ds, {}).items()):
            if angle is None:
                print("  turning the view, %s synthesis: misses a budget already at 0 deg" % mode, file=stream)
            else:
                print("  turning the view, %s synthesis: meets both up to %g deg (measured steps)"
                      % (mode, angle), file=stream)
    return found


def self_test():
    """The recommender on a small synthetic table with a known answer."""
    base = dict(spacing="Uniform", clusters=0, training_images=0, angle_deg=0.0, synthesis="none",
                precision="Float", compression="None", effects="none", fit_s=0.0, io_s=0.0,
                ssd=0.0, depth_corr=1.0, psnr_vs_paraview_db=45.0, accuracy_of="synthetic")

    def row(ds, stage, size, L, gen, frame, nbytes, psnr, **kw):
        r = dict(base, dataset=ds, stage=stage, image_size=size, intervals=L, generation_s=gen,
                 frame_ms=frame, proxy_bytes=float(nbytes), psnr_db=psnr)
        r.update(kw)
        return r

    rows = [
        row("A", "generation", 256, 4, 0.1, 10.0, 1e6, 30.0),  # too inaccurate
        row("A", "generation", 256, 16, 0.2, 12.0, 3e6, 38.0),  # meets: the answer (fewest bytes)
        row("A", "storage", 256, 16, 0.2, 11.0, 3e6, 39.0),  # same bytes and seconds, faster frame
        row("A", "generation", 512, 16, 0.8, 25.0, 12e6, 41.0),  # meets, more bytes
        row("A", "generation", 1024, 32, 4.0, 80.0, 90e6, 45.0),  # too slow
        row("A", "effects", 256, 16, 0.2, 5.0, 1e5, 50.0),  # not a recommending stage
        row("A", "rotation", 256, 16, 0.2, 12.0, 3e6, 99.0, angle_deg=0.0, synthesis="volumetric"),
        row("A", "rotation", 256, 16, 0.2, 12.0, 3e6, 37.0, angle_deg=15.0, synthesis="volumetric"),
        row("A", "rotation", 256, 16, 0.2, 12.0, 3e6, 34.0, angle_deg=30.0, synthesis="volumetric"),
        row("A", "rotation", 256, 16, 0.2, 12.0, 3e6, 36.0, angle_deg=45.0, synthesis="volumetric"),
        row("A", "rotation", 256, 16, 0.2, 2.0, 3e6, 99.0, angle_deg=0.0, synthesis="layers"),
        row("A", "rotation", 256, 16, 0.2, 2.0, 3e6, 30.0, angle_deg=15.0, synthesis="layers"),
        row("B", "generation", 256, 8, 0.1, 40.0, 2e6, 40.0),  # too slow: B has no answer
        row("B", "generation", 256, 16, 0.1, 20.0, 2e6, 34.9),  # too inaccurate (edge)
        row("B", "rotation", 256, 16, 0.1, 40.0, 2e6, 99.0, angle_deg=0.0, synthesis="layers"),
    ]
    found = recommend(rows, 35.0, 30.0)
    assert set(found) == {"A"}, found
    best = found["A"][0]
    # Ties on bytes and seconds break on frame time: the storage point first.
    assert [(r["stage"], r["image_size"]) for r in found["A"]] == [
        ("storage", 256), ("generation", 256), ("generation", 512)], found["A"]
    # Boundaries are inclusive; nothing meets an impossible budget.
    assert [r["intervals"] for r in recommend(rows, 45.0, 80.0)["A"]] == [32]
    assert recommend(rows, 60.0, 1000.0) == {}
    # Rotation: volumetric meets both up to 15 deg (30 fails, so 45 does not count), layers only at 0.
    reach = rotation_reach(rows, 35.0, 30.0)
    assert reach["A"] == {"volumetric": 15.0, "layers": 0.0}, reach
    assert reach["B"] == {"layers": None}, reach
    # Pareto front in frame time: dominated points are left out.
    front = pareto_front([r for r in rows if r["dataset"] == "A" and r["stage"] in RECOMMEND_STAGES],
                         cost=lambda r: r["frame_ms"])
    assert [r["psnr_db"] for r in front] == [30.0, 39.0, 41.0, 45.0], [r["psnr_db"] for r in front]
    import io
    s = io.StringIO()
    print_recommendation(rows, 35.0, 30.0, stream=s)
    text = s.getvalue()
    assert "-> storage 256px, L=16" in text and "nothing measured meets both budgets" in text, text
    assert "volumetric synthesis: meets both up to 15 deg" in text, text
    # Camera sets: the cheapest set whose every angle meets the budget.
    trows = [row("A", TURNED_STAGE, 64, 16, 0.0, f, b, p, angle_deg=a, variant=v)
             for v, b, f, ps in [("ring 6", 6e6, 10.0, [31.0, 29.0]), ("ring 12", 12e6, 12.0, [35.0, 33.0]),
                                 ("sphere 26", 26e6, 20.0, [40.0, 39.0])]
             for a, p in zip([15.0, 30.0], ps)]
    sets = recommend_set(trows, 30.0)
    assert [t[0] for t in sets["A"]] == ["ring 12", "sphere 26"], sets
    assert recommend_set(trows, 45.0) == {}
    s2 = io.StringIO()
    print_set_recommendation(trows, 30.0, stream=s2)
    assert "-> ring 12: worst 33.0 dB over 2 angles" in s2.getvalue(), s2.getvalue()
    print("recommender self-test: ok")
    print(text)


# ---------------------------------------------------------------------------------------------
# Checking a report (the smoke test)

def check_report(out, doc=None, images=None):
    """Raises AssertionError unless the output directory holds a well-formed report."""
    problems = []
    tables = {"points.csv": POINT_COLUMNS, "scaling.csv": SCALING_COLUMNS, "storage.csv": STORAGE_COLUMNS}
    for name, cols in tables.items():
        path = os.path.join(out, name)
        if not os.path.exists(path):
            problems.append("%s missing" % name)
            continue
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, [])
            body = list(reader)
        if header != cols:
            problems.append("%s columns %s != %s" % (name, header, cols))
        if not body:
            problems.append("%s has no rows" % name)
        for i, line in enumerate(body):
            if len(line) != len(cols):
                problems.append("%s row %d has %d cells" % (name, i, len(line)))
            for c, v in zip(cols, line):
                # An empty `variant` is a stage's default setting (point()'s default), not a gap.
                if v.strip().lower() in ("nan", "inf", "-inf", "") and not (c == "variant" and v == ""):
                    problems.append("%s row %d column %s is %r" % (name, i, c, v))
    if not problems:
        rows = read_csv(os.path.join(out, "points.csv"))
        stages = {r["stage"] for r in rows}
        for st in ["generation", "rotation", "storage", "effects"]:
            if st not in stages:
                problems.append("points.csv has no %s rows" % st)
        meta = json.load(open(os.path.join(out, "meta.json")))
        # Every stage must have rows: a note saying why one is missing is not a pass.
        if "colour model" not in stages:
            problems.append("no colour-model rows (%s)" % (meta.get("colour_model_note") or "no note"))
        datasets = {r.get("dataset") for r in rows}
        if "MNI152" not in datasets:
            problems.append("no MNI152 rows (the real data must be measured)")
        for k in ("machine", "date", "commit", "load_average"):
            if k not in meta:
                problems.append("meta.json lacks %s" % k)
    doc = doc or os.path.join(out, "accuracy-vs-time.md")
    images = images or os.path.join(out, "images")
    if not os.path.exists(doc):
        problems.append("%s missing" % doc)
    else:
        text = open(doc).read()
        for needle in ["# Accuracy against time", "| dataset", "Pareto", "Cost scaling", "Storage",
                       "Machine", "Commit", "load average"]:
            if needle not in text:
                problems.append("markdown lacks %r" % needle)
        for line in text.splitlines():
            if line.startswith("|") and ("nan" in line.lower().split("|") or " nan " in line.lower()):
                problems.append("markdown table has NaN: %s" % line)
        import re
        for link in re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text):
            p = os.path.join(os.path.dirname(doc), link)
            if not os.path.exists(p) or os.path.getsize(p) < 1000:
                problems.append("plot %s missing or empty" % p)
    for name in ["accuracy-pareto-time.png", "accuracy-pareto-bytes.png"]:
        p = os.path.join(images, name)
        if not os.path.exists(p) or os.path.getsize(p) < 1000:
            problems.append("plot %s missing" % p)
    if problems:
        raise AssertionError("report not well formed:\n  " + "\n  ".join(problems))
    print("report well formed: %s" % out)


# ---------------------------------------------------------------------------------------------
# Plots and markdown

STAGE_MARKERS = {"generation": "o", "rotation": "^", "storage": "s", "effects": "D", "colour model": "*"}


def front_points(rows, ds):
    """The points of the Pareto fronts: settings at the proxies' camera, and rotated views."""
    return [r for r in rows if r["dataset"] == ds and r["stage"] in FRONT_STAGES
            and not (r["stage"] == "rotation" and r["angle_deg"] == 0)]


def plot_fronts(rows, images, prefix="accuracy"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(images, exist_ok=True)
    datasets = sorted({r["dataset"] for r in rows})
    files = {}
    for key, cost, label, logx in [
            ("time", lambda r: r["frame_ms"], "frame time (ms, log)", True),
            ("bytes", lambda r: r["proxy_bytes"] / 2.0 ** 20, "proxy bytes (MiB, log)", True)]:
        fig, axes = plt.subplots(1, len(datasets), figsize=(5.2 * len(datasets), 4.2), squeeze=False)
        for ax, ds in zip(axes[0], datasets):
            pts = front_points(rows, ds)
            y = lambda r: min(r["psnr_db"], PLOT_PSNR_CAP)
            for st in FRONT_STAGES:
                sp = [r for r in pts if r["stage"] == st]
                if sp:
                    ax.scatter([max(cost(r), 1e-3) for r in sp], [y(r) for r in sp],
                               marker=STAGE_MARKERS[st], s=28, alpha=0.6,
                               label=st + (" (turned 15-60 deg)" if st == "rotation" else ""))
            front = pareto_front(pts, cost)
            if front:
                ax.step([max(cost(r), 1e-3) for r in front], [y(r) for r in front], where="post",
                        color="k", lw=1.2, label="Pareto front")
            ax.set_xscale("log" if logx else "linear")
            ax.set_xlabel(label)
            ax.set_ylabel("PSNR vs ground truth (dB, clipped at %g)" % PLOT_PSNR_CAP)
            ax.set_title(ds)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, loc="best")
        fig.suptitle("Error against %s: every measured point, and the Pareto front" % (
            "frame time" if key == "time" else "proxy bytes"))
        fig.tight_layout()
        path = os.path.join(images, "%s-pareto-%s.png" % (prefix, key))
        _views().write_figure(fig, path, dpi=90)
        plt.close(fig)
        files[key] = path
    return files


def md_table(header, rows):
    out = "| " + " | ".join(header) + " |\n|" + "|".join("---:" if i else "---" for i in range(len(header))) + "|\n"
    for r in rows:
        out += "| " + " | ".join(r) + " |\n"
    return out


def mib(b):
    return "%.2f" % (b / 2.0 ** 20)


def _mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs) if xs else float("nan")


def findings(rows, scaling, storage):
    """Short statements computed from the measured tables (nothing here is typed in by hand)."""
    out = []
    for ds in sorted({r["dataset"] for r in rows}):
        g = [r for r in rows if r["dataset"] == ds and r["stage"] == "generation"]
        if g:
            uni = [r for r in g if r["spacing"] == "Uniform"]
            eq = [r for r in g if r["spacing"] != "Uniform"]
            Ls = sorted({r["intervals"] for r in uni})
            p_of = lambda L: _mean(r["psnr_db"] for r in uni if r["intervals"] == L)
            if len(Ls) >= 2:
                adaptive = "; ".join(
                    "%s intervals average %+.1f dB against uniform ones at the same L" % (
                        sp, _mean(r["psnr_db"] for r in eq if r["spacing"] == sp) -
                        _mean(r["psnr_db"] for r in uni))
                    for sp in sorted({r["spacing"] for r in eq}))
                out.append("%s: rebuilding colour from the attenuation proxies gains %.1f dB from L = %d "
                           "(%.1f dB) to L = %d (%.1f dB) with uniform intervals%s."
                           % (ds, p_of(Ls[-1]) - p_of(Ls[0]), Ls[0], p_of(Ls[0]), Ls[-1], p_of(Ls[-1]),
                              "; " + adaptive if adaptive else ""))
        iv = [r for r in rows if r["dataset"] == ds and r["stage"] == "intervals"]
        if iv:
            # The adaptive-interval stage (stage_intervals.py): each setting against uniform, per L.
            gains = {}
            for r in iv:
                u = [x["psnr_db"] for x in iv if x["spacing"] == "Uniform" and x["intervals"] == r["intervals"]]
                if r["spacing"] != "Uniform" and u:
                    gains.setdefault("%s (%s)" % (r["spacing"], r["variant"]), []).append(
                        (int(r["intervals"]), r["psnr_db"] - u[0]))
            for variant, gl in sorted(gains.items()):
                out.append("%s: %s against uniform intervals (interval-centre rebuild, %d px): %s." % (
                    ds, variant, iv[0]["image_size"],
                    ", ".join("L = %d %+.1f dB" % (L, d) for L, d in sorted(gl))))
            pv = _mean(r["psnr_vs_paraview_db"] for r in g)
            out.append("%s: the generator's Reference against ParaView's own volume rendering: %.1f dB "
                       "(mean over the image sizes)." % (ds, pv))
        rot = [r for r in rows if r["dataset"] == ds and r["stage"] == "rotation" and r["angle_deg"] > 0]
        if rot:
            a0 = min(r["angle_deg"] for r in rot)
            lay = [r for r in rot if r["synthesis"] == "layers"]
            vol = [r for r in rot if r["synthesis"] == "volumetric"]
            pl = lambda rs, a: _mean(r["psnr_db"] for r in rs if r["angle_deg"] == a)
            a1 = max(r["angle_deg"] for r in rot)
            out.append("%s: turning the view costs most of the accuracy: at %g deg the shown image is "
                       "%.1f dB (layers) / %.1f dB (volumetric) from ground truth, at %g deg %.1f / %.1f dB; "
                       "volumetric synthesis costs %.1fx the layer frame time for %+.1f dB on average."
                       % (ds, a0, pl(lay, a0), pl(vol, a0), a1, pl(lay, a1), pl(vol, a1),
                          _mean(r["frame_ms"] for r in vol) / max(_mean(r["frame_ms"] for r in lay), 1e-9),
                          _mean(r["psnr_db"] for r in vol) - _mean(r["psnr_db"] for r in lay)))
        gen = [r for r in rows if r["dataset"] == ds and r["stage"] == "generation"]
        if gen:
            sizes = sorted({r["image_size"] for r in gen})
            out.append("%s: proxy frame time (default volumetric synthesis, camera turning) at %s px: %s ms."
                       % (ds, "/".join("%d" % x for x in sizes),
                          " / ".join("%.0f" % _mean(r["frame_ms"] for r in gen if r["image_size"] == x)
                                     for x in sizes)))
        cm = [r for r in rows if r["dataset"] == ds and r["stage"] == "colour model"]
        if cm:
            best = max(cm, key=lambda r: r["psnr_db"])
            worst = min(cm, key=lambda r: r["psnr_db"])
            out.append("%s: colour model at a held-out map: best K = %d with %d training image(s), %.1f dB "
                       "(fit %.2f s); worst K = %d with %d, %.1f dB." % (
                           ds, best["clusters"], best["training_images"], best["psnr_db"], best["fit_s"],
                           worst["clusters"], worst["training_images"], worst["psnr_db"]))
    for ds in sorted({r["dataset"] for r in storage}):
        st = [r for r in storage if r["dataset"] == ds]
        small = min(st, key=lambda r: r["proxy_bytes"])
        out.append("%s storage: the smallest bundle (%s/%s) is %.3f of the volume's bytes at %.1f dB." % (
            ds, small["precision"], small["compression"], small["proxy_over_volume"], small["psnr_db"]))
    for ds in sorted({r["dataset"] for r in scaling}):
        sr = sorted([r for r in scaling if r["dataset"] == ds], key=lambda r: r["factor"])
        if len(sr) >= 2:
            out.append("%s cost scaling, %dx per axis (%dx the voxels): proxy frame x%.2f, ParaView frame "
                       "x%.2f, generation x%.2f." % (
                           ds, sr[-1]["factor"], sr[-1]["voxels"] / sr[0]["voxels"],
                           sr[-1]["proxy_frame_ms"] / sr[0]["proxy_frame_ms"],
                           sr[-1]["paraview_frame_ms"] / sr[0]["paraview_frame_ms"],
                           sr[-1]["generation_s"] / max(sr[0]["generation_s"], 1e-9)))
    return out


PAPER_STORAGE_NOTE = ("The paper's own per-data-set numbers are not transcribed here (no copy of the figure "
                      "was at hand); what carries over is the comparison itself: proxies whose bytes do "
                      "not grow with the volume's, only with the image size, L and the layers.")


def write_markdown(out, doc, images, paper_storage_note=PAPER_STORAGE_NOTE):
    rows = read_csv(os.path.join(out, "points.csv"))
    scaling = read_csv(os.path.join(out, "scaling.csv"))
    storage = read_csv(os.path.join(out, "storage.csv"))
    meta = json.load(open(os.path.join(out, "meta.json")))
    plots = plot_fronts(rows, images)
    rel = lambda p: os.path.relpath(p, os.path.dirname(os.path.abspath(doc)))
    m = []
    m.append("# Accuracy against time\n\n")
    m.append("*Generated by `scripts/bench.sh%s` (Testing/Benchmarks/accuracy_vs_time.py and "
             "accuracy_report.py); do not edit by hand, re-run the tool.*\n\n"
             % (" --quick" if meta["mode"] == "quick" else ""))
    m.append("What accuracy costs in time and bytes: every setting below was measured in one run on "
             "one machine. Compare numbers within this page, not with other machines.\n\n")
    m.append("- Machine: %s\n- Date: %s\n- Commit: %s\n- Mode: %s (%s)\n- System load average "
             "(1, 5, 15 min) at the start %s and at the end %s: the machine is shared, so absolute "
             "times are noisy and ratios measured side by side are what to trust.\n- Wall time of the "
             "whole run: %.0f s\n" % (
                 meta["machine"], meta["date"], meta["commit"], meta["mode"], meta["mode_detail"],
                 meta["load_average"]["start"], meta["load_average"]["end"], meta["wall_s"]))
    m.append("\n## How each number is measured\n\n" + meta["method"] + "\n")
    m.append("- Settings other than the swept one stay at: L = 16 uniform, Float, no effects, the proxies' "
             "own camera, and the sweep's image size. Generation points are at the proxies' camera, where "
             "the depth is the ground truth's (correlation 1); `-1` in a numeric CSV column means \"not "
             "applicable\" (CSV cells hold no NaN).\n")
    if meta.get("notes"):
        m.append("\nNotes of this run:\n\n")
    for note in meta.get("notes", []):
        m.append("- " + note + "\n")

    m.append("\n## Recommend settings\n\n`scripts/bench.sh --recommend --psnr 35 --frame-ms 30` "
             "reads the measured table (points.csv; default the copy next to this page) and prints "
             "the cheapest settings meeting both budgets. On this table:\n\n```\n")
    import io
    s = io.StringIO()
    print_recommendation(rows, 35.0, 30.0, stream=s)
    m.append(s.getvalue().rstrip() + "\n```\n")
    slow = sorted(r["frame_ms"] for r in rows if r["stage"] in RECOMMEND_STAGES)
    if slow and slow[0] > 30.0:
        # Nothing this machine draws meets 30 ms (CPU rendering): show a budget it can meet too.
        budget = float("%.2g" % (2.0 * slow[len(slow) // 4]))
        m.append("\nEvery frame here is CPU-rendered (llvmpipe), so a 30 ms budget is out of reach at "
                 "these sizes. With `--psnr 35 --frame-ms %g` (twice the lower quartile of the "
                 "measured frame times):\n\n```\n" % budget)
        s = io.StringIO()
        print_recommendation(rows, 35.0, budget, stream=s)
        m.append(s.getvalue().rstrip() + "\n```\n")

    m.append("\n## Findings (computed from the tables below)\n\n")
    for f in findings(rows, scaling, storage):
        m.append("- " + f + "\n")
    m.append("\n## Pareto fronts\n\nEvery point of the generation, rotation, storage and colour-model "
             "sweeps (PSNR of the image a viewer gets against ground truth), with the front of points "
             "no other point beats in both error and cost.\n\n")
    m.append("![Pareto front of error against frame time](%s)\n\n" % rel(plots["time"]))
    m.append("![Pareto front of error against proxy bytes](%s)\n" % rel(plots["bytes"]))
    for ds in sorted({r["dataset"] for r in rows}):
        front = pareto_front(front_points(rows, ds), lambda r: r["frame_ms"])
        m.append("\nFront in frame time, %s:\n\n" % ds)
        m.append(md_table(["setting", "frame ms", "PSNR dB", "MiB"],
                          [[describe(r), "%.1f" % r["frame_ms"], "%.1f" % r["psnr_db"],
                            mib(r["proxy_bytes"])] for r in front]))

    def stage_table(stage, header, cells, title, blurb):
        st = [r for r in rows if r["stage"] == stage]
        m.append("\n## %s\n\n%s\n\n" % (title, blurb))
        if not st:
            m.append("(no points: %s)\n" % meta.get("colour_model_note", "not measured"))
            return
        m.append(md_table(["dataset"] + header, [[r["dataset"]] + cells(r) for r in st]))

    stage_table("generation", ["size", "L", "spacing", "generation s", "frame ms", "MiB",
                               "PSNR dB", "SSD", "Reference vs ParaView dB"],
                lambda r: ["%d" % r["image_size"], "%d" % r["intervals"], r["spacing"],
                           "%.3f" % r["generation_s"], "%.1f" % r["frame_ms"], mib(r["proxy_bytes"]),
                           "%.1f" % r["psnr_db"], "%.4g" % r["ssd"], "%.1f" % r["psnr_vs_paraview_db"]],
                "Image size and intervals (uniform against adaptive)",
                "PSNR and SSD here: the colour rebuilt from the attenuation proxies alone, one colour "
                "per interval (the transfer function at the interval's centre; sum over intervals of "
                "attenuation times colour), against the generator's Reference at the same camera and "
                "maps (ground truth). It is what L and the interval spacing decide. The last column is "
                "the Reference itself against ParaView's own volume rendering of the same view and "
                "size. Frame: the Proxy Image representation of these proxies at the same size, the "
                "camera turning by 1 degree per frame (so view synthesis reruns).")
    stage_table("rotation", ["size", "angle", "synthesis", "frame ms", "PSNR dB", "SSD", "depth corr"],
                lambda r: ["%d" % r["image_size"], "%g" % r["angle_deg"], r["synthesis"],
                           "%.1f" % r["frame_ms"], "%.1f" % r["psnr_db"], "%.4g" % r["ssd"],
                           "%.4f" % r["depth_corr"]],
                "Rotation: layer-based against volumetric synthesis",
                "Proxies made at one camera, shown at cameras rotated about the view up through the "
                "focal point. Ground truth: the generator run at the rotated camera. PSNR/SSD: the "
                "representation's Reference colouring (8-bit capture) against the ground truth's "
                "Reference; depth corr: Pearson correlation of the synthesized front depth with the "
                "ground truth's over the pixels both hit.")
    stage_table("storage", ["size", "precision", "compression", "bytes (MiB)", "write+read s", "frame ms",
                            "PSNR dB", "depth corr"],
                lambda r: ["%d" % r["image_size"], r["precision"], r["compression"], mib(r["proxy_bytes"]),
                           "%.2f" % r["io_s"], "%.1f" % r["frame_ms"], "%.1f" % r["psnr_db"],
                           "%.6f" % r["depth_corr"]],
                "Storage precision and compression",
                "Bundles written with SaveData and read back. PSNR: the Reference read back against "
                "the exact in-memory Reference (capped at %g dB when identical); depth corr against "
                "the exact depth. Frame: the read-back proxies displayed." % PSNR_CAP)
    stage_table("effects", ["size", "effects", "frame ms", "PSNR dB vs unshaded truth"],
                lambda r: ["%d" % r["image_size"], r["effects"], "%.1f" % r["frame_ms"], "%.1f" % r["psnr_db"]],
                "Effects on and off",
                "Frame time of the representation with each effect, camera turning by 1 degree per "
                "frame. The PSNR is how far the effect moves the image from the unshaded ground truth "
                "(effects change the picture on purpose; it is not an error), so these points stay "
                "off the Pareto fronts and the recommender.")
    stage_table("colour model", ["size", "L", "K", "training images", "generation s", "fit s",
                                 "predict + frame ms", "PSNR dB", "SSD"],
                lambda r: ["%d" % r["image_size"], "%d" % r["intervals"], "%d" % r["clusters"],
                           "%d" % r["training_images"], "%.2f" % r["generation_s"], "%.2f" % r["fit_s"],
                           "%.1f" % r["frame_ms"], "%.1f" % r["psnr_db"], "%.4g" % r["ssd"]],
                "Colour model: clusters K and training images",
                "Color Model trained on 1 to 4 proxies of the same camera made with different opacity "
                "maps of one family, then PredictColors for a held-out map of that family. Ground "
                "truth: the generator's Reference made with the held-out map. Generation: all training "
                "proxies; fit: ColorModel's UpdatePipeline; predict + frame: PredictColors' own timing (CPU, "
                "once per new map) plus one measured frame of the representation at that size, the time "
                "to show a new map's image.")

    m.append("\n## Cost scaling: volume resampled 1x, 2x, 4x per axis\n\n"
             "The same view, maps and image size; the volume resampled (trilinear, vtkImageResample) by "
             "the factor along each axis, so 4x has 64 times the voxels. Proxy frame: the Proxy Image "
             "representation of proxies generated from that volume, camera turning 1 degree per frame. "
             "ParaView frame: ParaView's own volume rendering of that volume (default sample distance, "
             "which follows the spacing), same view and size, median of several frames.\n\n")
    m.append(md_table(["dataset", "factor", "dims", "voxels (M)", "volume MiB", "size", "generation s",
                       "proxy frame ms", "ParaView frame ms", "ParaView / proxy"],
                      [[r["dataset"], "%dx" % r["factor"], r["dims"], "%.1f" % (r["voxels"] / 1e6),
                        mib(r["volume_bytes"]), "%d" % r["image_size"], "%.2f" % r["generation_s"],
                        "%.1f" % r["proxy_frame_ms"], "%.1f" % r["paraview_frame_ms"],
                        "%.1f" % (r["paraview_frame_ms"] / max(r["proxy_frame_ms"], 1e-6))] for r in scaling]))
    for ds in sorted({r["dataset"] for r in scaling}):
        sr = sorted([r for r in scaling if r["dataset"] == ds], key=lambda r: r["factor"])
        if len(sr) >= 2:
            m.append("\n%s, %dx against 1x: proxy frame x%.2f, ParaView frame x%.2f, voxels x%d.\n" % (
                ds, sr[-1]["factor"], sr[-1]["proxy_frame_ms"] / sr[0]["proxy_frame_ms"],
                sr[-1]["paraview_frame_ms"] / sr[0]["paraview_frame_ms"], sr[-1]["voxels"] / sr[0]["voxels"]))

    m.append("\n## Storage: the volume's bytes against the proxies' (paper Fig. 15(a))\n\n"
             "The paper's Fig. 15(a) compares each data set's size with the size of its proxy images; "
             "this is the same comparison, measured here on the bundles this tool wrote. %s\n\n"
             % paper_storage_note)
    m.append(md_table(["dataset", "volume", "volume MiB", "proxies", "precision", "compression",
                       "bundle MiB", "bundle / volume", "PSNR dB"],
                      [[r["dataset"], "%s %s" % (r["volume_dims"], r["volume_type"]), mib(r["volume_bytes"]),
                        "%dpx, L=%d, %d layer(s)" % (r["image_size"], r["intervals"], r["layers"]),
                        r["precision"], r["compression"], mib(r["proxy_bytes"]),
                        "%.3f" % r["proxy_over_volume"], "%.1f" % r["psnr_db"]] for r in storage]))
    for section in meta.get("extra_sections", []):
        m.append("\n" + section.rstrip() + "\n")
    m.append("\n## Files\n\nThe measured tables: `points.csv`, `scaling.csv`, `storage.csv` and "
             "`meta.json` in %s.\n" % meta.get("tables_where", "the output directory"))
    text = "".join(m)
    if "nan" in [c.strip().lower() for line in text.splitlines() if line.startswith("|") for c in line.split("|")]:
        raise ValueError("NaN in a markdown table")
    os.makedirs(os.path.dirname(os.path.abspath(doc)), exist_ok=True)
    with open(doc, "w") as f:
        f.write(text)
    return doc


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--recommend", action="store_true")
    p.add_argument("--psnr", type=float, default=35.0)
    p.add_argument("--frame-ms", type=float, default=30.0)
    p.add_argument("--dataset", default=None)
    p.add_argument("--table", default=None, help="points.csv to recommend from")
    p.add_argument("--top", type=int, default=3)
    p.add_argument("--set-psnr", type=float, default=30.0,
                   help="camera sets: the PSNR every measured angle must meet (default 30)")
    p.add_argument("--check", metavar="OUTDIR")
    p.add_argument("--self-test", action="store_true")
    p.add_argument("--report", metavar="OUTDIR")
    p.add_argument("--doc")
    p.add_argument("--images")
    a = p.parse_args(argv)
    if a.self_test:
        self_test()
    if a.check:
        check_report(a.check, a.doc, a.images)
    if a.report:
        write_markdown(a.report, a.doc or os.path.join(a.report, "accuracy-vs-time.md"),
                       a.images or os.path.join(a.report, "images"))
    if a.recommend:
        table = a.table or DEFAULT_TABLE
        if not os.path.exists(table):
            raise SystemExit("no measured table at %s: run scripts/bench.sh (or --quick) first" % table)
        print("table: %s" % table)
        table_rows = read_csv(table)
        found = print_recommendation(table_rows, a.psnr, a.frame_ms, a.dataset, a.top)
        sets = print_set_recommendation(table_rows, a.set_psnr, a.dataset)
        return 0 if found or sets else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
