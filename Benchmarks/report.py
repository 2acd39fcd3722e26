# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Markdown report and PNG plots from the benchmark's TSV tables (see run.py)."""

import csv
import math
import os
import re
import statistics

FAMILY_ORDER = ["DelaunayMLS", "k-NN MLS (our fit)", "CGAL jet", "CGAL outliers+jet",
                "CGAL bilateral", "PCL MLS", "PCL SOR+MLS"]
SHORT = {"DelaunayMLS": "DMLS", "k-NN MLS (our fit)": "k-NN MLS", "CGAL jet": "jet",
         "CGAL outliers+jet": "outl.+jet", "CGAL bilateral": "bilateral", "PCL MLS": "PCL MLS",
         "PCL SOR+MLS": "PCL SOR+MLS"}
DEFAULTS = {"DelaunayMLS": "dmls", "k-NN MLS (our fit)": "knn20", "CGAL jet": "jet24",
            "CGAL outliers+jet": "sor+jet24", "CGAL bilateral": "bilateral120",
            "PCL MLS": "pcl-mls-r3", "PCL SOR+MLS": "pcl-sor+mls-r3"}
COLOURS = {"DelaunayMLS": "black", "k-NN MLS (our fit)": "tab:blue", "CGAL jet": "tab:orange",
           "CGAL outliers+jet": "tab:red", "CGAL bilateral": "tab:purple", "PCL MLS": "tab:green",
           "PCL SOR+MLS": "tab:olive", "CGAL Delaunay (yardstick)": "0.5"}
NUMERIC = ["samples", "noise", "uniform", "clustered", "points", "spacing", "sigma", "kept", "ratio", "rms",
           "mean", "p99", "max", "uniform_surviving", "clustered_surviving", "true_lost",
           "uncovered", "thin_share", "thin_p99", "thin_ratio", "uniform_in_band",
           "uniform_left_far", "clustered_left_far", "move_median", "move_rms", "move_p99", "move_max", "seconds", "wall",
           "peak_mb", "repeat"]
BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
SPDX = ["SPDX-FileCopyrightText: 2026 DelaunayMLS contributors",
        "SPDX-License-Identifier: GPL-3.0-or-later"]
HEADER = "<!--\n%s\n%s\n-->\n" % tuple(SPDX)
PNG = {"Copyright": SPDX[0], "Comment": SPDX[1]}


def load(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        rows = list(csv.DictReader((line for line in f if not line.startswith("#")),
                                   delimiter="\t"))
    for row in rows:
        for key in NUMERIC:
            # Absent (tables from before a column existed), empty or NaN (undefined): None.
            try:
                row[key] = float(row[key])
            except (KeyError, TypeError, ValueError):
                row[key] = None
            if row[key] is not None and math.isnan(row[key]):
                row[key] = None
    return rows


def load_machine(path):
    info = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if line.startswith("#"):
                    continue
                key, _, value = line.rstrip("\n").partition("\t")
                info[key] = value
    return info


def worst(values):
    """The largest of the values that are known (None if none is)."""
    return max((v for v in values if v is not None), default=None)


def fmt(value, digits=2):
    if value is None:
        return "–"
    if isinstance(value, str):
        return value
    return "%.*f" % (digits, value)


def pct(value, digits=1):
    return "–" if value is None else "%.*f %%" % (digits, 100.0 * value)


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def case_key(row):
    return (row["model"], row["noise"], row["uniform"], row["clustered"])


def case_name(key):
    model, noise, uniform, clustered = key
    name = "%s σ=%g%%" % (model, 100 * noise)
    return name + (" +outl." if uniform or clustered else "")


def has_outliers(key):
    return bool(key[2] or key[3])


def group_cases(rows):
    cases = {}
    for row in rows:
        if row["status"] == "ok" and (row["ratio"] is not None or row["method"] == "delaunay"):
            cases.setdefault(case_key(row), {})[row["method"]] = row
    return cases


def oracle(case, family):
    """The family's row with the lowest ratio in one case (None if it has none)."""
    rows = [r for r in case.values() if r["family"] == family and r["ratio"] is not None]
    return min(rows, key=lambda r: r["ratio"]) if rows else None


def families_in(rows):
    present = {r["family"] for r in rows}
    return [f for f in FAMILY_ORDER if f in present]


def methods_in(rows):
    order = []
    for family in FAMILY_ORDER + ["CGAL Delaunay (yardstick)"]:
        for row in rows:
            if row["family"] == family and row["method"] not in order:
                order.append(row["method"])
    return order


def verdict(cases, families):
    """Plain sentences: how often DelaunayMLS with defaults is beaten, by whom."""
    peers = [f for f in families if f != "DelaunayMLS"]
    keys = [k for k in cases if "dmls" in cases[k]]
    if not keys or not peers:
        return []

    def beaten(key, rows):
        ours = cases[key]["dmls"]["ratio"]
        better = [r for r in rows if r["ratio"] is not None and r["ratio"] < ours]
        return min(better, key=lambda r: r["ratio"]) if better else None

    tuned, default, keeping, default_keeping = [], [], [], []
    for key in keys:
        rows = [r for r in cases[key].values() if r["family"] in peers]
        tuned.append(beaten(key, rows))
        defaults = [r for r in rows if r["method"] == DEFAULTS[r["family"]]]
        default.append(beaten(key, defaults))
        keeping.append(beaten(key, [r for r in rows if r["true_lost"] < 0.01]))
        default_keeping.append(beaten(key, [r for r in defaults if r["true_lost"] < 0.01]))

    def count(found):
        winners = {}
        for r in found:
            if r is not None:
                winners[r["family"]] = winners.get(r["family"], 0) + 1
        top = sorted(winners.items(), key=lambda kv: -kv[1])
        return sum(r is not None for r in found), ", ".join("%s %d" % kv for kv in top)

    n = len(keys)
    lines = ["**Verdict.** DelaunayMLS with its defaults has a higher error ratio than:"]
    for label, found in (("some peer at its best parameter for the case", tuned),
                         ("some peer at its default parameter", default),
                         ("some peer at its best parameter among those losing < 1 % of the "
                          "true points", keeping),
                         ("some peer at its default parameter losing < 1 % of the true points",
                          default_keeping)):
        beaten_in, who = count(found)
        lines.append("- %s: in **%d of %d** cases%s." % (label, beaten_in, n,
                                                         " (best of them: %s)" % who if who else
                                                         ""))
    return lines


def stage_text(notes):
    """' (stages a / b / c s, x / y / z MB)' from the runs' notes: median time and the
    largest sampled peak of classification, surface and MLS; '' when absent."""
    times, peaks = [], []
    for note in notes:
        fields = dict(f.split("=", 1) for f in note.split() if "=" in f)
        try:
            times.append([float(x) for x in fields["t"].split("/")])
            if "mb" in fields:
                peaks.append([float(x) for x in fields["mb"].split("/")])
        except (KeyError, ValueError):
            continue
    if not times:
        return ""
    text = " (stages %s s" % " / ".join(fmt(statistics.median(t[k] for t in times), 1)
                                       for k in range(3))
    if peaks:
        text += ", peaks %s MB" % " / ".join(fmt(max(p[k] for p in peaks), 0) for k in range(3))
    return text + ")"


def scaling_bullet(rows):
    """Time, memory and lost points of DelaunayMLS from the smallest to the largest size."""
    table = scaling_summary(rows)
    sizes = sorted({size for size, method in table if method == "dmls"})
    if not sizes:
        return []
    parts = []
    for size in sizes:
        ours = table[(size, "dmls")]
        yard = table.get((size, "delaunay"))
        s = statistics.median(ours["seconds"])
        parts.append("%s points: %s s (%s× Delaunay), %s MB, ratio %s, lost %s%s" % (
            "{:,}".format(int(ours["points"])), fmt(s, 1),
            fmt(s / statistics.median(yard["seconds"]), 1) if yard else "–",
            fmt(max(ours["peak"]), 0), fmt(ours["row"]["ratio"] if ours["row"] else None),
            pct(ours["row"]["true_lost"] if ours["row"] else None), stage_text(ours["notes"])))
    largest = sizes[-1]
    peers = sorted((r["ratio"], r["family"], r["parameter"]) for (size, m), e in table.items()
                   if size == largest and m not in ("dmls", "delaunay") and e["row"]
                   for r in [e["row"]])
    line = "- **Size** (%s, σ = 0.5 %%): DelaunayMLS at " % rows[0]["model"] + "; ".join(parts) + "."
    if peers:
        line += " Peers at their fixed parameter at %s points: %s." % (
            "{:,}".format(int(table[(largest, "dmls")]["points"])),
            ", ".join("%s %s %s" % (f, p, fmt(r)) for r, f, p in peers))
    return [line]


def scan_bullet(rows):
    ok = [r for r in rows if r["status"] == "ok" and r["kept"] is not None]
    ours = [r for r in ok if r["method"] == "dmls"]
    if not ours:
        return []
    r = ours[0]
    others = [o for o in ok if o["method"] != "dmls"]
    return ["- **Raw scan** (bun000): DelaunayMLS keeps %s of the points and moves them by a "
            "median %.2f spacings; the peers keep %s and move by %s spacings (median)." % (
                pct(r["kept"] / r["points"]), r["move_median"] / r["spacing"],
                "%s–%s" % (pct(min(o["kept"] / o["points"] for o in others)),
                           pct(max(o["kept"] / o["points"] for o in others))) if others else "–",
                "%.2f–%.2f" % (min(o["move_median"] / o["spacing"] for o in others),
                               max(o["move_median"] / o["spacing"] for o in others))
                if others else "–")]


def headline(cases, families):
    """Bullets: wins and losses against each family's oracle and default."""
    lines = []
    peers = [f for f in families if f != "DelaunayMLS"]
    for label, wanted in (("Noise only", False), ("With 2 % uniform + 1 % clustered outliers",
                                                   True)):
        keys = sorted(k for k in cases if has_outliers(k) == wanted and "dmls" in cases[k])
        if not keys:
            continue
        ours = [cases[k]["dmls"]["ratio"] for k in keys]
        lost = [cases[k]["dmls"]["true_lost"] for k in keys]
        lines.append("- **%s** (%d cases): DelaunayMLS ratio median %s (range %s–%s), true points "
                     "lost median %s." % (label, len(keys), fmt(median(ours)), fmt(min(ours)),
                                          fmt(max(ours)), pct(median(lost))))
        for family in peers:
            wins_oracle = wins_default = total = 0
            best, base, best_lost = [], [], []
            for k in keys:
                o = oracle(cases[k], family)
                d = cases[k].get(DEFAULTS[family])
                if o is None:
                    continue
                total += 1
                wins_oracle += cases[k]["dmls"]["ratio"] < o["ratio"]
                best.append(o["ratio"])
                best_lost.append(o["true_lost"])
                if d is not None and d["ratio"] is not None:
                    wins_default += cases[k]["dmls"]["ratio"] < d["ratio"]
                    base.append(d["ratio"])
            if total:
                lines.append("  - vs %s: DelaunayMLS better in %d/%d cases against its best "
                             "parameter per case (median %s, lost %s), %d/%d against its default "
                             "%s (median %s)." % (family, wins_oracle, total, fmt(median(best)),
                                                  pct(median(best_lost)), wins_default, total,
                                                  DEFAULTS[family], fmt(median(base))))
    return lines


def thin_bullet(cases, families):
    """DelaunayMLS's p99 error in thin parts over the input's, beside the best peer's per case."""
    peers = [f for f in families if f != "DelaunayMLS"]
    parts, shares = [], []
    for label, wanted in (("noise only", False), ("with outliers", True)):
        keys = sorted(k for k in cases if has_outliers(k) == wanted and "dmls" in cases[k] and
                      cases[k]["dmls"]["thin_ratio"] is not None)
        if not keys:
            continue
        ours = [cases[k]["dmls"]["thin_ratio"] for k in keys]
        shares += [cases[k]["dmls"]["thin_share"] for k in keys]
        best, wins = [], 0
        for k in keys:
            rows = [r for r in cases[k].values() if r["family"] in peers and
                    r["thin_ratio"] is not None]
            if rows:
                b = min(rows, key=lambda r: r["thin_ratio"])
                best.append(b["thin_ratio"])
                wins += cases[k]["dmls"]["thin_ratio"] <= b["thin_ratio"]
        text = "%s: DelaunayMLS median %s (worst %s), ≤ 1 in %d/%d cases" % (
            label, fmt(median(ours)), fmt(worst(ours)), sum(r <= 1.0 for r in ours), len(keys))
        if best:
            text += ", the best peer per case (best parameter) median %s, DelaunayMLS as good " \
                    "or better in %d/%d" % (fmt(median(best)), wins, len(best))
        parts.append(text)
    if not parts:
        return []
    return ["- **Thin parts** (true solid thinner than 4 spacings, %s–%s of the surface; "
            "target: p99 error there no worse than the input's, thin ratio ≤ 1): %s." % (
                pct(min(shares)), pct(max(shares)), "; ".join(parts))]


def losses(cases, families):
    """Cases where some peer at its best parameter beats DelaunayMLS, worst first."""
    entries = []
    for key, case in cases.items():
        if "dmls" not in case:
            continue
        ours = case["dmls"]["ratio"]
        better = []
        for family in families:
            if family == "DelaunayMLS":
                continue
            o = oracle(case, family)
            if o is not None and o["ratio"] < ours:
                better.append(o)
        if better:
            best = min(better, key=lambda r: r["ratio"])
            entries.append((best["ratio"] / ours, key, ours, case["dmls"]["true_lost"], best,
                            len(better)))
    entries.sort(key=lambda e: e[0])
    return entries


def per_case_table(cases, families):
    peers = [f for f in families if f != "DelaunayMLS"]
    head = "| case | DMLS ratio | DMLS lost | " + " | ".join(SHORT[f] for f in peers) + \
        " | best peer | best peer losing < 1 % |"
    lines = [head, "|" + "---|" * (5 + len(peers))]
    for key in sorted(cases, key=lambda k: (has_outliers(k), k[0], k[1])):
        case = cases[key]
        if "dmls" not in case:
            continue
        ours = case["dmls"]["ratio"]
        cells, best = [], None
        for family in peers:
            o = oracle(case, family)
            if o is None:
                cells.append("–")
                continue
            cell = "%s <sub>%s</sub>" % (fmt(o["ratio"]), o["parameter"])
            if o["true_lost"] and o["true_lost"] >= 0.02:
                cell += " <sub>lost %s</sub>" % pct(o["true_lost"], 0)
            cells.append(("**%s**" % cell) if o["ratio"] < ours else cell)
            if best is None or o["ratio"] < best["ratio"]:
                best = o
        verdict = "–" if best is None else "%s (%s)" % (
            SHORT[best["family"]], "DMLS wins" if ours <= best["ratio"] else "DMLS loses")
        keeping = [r for r in case.values() if r["family"] in peers and r["ratio"] is not None
                   and r["true_lost"] < 0.01]
        fair = min(keeping, key=lambda r: r["ratio"]) if keeping else None
        fair_verdict = "–" if fair is None else "%s %s %s (%s)" % (
            SHORT[fair["family"]], fair["parameter"], fmt(fair["ratio"]),
            "DMLS wins" if ours <= fair["ratio"] else "DMLS loses")
        lines.append("| %s | %s | %s | %s | %s | %s |" % (case_name(key), fmt(ours),
                                                          pct(case["dmls"]["true_lost"]),
                                                          " | ".join(cells), verdict,
                                                          fair_verdict))
    return lines


def per_method_table(rows, cases):
    lines = ["| tool | parameter | ratio (no outl.) median / worst | lost | uncovered | "
             "thin ratio (no outl.) median / worst | ratio (outl.) median / worst | uniform left | "
             "uniform left beyond 3σ | clustered left | clustered left beyond 3σ | lost | "
             "uncovered | thin ratio (outl.) median / worst | seconds | peak MB |", "|" + "---|" * 16]
    for method in methods_in(rows):
        if method == "delaunay":
            continue
        parts = []
        for wanted in (False, True):
            got = [c[method] for k, c in cases.items() if has_outliers(k) == wanted and method in c]
            parts.append(got)
        sample = (parts[0] + parts[1])[0] if parts[0] + parts[1] else None
        if sample is None:
            continue
        clean, dirty = parts
        cells = [sample["family"], sample["parameter"]]
        cells.append("%s / %s" % (fmt(median(r["ratio"] for r in clean)),
                                  fmt(worst(r["ratio"] for r in clean))))
        cells += [pct(median(r["true_lost"] for r in clean)),
                  pct(median(r["uncovered"] for r in clean))]
        cells.append("%s / %s" % (fmt(median(r["thin_ratio"] for r in clean)),
                                  fmt(worst(r["thin_ratio"] for r in clean))))
        cells.append("%s / %s" % (fmt(median(r["ratio"] for r in dirty)),
                                  fmt(worst(r["ratio"] for r in dirty))))
        cells += [pct(median(r["uniform_surviving"] for r in dirty), 0),
                  pct(median(r["uniform_left_far"] for r in dirty), 0),
                  pct(median(r["clustered_surviving"] for r in dirty), 0),
                  pct(median(r.get("clustered_left_far") for r in dirty), 0),
                  pct(median(r["true_lost"] for r in dirty)),
                  pct(median(r["uncovered"] for r in dirty))]
        cells.append("%s / %s" % (fmt(median(r["thin_ratio"] for r in dirty)),
                                  fmt(worst(r["thin_ratio"] for r in dirty))))
        cells += [fmt(median(r["seconds"] for r in clean + dirty)),
                  fmt(median(r["peak_mb"] for r in clean + dirty), 0)]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def time_ratio(cases):
    ratios = []
    for case in cases.values():
        if "dmls" in case and "delaunay" in case and case["delaunay"]["seconds"]:
            ratios.append(case["dmls"]["seconds"] / case["delaunay"]["seconds"])
    return ratios


def scaling_summary(rows):
    """(size, method) -> dict of median seconds, peak, accuracy."""
    table = {}
    for row in rows:
        if row["status"] != "ok":
            continue
        entry = table.setdefault((int(row["samples"]), row["method"]),
                                 {"seconds": [], "peak": [], "row": None, "points": row["points"]})
        entry["seconds"].append(row["seconds"])
        entry["peak"].append(row["peak_mb"])
        entry.setdefault("notes", []).append(row.get("note") or "")
        if row["repeat"] == 0:
            entry["row"] = row
    return table


def scaling_table(rows):
    table = scaling_summary(rows)
    lines = ["| points | tool | runs | median s | points/s | peak MB | × Delaunay | ratio | lost | "
             "uncovered |", "|" + "---|" * 10]
    for size in sorted({s for s, _ in table}):
        yard = table.get((size, "delaunay"))
        yard_s = statistics.median(yard["seconds"]) if yard else None
        for method in methods_in(rows):
            entry = table.get((size, method))
            if entry is None:
                continue
            s = statistics.median(entry["seconds"])
            r = entry["row"] or {}
            name = "%s %s" % (SHORT.get(r.get("family"), r.get("family", method)),
                              r.get("parameter", "")) if r else method
            if method == "delaunay":
                name = "CGAL Delaunay"
            lines.append("| %s | %s | %d | %s | %s | %s | %s | %s | %s | %s |" % (
                "{:,}".format(int(entry["points"])), name.strip(), len(entry["seconds"]),
                fmt(s, 2), "{:,.0f}".format(entry["points"] / s) if s else "–",
                fmt(max(entry["peak"]), 0), fmt(s / yard_s, 1) if yard_s else "–",
                fmt(r.get("ratio")), pct(r.get("true_lost")), pct(r.get("uncovered"))))
    return lines


def sweep_rows(grid, sweep):
    rows = [r for r in grid if r["family"] == "PCL MLS"] + \
        [r for r in sweep if r["family"] == "PCL MLS"]
    models = sorted({r["model"] for r in sweep})
    return [r for r in rows if r["model"] in models and r["status"] == "ok" and r["ratio"]]


def multiple(row):
    found = re.search(r"r([0-9.]+)$", row["method"])
    return float(found.group(1)) if found else None


def sweep_table(grid, sweep):
    rows = sweep_rows(grid, sweep)
    if not rows:
        return []
    radii = sorted({multiple(r) for r in rows})
    dmls = {case_key(r): r for r in grid if r["method"] == "dmls" and r["ratio"]}
    lines = ["| case | spacing s | σ/s | " + " | ".join("r=%gs" % r for r in radii) +
             " | DMLS |", "|" + "---|" * (4 + len(radii))]
    keys = sorted({case_key(r) for r in rows}, key=lambda k: (k[0], has_outliers(k), k[1]))
    for key in keys:
        got = {multiple(r): r for r in rows if case_key(r) == key}
        any_row = next(iter(got.values()))
        sigma = any_row["sigma"]
        cells = []
        best = min(got.values(), key=lambda r: r["ratio"])
        for radius in radii:
            r = got.get(radius)
            if r is None:
                cells.append("–")
                continue
            cell = fmt(r["ratio"])
            if r["true_lost"] >= 0.01:
                cell += " <sub>lost %s</sub>" % pct(r["true_lost"], 0)
            cells.append("**%s**" % cell if r is best else cell)
        ours = dmls.get(key)
        lines.append("| %s | %s | %s | %s | %s |" % (
            case_name(key), "%.3g" % any_row["spacing"],
            fmt(sigma / any_row["spacing"]) if sigma else "–", " | ".join(cells),
            fmt(ours["ratio"]) if ours else "–"))
    return lines


def scan_table(rows):
    lines = ["| tool | parameter | kept | kept % | moved median | moved p99 | moved max | "
             "seconds | peak MB |", "|" + "---|" * 9]
    for row in rows:
        if row["status"] != "ok":
            lines.append("| %s | %s | failed | | | | | | |" % (row["family"], row["parameter"]))
            continue
        spacing = row["spacing"]
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            row["family"], row["parameter"], "{:,}".format(int(row["kept"])),
            pct(row["kept"] / row["points"]),
            "%.3g (%.2f s)" % (row["move_median"], row["move_median"] / spacing),
            "%.3g (%.2f s)" % (row["move_p99"], row["move_p99"] / spacing),
            "%.3g (%.1f s)" % (row["move_max"], row["move_max"] / spacing),
            fmt(row["seconds"]), fmt(row["peak_mb"], 0)))
    return lines


def dense_measured(rows):
    """The measured runs of the dense part, by model and method."""
    return {(r["model"], r["method"]): r for r in rows
            if r["status"] == "ok" and r["ratio"] is not None}


def dense_bullet(rows):
    """DelaunayMLS's medians at 100K points with outliers, against the peers' medians."""
    runs = dense_measured(rows)
    ours = [r for (m, method), r in runs.items() if method == "dmls"]
    if not ours:
        return []
    peers = sorted({(r["family"], r["parameter"], method) for (m, method), r in runs.items()
                    if method not in ("dmls", "delaunay")})
    text = ("- **Dense clouds** (%s points, σ = 0.5 %%, 2 %% uniform + 1 %% clustered outliers, "
            "%d models): DelaunayMLS ratio median %s (range %s–%s), clustered surviving median "
            "%s (range %s–%s; beyond 3σ of the true surface %s), uniform surviving %s, true points "
            "lost at most %s" % (
                "{:,}".format(int(ours[0]["samples"])), len(ours),
                fmt(median([r["ratio"] for r in ours])), fmt(min(r["ratio"] for r in ours)),
                fmt(max(r["ratio"] for r in ours)),
                pct(median([r["clustered_surviving"] for r in ours]), 0),
                pct(min(r["clustered_surviving"] for r in ours), 0),
                pct(max(r["clustered_surviving"] for r in ours), 0),
                pct(median([r.get("clustered_left_far") for r in ours]), 0),
                pct(median([r["uniform_surviving"] for r in ours]), 0),
                pct(worst([r["true_lost"] for r in ours]), 2)))
    others = []
    for family, parameter, method in peers:
        theirs = [r for (m, me), r in runs.items() if me == method]
        others.append("%s %s %s (lost %s)" % (family, parameter,
                                              fmt(median([r["ratio"] for r in theirs])),
                                              pct(median([r["true_lost"] for r in theirs]))))
    if others:
        text += "; the peers at their defaults, median ratio: " + ", ".join(others)
    return [text + "."]


def dense_table(rows):
    runs = dense_measured(rows)
    models = sorted({m for m, method in runs if method == "dmls"})
    if not models:
        return []
    # DelaunayMLS first, then the peers in the order they ran; each labelled by family and parameter.
    label = {method: "%s %s" % (r["family"], r["parameter"]) for (m, method), r in runs.items()}
    methods = ["dmls"] + [m for m in label if m not in ("dmls", "delaunay")]
    yard = {r["model"]: r["seconds"] for r in rows
            if r["method"] == "delaunay" and r["status"] == "ok" and r["seconds"]}
    lines = ["| model | " + " | ".join("%s ratio (clustered, lost)" % label[method]
                                     for method in methods) + " | DelaunayMLS s (× Delaunay) |",
             "|" + "---|" * (len(methods) + 2)]
    for model in models:
        cells = []
        for method in methods:
            r = runs.get((model, method))
            cells.append("–" if r is None else "%s (%s, %s)" % (
                fmt(r["ratio"]), pct(r["clustered_surviving"], 0), pct(r["true_lost"])))
        seconds = runs[(model, "dmls")]["seconds"]
        time_cell = "–" if seconds is None else fmt(seconds, 1) + (
            " (%s)" % fmt(seconds / yard[model], 1) if model in yard else "")
        lines.append("| %s | %s | %s |" % (model, " | ".join(cells), time_cell))
    return lines


def plain(axis):
    """Log axes labelled 0.5, 1, 2 instead of powers of ten."""
    import matplotlib.ticker as ticker
    axis.yaxis.set_major_locator(ticker.FixedLocator([0.3, 0.4, 0.5, 0.6, 0.8, 1, 1.5, 2, 3, 4,
                                                      6, 8]))
    for which in (axis.xaxis, axis.yaxis):
        which.set_major_formatter(ticker.FormatStrFormatter("%g"))
        which.set_minor_formatter(ticker.NullFormatter())


def plots(output, grid, scaling, sweep, cases, families):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    made = []
    # Error against noise, each tool at its best parameter per case and at its default.
    if cases:
        figure, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=False)
        for axis, wanted, title in ((axes[0], False, "noise only"),
                                    (axes[1], True, "2 % uniform + 1 % clustered outliers")):
            keys = [k for k in cases if has_outliers(k) == wanted]
            noises = sorted({k[1] for k in keys})
            for family in families:
                best, base = [], []
                for noise in noises:
                    here = [cases[k] for k in keys if k[1] == noise]
                    best.append(median(oracle(c, family)["ratio"] if oracle(c, family) else None
                                       for c in here))
                    base.append(median(c[DEFAULTS[family]]["ratio"] if DEFAULTS[family] in c
                                       else None for c in here))
                x = [100 * n for n in noises]
                axis.plot(x, best, "o-", color=COLOURS[family],
                          lw=2.5 if family == "DelaunayMLS" else 1.5,
                          label=family + ("" if family == "DelaunayMLS" else " (best param.)"))
                if family != "DelaunayMLS":
                    axis.plot(x, base, "x:", color=COLOURS[family], lw=1,
                              label="%s (%s)" % (SHORT[family], DEFAULTS[family]))
            axis.set_xscale("log")
            axis.set_yscale("log")
            axis.set_xticks(x)
            axis.set_xticklabels(["%g" % v for v in x])
            axis.set_xlabel("noise σ (% of the bounding-box diagonal)")
            axis.set_ylabel("RMS error of output / RMS error of noisy input")
            axis.set_title("%s, median over models" % title, fontsize=10)
            axis.grid(True, which="both", alpha=0.3)
            plain(axis)
        axes[1].legend(fontsize=6, ncol=2, loc="upper left")
        figure.tight_layout()
        figure.savefig(os.path.join(output, "error_vs_noise.png"), dpi=90, metadata=PNG)
        plt.close(figure)
        made.append("error_vs_noise.png")
    # Time and peak memory against size.
    if scaling:
        table = scaling_summary(scaling)
        figure, axes = plt.subplots(1, 2, figsize=(10, 4))
        for method in methods_in(scaling):
            points = sorted((e["points"], statistics.median(e["seconds"]), max(e["peak"]))
                            for (s, m), e in table.items() if m == method)
            if not points:
                continue
            row = next(r for r in scaling if r["method"] == method)
            label = "CGAL Delaunay (one triangulation)" if method == "delaunay" else \
                "%s %s" % (row["family"], row["parameter"] if method != "dmls" else "")
            style = "s--" if method == "delaunay" else "o-"
            colour = COLOURS.get(row["family"], "0.5")
            axes[0].plot([p[0] for p in points], [p[1] for p in points], style, color=colour,
                         label=label.strip())
            axes[1].plot([p[0] for p in points], [p[2] for p in points], style, color=colour,
                         label=label.strip())
        for axis, ylabel in ((axes[0], "seconds (median of runs)"), (axes[1], "peak memory (MB)")):
            axis.set_xscale("log")
            axis.set_yscale("log")
            axis.set_xlabel("input points")
            axis.set_ylabel(ylabel)
            axis.grid(True, which="both", alpha=0.3)
        axes[0].legend(fontsize=7)
        axes[0].set_title("time, %s, σ = 0.5 %%" % scaling[0]["model"], fontsize=10)
        axes[1].set_title("peak resident memory of the process", fontsize=10)
        figure.tight_layout()
        figure.savefig(os.path.join(output, "time_vs_size.png"), dpi=90, metadata=PNG)
        plt.close(figure)
        made.append("time_vs_size.png")
    # PCL's radius: accuracy and lost points against the radius in spacings.
    rows = sweep_rows(grid, sweep)
    if rows:
        panels = sorted({(r["model"], has_outliers(case_key(r))) for r in rows})
        dmls = {case_key(r): r for r in grid if r["method"] == "dmls" and r["ratio"]}
        figure, axes = plt.subplots(2, len(panels), figsize=(3.2 * len(panels), 5.6),
                                    squeeze=False, sharex=True)
        noises = sorted({r["noise"] for r in rows})
        colours = ["tab:blue", "tab:orange", "tab:red", "tab:green"]
        for column, (model, dirty) in enumerate(panels):
            for i, noise in enumerate(noises):
                here = sorted((multiple(r), r) for r in rows if r["model"] == model and
                              has_outliers(case_key(r)) == dirty and r["noise"] == noise)
                if not here:
                    continue
                x = [h[0] for h in here]
                colour = colours[i % len(colours)]
                axes[0, column].plot(x, [h[1]["ratio"] for h in here], "o-", color=colour,
                                     label="PCL, σ=%g%%" % (100 * noise))
                axes[1, column].plot(x, [100 * h[1]["true_lost"] for h in here], "o-",
                                     color=colour)
                ours = dmls.get(case_key(here[0][1]))
                if ours:
                    axes[0, column].axhline(ours["ratio"], color=colour, ls="--", lw=1,
                                            label="DMLS, σ=%g%%" % (100 * noise))
                    axes[1, column].axhline(100 * ours["true_lost"], color=colour, ls="--",
                                            lw=1)
            axes[0, column].set_title("%s%s" % (model, ", outliers" if dirty else ""),
                                      fontsize=10)
            axes[0, column].set_yscale("log")
            axes[1, column].set_xscale("log")
            axes[1, column].set_xlabel("search radius / mean spacing")
            axes[1, column].set_xticks([1, 1.5, 2, 3, 4, 6, 8, 12])
            for axis in axes[:, column]:
                axis.grid(True, which="both", alpha=0.3)
            plain(axes[0, column])
        axes[0, 0].set_ylabel("error ratio (lower is better)")
        axes[1, 0].set_ylabel("true points lost (%)")
        axes[0, 0].legend(fontsize=6)
        figure.tight_layout()
        figure.savefig(os.path.join(output, "pcl_radius_sweep.png"), dpi=90, metadata=PNG)
        plt.close(figure)
        made.append("pcl_radius_sweep.png")
    if os.path.exists(os.path.join(output, "scan.png")):
        made.append("scan.png")
    return made


def details(output, cases):
    lines = ["# Every run of the grid", "",
             "One table per case; ratio = RMS distance of the output to the true surface / RMS of "
             "the noisy inliers. Distances are in model units.", ""]
    for key in sorted(cases, key=lambda k: (k[0], has_outliers(k), k[1])):
        case = cases[key]
        any_row = next(iter(case.values()))
        # Case-wide numbers from any measured run (the Delaunay yardstick has none).
        measured = next((r for r in case.values() if r.get("thin_share") is not None), any_row)
        band = ""
        if has_outliers(key):
            band = " Uniform outliers within 3σ of the true surface: %s." % pct(
                measured.get("uniform_in_band"))
        lines += ["## %s" % case_name(key), "",
                  "%d points in, mean spacing %.4g. Thin parts (thinner than 4 spacings): %s of "
                  "the true surface.%s" % (any_row["points"], any_row["spacing"],
                                           pct(measured.get("thin_share")), band), "",
                  "| tool | parameter | kept | ratio | rms | mean | p99 | max | thin p99 | "
                  "thin ratio | uniform left | uniform left beyond 3σ | clustered left | "
                  "clustered left beyond 3σ | lost | uncovered | s | peak MB |", "|" + "---|" * 18]
        for method in methods_in(list(case.values())):
            r = case[method]
            if method == "delaunay":
                lines.append("| CGAL Delaunay |" + " – |" * 15 + " %s | %s |" % (
                    fmt(r["seconds"]), fmt(r["peak_mb"], 0)))
                continue
            lines.append("| %s | %s | %d | %s | %.3g | %.3g | %.3g | %.3g | %s | %s | %s | %s | "
                         "%s | %s | %s | %s | %s | %s |" % (
                             r["family"], r["parameter"], r["kept"], fmt(r["ratio"], 3), r["rms"],
                             r["mean"], r["p99"], r["max"],
                             "–" if r.get("thin_p99") is None else "%.3g" % r["thin_p99"],
                             fmt(r.get("thin_ratio"), 3), pct(r["uniform_surviving"]),
                             pct(r.get("uniform_left_far")), pct(r["clustered_surviving"]),
                             pct(r.get("clustered_left_far")),
                             pct(r["true_lost"]), pct(r["uncovered"]), fmt(r["seconds"]),
                             fmt(r["peak_mb"], 0)))
        lines.append("")
    with open(os.path.join(output, "details.md"), "w") as f:
        f.write(HEADER + "\n".join(lines) + "\n")


def write(output, quick=False, readme=None):
    """Writes report.md, details.md and the plots; returns the number of rows read."""
    grid = load(os.path.join(output, "grid.tsv"))
    scaling = load(os.path.join(output, "scaling.tsv"))
    sweep = load(os.path.join(output, "sweep.tsv"))
    scan = load(os.path.join(output, "scan.tsv"))
    dense = load(os.path.join(output, "dense.tsv"))
    machine = load_machine(os.path.join(output, "machine.tsv"))
    cases = group_cases(grid)
    families = families_in(grid)
    made = plots(output, grid, scaling, sweep, cases, families)
    details(output, cases)

    text = []
    text.append("Machine: %s CPUs (%s), %.0f GiB memory, %s. Commit %s, %s. Wall time of the "
                "whole run %.0f min%s." % (
                    machine.get("cpus", "?"), machine.get("model", "?"),
                    float(machine.get("memory_gib", 0) or 0), machine.get("system", "?"),
                    machine.get("commit", "?"), machine.get("date", "?"),
                    float(machine.get("seconds", 0) or 0) / 60.0,
                    "" if machine.get("pcl", "True") == "True" else "; **PCL peers left out**"))
    text.append("")
    tunables = machine.get("tunables", "")
    text.append("Command: `/usr/bin/python3 Benchmarks/run.py%s`; every tool ran with %s." % (
        " --quick" if quick else "",
        "`GLIBC_TUNABLES=%s` (transparent huge pages for malloc, what the `delaunaymls` program "
        "sets for itself)" % tunables if tunables else "glibc's default malloc settings"))
    text.append("")
    text.append("**Cases.** Points sampled uniformly by area on a true surface (%s points per case "
                "in the grid), Gaussian noise σ as a fraction of the bounding-box diagonal, "
                "optionally 2 %% uniform outliers in the 1.1× enlarged box and 1 %% clustered "
                "outliers 5–10 σ off one region, seed 1. **ratio** = RMS distance of the output "
                "points to the true surface / the same for the noisy inliers (below 1 = better "
                "than doing nothing; outliers left in the output count). **lost** = true points "
                "the tool deleted; **uncovered** = true-surface samples farther than 2 spacings "
                "from every output point (holes). **thin ratio** = 99th percentile of the distance to "
                "the true surface of the output points in thin parts (where the true solid, along "
                "the inward normal, is thinner than 4 mean spacings of the noisy inliers) / the "
                "same for the noisy inliers there (≤ 1: no point pulled across). **uniform left "
                "beyond 3σ** = share of the uniform outliers farther than 3σ from the true surface "
                "that survive (nearer ones cannot be told from inliers); **clustered left beyond "
                "3σ** the same for the clustered group, part of which can land in the noise band "
                "of another part of the model. "
                "Each tool is shown at each parameter value and at "
                "its best value per case (*oracle*: it needs the ground truth to choose); "
                "DelaunayMLS runs with its defaults only. PCL radii are multiples *s* of the "
                "input's mean spacing (CGAL `compute_average_spacing`, 6 neighbours, on the noisy "
                "input as a user would measure it). Threads: 2 for every tool that has them "
                "(DelaunayMLS, CGAL with TBB, PCL with OpenMP; PCL's statistical outlier removal "
                "and CGAL's normal orientation are sequential)." %
                "{:,}".format(int(float(machine.get("grid_samples", 0) or 0))))
    text.append("")
    if cases:
        text.append("## Headline")
        text.append("")
        text += verdict(cases, families)
        text.append("")
        text += headline(cases, families)
        text += thin_bullet(cases, families)
        ratios = time_ratio(cases)
        if ratios:
            text.append("- **Time**: DelaunayMLS takes %s× (median, range %s–%s) the time of one "
                        "CGAL Delaunay triangulation of the same input in the grid." % (
                            fmt(median(ratios), 1), fmt(min(ratios), 1), fmt(max(ratios), 1)))
        text += dense_bullet(dense)
        text += scaling_bullet(scaling)
        text += scan_bullet(scan)
        text.append("")
        lost = losses(cases, families)
        text.append("## Where DelaunayMLS loses")
        text.append("")
        if not lost:
            text.append("No peer beats DelaunayMLS's ratio in any case, even at its best "
                        "parameter.")
        else:
            text.append("In %d of %d cases at least one peer, at its best parameter for that case, "
                        "has a lower error ratio than DelaunayMLS with defaults. Largest margins "
                        "first:" % (len(lost), len(cases)))
            text.append("")
            text.append("| case | DMLS ratio | DMLS lost | best peer | its ratio | its lost | "
                        "peers better |")
            text.append("|---|---|---|---|---|---|---|")
            for factor, key, ours, ours_lost, best, count in lost:
                text.append("| %s | %s | %s | %s %s | %s | %s | %d |" % (
                    case_name(key), fmt(ours), pct(ours_lost), best["family"], best["parameter"],
                    fmt(best["ratio"]), pct(best["true_lost"]), count))
        text.append("")
        worst = sorted((c["dmls"]["ratio"], k) for k, c in cases.items() if "dmls" in c)[-3:]
        text.append("Worst DelaunayMLS cases by ratio: " + "; ".join(
            "%s %s" % (case_name(k), fmt(r)) for r, k in reversed(worst)) + ".")
        text.append("")
        text.append("## DelaunayMLS against each peer's best parameter, per case")
        text.append("")
        text.append("Ratio of each family at its best parameter (subscript); **bold** = better "
                    "than DelaunayMLS; lost shown when ≥ 2 %.")
        text.append("")
        text += per_case_table(cases, families)
        text.append("")
        text.append("## Every tool at every parameter value")
        text.append("")
        text.append("Medians over the cases without outliers and with outliers (worst = highest "
                    "ratio). Per-case numbers for every run: [details.md](details.md).")
        text.append("")
        text += per_method_table(grid, cases)
        text.append("")
    table = dense_table(dense)
    if table:
        text.append("## Dense clouds with outliers")
        text.append("")
        text.append("The grid's models at %s points, σ = 0.5 %% of the diagonal, 2 %% uniform "
                    "+ 1 %% clustered outliers, one run each: DelaunayMLS against the defaults "
                    "of the peers that remove outliers (and PCL MLS). At 100,000 points the "
                    "noise is about 1.5 mean spacings thick; there a clustered group becomes a "
                    "sheet of the preliminary surface." % "{:,}".format(int(dense[0]["samples"])))
        text.append("")
        text += table
        text.append("")
    if scaling:
        text.append("## Time, memory and accuracy against size")
        text.append("")
        text.append("%s resampled, σ = 0.5 %% of the diagonal, no outliers. Median time of the "
                    "runs listed (each run a separate process; the time excludes reading and "
                    "writing files, peak memory is the process's maximum resident set, input "
                    "included)." % scaling[0]["model"])
        text.append("")
        text += scaling_table(scaling)
        text.append("")
    table = sweep_table(grid, sweep)
    if table:
        text.append("## PCL's search radius")
        text.append("")
        text.append("PCL MLS's ratio against its radius in multiples of the mean spacing s "
                    "(the grid's 2–6 s plus a wider sweep), with the true points it loses "
                    "(points with fewer than 3 neighbours in the radius are dropped). σ/s is the "
                    "noise relative to the measured spacing; best radius in bold.")
        text.append("")
        text += table
        text.append("")
    if scan:
        text.append("## Raw scan (bun000, no ground truth)")
        text.append("")
        text.append("One Stanford range scan of the bunny (%s points, mean spacing %.3g). Without "
                    "a true surface only what each tool keeps and how far it moves points "
                    "(distance of an output point to the input point it came from; s = spacing) "
                    "can be measured." % ("{:,}".format(int(scan[0]["points"])),
                                          scan[0]["spacing"]))
        text.append("")
        text += scan_table(scan)
        text.append("")
    failed = [r for r in grid + dense + scaling + sweep + scan if r["status"] != "ok"]
    if failed:
        text.append("## Failed runs")
        text.append("")
        text.append("These runs crashed or produced nothing to measure; they are left out above.")
        text.append("")
        for r in failed:
            text.append("- %s, %s %s (%s points): %s" % (r["model"], r["family"], r["parameter"],
                                                       "{:,}".format(int(r["points"] or 0)),
                                                       r["status"]))
        text.append("")
    if made:
        text.append("## Plots")
        text.append("")
        for name in made:
            text.append("![%s](%s)" % (name, name))
            text.append("")

    with open(os.path.join(output, "report.md"), "w") as f:
        f.write(HEADER + "# DelaunayMLS against its peers\n\n" + "\n".join(text) + "\n")
    if readme and os.path.exists(readme):
        relative = os.path.relpath(output, os.path.dirname(readme))
        body = "\n".join(text)
        body = re.sub(r"\]\(([a-z_]+\.(png|md))\)", r"](%s/\1)" % relative, body)
        body = body.replace("\n## ", "\n### ")
        with open(readme) as f:
            old = f.read()
        if BEGIN in old and END in old:
            new = old[:old.index(BEGIN) + len(BEGIN)] + "\n" + body + "\n" + old[old.index(END):]
            with open(readme, "w") as f:
                f.write(new)
    return len(grid) + len(dense) + len(scaling) + len(sweep) + len(scan)
