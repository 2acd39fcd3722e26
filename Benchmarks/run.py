#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""DelaunayMLS against the peers a user would pick instead, in one command.

    /usr/bin/python3 Benchmarks/run.py            full run (about 10 minutes on 2 cores)
    /usr/bin/python3 Benchmarks/run.py --quick    smoke test (a couple of small cases)

Set-up (Benchmarks/setup.sh), then five parts, every method in a process of
its own (time measured inside, peak memory from the kernel's rusage):
  grid     6 ground-truth models x 3 noise levels x {no outliers, 2 % uniform +
           1 % clustered}, every peer at every parameter value;
  dense    the same 6 models at 100K points (the noise 1.5 spacings thick) with
           outliers, DelaunayMLS against the outlier-removing peers' defaults;
  scaling  one model at 25K .. 1M points, median time of several runs;
  sweep    PCL's search radius over a wider range on two models;
  scan     a raw range scan without ground truth (kept points, displacement).
Writes TSV tables, report.md, details.md and PNG plots into the output folder
(Benchmarks/results for a full run, build/benchmark/quick for --quick) and,
after a full run, the results section of Benchmarks/README.md.
Exits non-zero when any run failed or no row was produced.
"""

import argparse
import csv
import datetime
import os
import platform
import shutil
import signal
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
MESHES = os.path.join(ROOT, "build", "testdata", "meshes")
WORK = os.path.join(ROOT, "build", "benchmark")
PCL_PEER = os.path.join(WORK, "pcl", "build", "dmls_pcl_peer")
SCAN = os.path.join(ROOT, "..", "shared", "data", "bun000.ply")

MODELS = {
    "triceratops": os.path.join(MESHES, "triceratops.off"),
    "fandisk": os.path.join(MESHES, "fandisk.off"),
    "armadillo": os.path.join(MESHES, "armadillo.off"),
    "bunny00": os.path.join(MESHES, "bunny00.off"),
    "elephant": os.path.join(MESHES, "elephant.off"),
    "dragon": os.path.join(WORK, "data", "dragon.ply"),
}

# (family, method, parameter shown in tables); PCL radii are multiples of the
# input's mean spacing (CGAL compute_average_spacing, 6 neighbours).
FAMILIES = [
    ("DelaunayMLS", [("dmls", "defaults")]),
    ("k-NN MLS (our fit)", [("knn10", "k=10"), ("knn20", "k=20"), ("knn40", "k=40")]),
    ("CGAL jet", [("jet12", "k=12"), ("jet24", "k=24"), ("jet48", "k=48")]),
    ("CGAL outliers+jet", [("sor+jet12", "k=12"), ("sor+jet24", "k=24"), ("sor+jet48", "k=48")]),
    ("CGAL bilateral", [("bilateral40", "k=40"), ("bilateral120", "k=120")]),
    ("PCL MLS", [("pcl-mls-r%g" % r, "r=%gs" % r) for r in (2, 3, 4, 6)]),
    ("PCL SOR+MLS", [("pcl-sor+mls-r%g" % r, "r=%gs" % r) for r in (2, 3, 4, 6)]),
]
# What a user who does not tune would run: the first choice of each family.
DEFAULTS = {"DelaunayMLS": "dmls", "k-NN MLS (our fit)": "knn20", "CGAL jet": "jet24",
            "CGAL outliers+jet": "sor+jet24", "CGAL bilateral": "bilateral120",
            "PCL MLS": "pcl-mls-r3", "PCL SOR+MLS": "pcl-sor+mls-r3"}
FAMILY_OF = {m: f for f, ms in FAMILIES for m, _ in ms}
PARAMETER_OF = {m: p for f, ms in FAMILIES for m, p in ms}
FAMILY_OF["delaunay"] = "CGAL Delaunay (yardstick)"
PARAMETER_OF["delaunay"] = "-"

COLUMNS = ["part", "model", "samples", "noise", "uniform", "clustered", "seed", "repeat",
           "family", "method", "parameter", "points", "spacing", "sigma", "kept", "ratio", "rms", "mean",
           "p99", "max", "uniform_surviving", "clustered_surviving", "true_lost", "uncovered",
           "thin_share", "thin_p99", "thin_ratio", "uniform_in_band", "uniform_left_far",
           "clustered_left_far", "move_median", "move_rms", "move_p99", "move_max", "seconds", "wall", "peak_mb",
           "status", "note"]
MEASURED = ["kept", "ratio", "rms", "mean", "p99", "max", "uniform_surviving",
            "clustered_surviving", "true_lost", "uncovered", "thin_share", "thin_p99",
            "thin_ratio", "uniform_in_band", "uniform_left_far", "clustered_left_far", "move_median",
            "move_rms",
            "move_p99", "move_max"]


# Every tool runs with glibc's transparent huge pages for malloc, as the
# delaunaymls program sets for itself: large arrays are then faulted in 2 MiB
# at a time (DelaunayMLS at 1M points about 12 % faster, CGAL's Delaunay a
# little). A GLIBC_TUNABLES of the caller's own is kept.
HUGE_PAGES = "glibc.malloc.hugetlb=1"
TOOL_ENVIRONMENT = dict(os.environ)
TOOL_ENVIRONMENT.setdefault("GLIBC_TUNABLES", HUGE_PAGES)


class Runner:
    """Runs one step per process; remembers failures instead of stopping."""

    def __init__(self, benchmark, work, with_pcl, timeout):
        self.benchmark = benchmark
        self.work = work
        self.with_pcl = with_pcl
        self.timeout = timeout
        self.failures = []

    def execute(self, command, name):
        """stdout, exit code, wall seconds, peak resident memory (MB) of one process."""
        out_path = os.path.join(self.work, name + ".stdout")
        err_path = os.path.join(self.work, name + ".stderr")
        start = time.monotonic()
        with open(out_path, "w") as out, open(err_path, "w") as err:
            process = subprocess.Popen(command, stdout=out, stderr=err, env=TOOL_ENVIRONMENT)
            timer = threading.Timer(self.timeout, os.kill, (process.pid, signal.SIGKILL))
            timer.start()
            try:
                _, status, usage = os.wait4(process.pid, 0)
            finally:
                timer.cancel()
            process.returncode = os.waitstatus_to_exitcode(status)
        wall = time.monotonic() - start
        with open(out_path) as f:
            stdout = f.read()
        with open(err_path) as f:
            stderr = f.read()
        os.remove(out_path)
        os.remove(err_path)
        if process.returncode != 0:
            self.failures.append("%s: exit %d: %s" % (" ".join(command), process.returncode,
                                                       stderr.strip()[-500:]))
        return stdout, process.returncode, wall, usage.ru_maxrss / 1024.0

    def make(self, mesh, samples, noise, uniform, clustered, seed, cloud):
        stdout, code, _, _ = self.execute(
            [self.benchmark, "make", "--mesh", mesh, "--samples", str(samples), "--noise",
             str(noise), "--uniform", str(uniform), "--clustered", str(clustered), "--seed",
             str(seed), "--out", cloud], "make")
        if code != 0:
            return None
        return key_values(stdout)

    def info(self, cloud):
        stdout, code, _, _ = self.execute([self.benchmark, "info", "--cloud", cloud], "info")
        return key_values(stdout) if code == 0 else None

    def run(self, method, cloud, spacing, result):
        if method.startswith("pcl-"):
            if not self.with_pcl:
                return None
            kind, _, multiple = method[4:].rpartition("-r")
            command = [PCL_PEER, "--method", kind, "--radius", repr(float(multiple) * spacing),
                       "--cloud", cloud, "--out", result, "--threads", "2"]
        else:
            command = [self.benchmark, "run", "--method", method, "--cloud", cloud, "--out",
                       result]
        stdout, code, wall, peak = self.execute(command, "run")
        if code != 0:
            return {"status": "failed", "wall": wall, "peak_mb": peak}
        values = key_values(stdout)
        values.update({"status": "ok", "wall": wall, "peak_mb": peak})
        return values

    def measure(self, mesh, seed, cloud, results, noise=None):
        command = [self.benchmark, "measure", "--cloud", cloud]
        if mesh:
            command += ["--mesh", mesh, "--seed", str(seed)]
            if noise is not None:
                command += ["--noise", str(noise)]  # for the noise band of the outliers
        stdout, code, _, _ = self.execute(command + results, "measure")
        if code != 0:
            return {}
        lines = stdout.strip().split("\n")
        header = lines[0].split("\t")
        rows = {}
        for line in lines[1:]:
            values = dict(zip(header, line.split("\t")))
            rows[values["file"]] = values
        return rows


def key_values(text):
    """`a=1<TAB>b=2` into a dict (the last line that has any)."""
    values = {}
    for line in text.strip().split("\n"):
        for field in line.split("\t"):
            key, sep, value = field.partition("=")
            if sep:
                values[key] = value
    return values


def run_case(runner, part, model, mesh, samples, noise, uniform, clustered, seed, methods,
             repeats=1, cloud_name="case"):
    """Every method on one generated case; one row per (method, repeat)."""
    cloud = os.path.join(runner.work, cloud_name + ".cloud")
    made = runner.make(mesh, samples, noise, uniform, clustered, seed, cloud)
    if made is None:
        return []
    spacing = float(made["spacing"])
    rows = run_methods(runner, part, cloud, spacing, methods, repeats, mesh, seed, {
        "model": model, "samples": samples, "noise": noise, "uniform": uniform,
        "clustered": clustered, "seed": seed, "points": made["points"], "spacing": spacing,
        "sigma": made["sigma"]})
    os.remove(cloud)
    return rows


def run_methods(runner, part, cloud, spacing, methods, repeats, mesh, seed, base):
    rows, results = [], []
    for method in methods:
        for repeat in range(repeats):
            result = os.path.join(runner.work, "%s-%d.result" % (method, repeat))
            info = runner.run(method, cloud, spacing, result)
            if info is None:
                continue
            row = dict(base, part=part, repeat=repeat, method=method,
                       family=FAMILY_OF[method], parameter=PARAMETER_OF[method])
            row.update({k: info.get(k, "") for k in ("seconds", "wall", "peak_mb", "status",
                                                     "note", "kept")})
            rows.append(row)
            # Accuracy does not depend on the repeat: measure the first run only.
            if info["status"] == "ok" and repeat == 0 and method != "delaunay":
                results.append((row, result))
            elif os.path.exists(result):
                os.remove(result)
    measured = runner.measure(mesh, seed, cloud, [r for _, r in results],
                              base.get("noise")) if results else {}
    for row, result in results:
        values = measured.get(os.path.basename(result))
        if values is None:
            row["status"] = "unmeasured"
        else:
            row.update({k: values[k] for k in MEASURED})
        os.remove(result)
    return rows


SPDX = ["SPDX-FileCopyrightText: 2026 DelaunayMLS contributors",
        "SPDX-License-Identifier: GPL-3.0-or-later"]


def write_tsv(path, rows):
    with open(path, "w", newline="") as f:
        f.write("".join("# %s\n" % line for line in SPDX))
        writer = csv.DictWriter(f, COLUMNS, delimiter="\t", extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow(row)


def import_scan(path, cloud):
    """The x y z of an ASCII PLY's vertex element (other elements skipped) into a cloud file."""
    import numpy
    with open(path, "rb") as f:
        header = []
        while True:
            line = f.readline()
            if not line:
                raise RuntimeError("%s: no end_header" % path)
            line = line.decode("ascii", "replace").strip()
            header.append(line)
            if line == "end_header":
                break
        if "format ascii 1.0" not in header:
            raise RuntimeError("%s: only ASCII PLY is read here" % path)
        elements = [line.split() for line in header if line.startswith("element ")]
        if not elements or elements[0][1] != "vertex":
            raise RuntimeError("%s: the vertex element must come first" % path)
        count = int(elements[0][2])
        values = numpy.loadtxt(f, max_rows=count, usecols=(0, 1, 2), dtype=numpy.float64)
    write_cloud(cloud, values, numpy.full(len(values), 255, dtype=numpy.uint8))
    return len(values)


def write_cloud(path, points, kind):
    import numpy
    with open(path, "wb") as f:
        f.write(b"DMLSCLD1")
        f.write(numpy.uint64(len(points)).tobytes())
        f.write(numpy.ascontiguousarray(points, dtype="<f8").tobytes())
        f.write(numpy.ascontiguousarray(kind, dtype=numpy.uint8).tobytes())


def read_points(path, magic):
    """Points and the trailing per-point array of a cloud or result file."""
    import numpy
    with open(path, "rb") as f:
        if f.read(8) != magic:
            raise RuntimeError("%s is not a %s file" % (path, magic.decode()))
        n = int(numpy.frombuffer(f.read(8), dtype="<u8")[0])
        points = numpy.frombuffer(f.read(24 * n), dtype="<f8").reshape(n, 3)
        extra = numpy.frombuffer(f.read(), dtype="<u4" if magic == b"DMLSRES1" else numpy.uint8)
    return points, extra


def scan_part(runner, methods, output):
    """The raw scan: what each tool keeps and how far it moves points; pictures."""
    if not os.path.exists(SCAN):
        print("scan: %s is missing, skipped" % SCAN)
        return []
    cloud = os.path.join(runner.work, "scan.cloud")
    count = import_scan(SCAN, cloud)
    info = runner.info(cloud)
    if info is None:
        return []
    spacing = float(info["spacing"])
    base = {"model": "bun000 (raw scan)", "samples": count, "noise": "", "uniform": "",
            "clustered": "", "seed": "", "points": count, "spacing": spacing}
    rows, kept = [], {}
    for method in methods:
        result = os.path.join(runner.work, "scan-%s.result" % method)
        info = runner.run(method, cloud, spacing, result)
        if info is None:
            continue
        row = dict(base, part="scan", repeat=0, method=method, family=FAMILY_OF[method],
                   parameter=PARAMETER_OF[method])
        row.update({k: info.get(k, "") for k in ("seconds", "wall", "peak_mb", "status",
                                                 "note", "kept")})
        if info["status"] == "ok":
            measured = runner.measure(None, 1, cloud, [result]).get(os.path.basename(result))
            if measured:
                row.update({k: measured[k] for k in MEASURED})
            kept[method] = read_points(result, b"DMLSRES1")
            os.remove(result)
        rows.append(row)
    try:
        scan_picture(read_points(cloud, b"DMLSCLD1")[0], kept, spacing,
                     os.path.join(output, "scan.png"))
    except Exception as error:  # the picture is optional
        print("scan: no picture (%s)" % error)
    os.remove(cloud)
    return rows


def scan_picture(points, kept, spacing, path):
    """Front views (the scanner's), each output coloured by how far its points moved."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy
    panels = [("input", points, None)] + [
        (m, p, numpy.linalg.norm(p - points[s], axis=1)) for m, (p, s) in kept.items()]
    columns = 3
    rows = (len(panels) + columns - 1) // columns
    figure, axes = plt.subplots(rows, columns, figsize=(3.0 * columns + 0.8, 2.6 * rows),
                                squeeze=False)
    limit = 0.5
    image = None
    for index, axis in enumerate(axes.flat):
        axis.set_xticks([])
        axis.set_yticks([])
        axis.set_aspect("equal")
        if index >= len(panels):
            axis.axis("off")
            continue
        name, p, moved = panels[index]
        if moved is None:
            axis.scatter(p[:, 0], p[:, 1], s=0.1, c="0.35", linewidths=0, rasterized=True)
            axis.set_title("input\n%d points" % len(p), fontsize=8)
        else:
            image = axis.scatter(p[:, 0], p[:, 1], s=0.1, c=moved / spacing, cmap="viridis",
                                 vmin=0, vmax=limit, linewidths=0, rasterized=True)
            axis.set_title("%s\n%d kept, median move %.2f s" %
                           (name, len(p), numpy.median(moved) / spacing), fontsize=8)
    if image is not None:
        bar = figure.colorbar(image, ax=list(axes.flat), shrink=0.6)
        bar.set_label("distance moved / mean spacing s (clipped at %g)" % limit, fontsize=8)
    figure.savefig(path, dpi=80, metadata={"Copyright": SPDX[0], "Comment": SPDX[1]})
    plt.close(figure)


def build_benchmark(build):
    """The dmls_benchmark program of a build tree (configured and built when absent)."""
    program = os.path.join(build, "bin", "dmls_benchmark")
    if not os.path.exists(os.path.join(build, "build.ninja")) and \
            not os.path.exists(os.path.join(build, "Makefile")):
        if os.path.abspath(build) == os.path.join(ROOT, "build", "paraview"):
            subprocess.check_call(["bash", os.path.join(ROOT, "Tools", "build.sh"), "paraview"])
        else:
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-G", "Ninja",
                                   "-DCMAKE_BUILD_TYPE=Release",
                                   "-DPython3_EXECUTABLE=/usr/bin/python3"])
    subprocess.check_call(["cmake", "--build", build, "--target", "dmls_benchmark", "-j", "2"],
                          stdout=subprocess.DEVNULL)
    return program


def machine():
    model = "unknown"
    try:
        for line in subprocess.check_output(["lscpu"], text=True).split("\n"):
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    memory = 0.0
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                memory = int(line.split()[1]) / 1024.0 / 1024.0
    try:
        commit = subprocess.check_output(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                                         text=True).strip()
        # Uncommitted changes to the code measured make the label say so.
        changed = subprocess.check_output(
            ["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no", "--",
             "Filters", "Benchmarks/pcl", "Benchmarks/*.cxx", "Benchmarks/*.h", "CMakeLists.txt"],
            text=True).strip()
        if changed:
            commit += " with uncommitted changes"
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    return {"cpus": os.cpu_count(), "model": model, "memory_gib": memory,
            "system": platform.platform(), "commit": commit,
            "tunables": TOOL_ENVIRONMENT.get("GLIBC_TUNABLES", ""),
            "date": datetime.date.today().isoformat()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="smoke test: small cases only")
    parser.add_argument("--no-pcl", action="store_true", help="leave the PCL peers out")
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "paraview"),
                        help="build tree holding bin/dmls_benchmark (default build/paraview)")
    parser.add_argument("--output", help="folder for the tables, report and plots")
    parser.add_argument("--report-only", action="store_true",
                        help="rewrite report and plots from the tables in the output folder")
    parser.add_argument("--parts", default="grid,dense,scaling,sweep,scan",
                        help="comma-separated subset of grid,dense,scaling,sweep,scan")
    parser.add_argument("--models", help="comma-separated subset of the grid's models")
    parser.add_argument("--no-build", action="store_true",
                        help="use the build tree's dmls_benchmark as it is")
    parser.add_argument("--skip-setup", action="store_true", help="do not run Benchmarks/setup.sh")
    parser.add_argument("--timeout", type=float, default=1800.0,
                        help="seconds after which one run is killed")
    args = parser.parse_args()
    output = args.output or (os.path.join(WORK, "quick") if args.quick
                             else os.path.join(HERE, "results"))
    os.makedirs(output, exist_ok=True)
    sys.path.insert(0, HERE)
    import report

    # Only the committed results refresh the README (not --quick, not another --output).
    results = os.path.join(HERE, "results")
    readme = os.path.join(HERE, "README.md") \
        if not args.quick and os.path.abspath(output) == results else None
    if args.report_only:
        report.write(output, quick=args.quick, readme=readme)
        return 0

    if not args.skip_setup:
        subprocess.check_call(["bash", os.path.join(HERE, "setup.sh")] +
                              (["--no-pcl"] if args.no_pcl else []))
    benchmark = os.path.join(args.build, "bin", "dmls_benchmark") if args.no_build \
        else build_benchmark(args.build)
    with_pcl = not args.no_pcl and os.path.exists(PCL_PEER)
    work = os.path.join(WORK, "work-quick" if args.quick else "work")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runner = Runner(benchmark, work, with_pcl, args.timeout)
    parts = set(args.parts.split(","))
    start = time.monotonic()
    info = machine()  # before the runs: the commit measured

    all_methods = [m for _, ms in FAMILIES for m, _ in ms] + ["delaunay"]
    if args.quick:
        grid_models = ["bunny00", "fandisk"]
        grid = dict(samples=5000, noises=[0.005], outliers=[(0.0, 0.0), (0.02, 0.01)],
                    methods=list(DEFAULTS.values()) + ["delaunay"])
        scaling = dict(model="triceratops", sizes=[5000, 20000], repeats={5000: 3, 20000: 1},
                       methods=["dmls", "delaunay", "jet24", "knn20", "pcl-mls-r3"])
        sweep = dict(models=["fandisk"], radii=[1.5, 8], noises=[0.005],
                     outliers=[(0.0, 0.0)])
        scan_methods = ["dmls", "jet24", "pcl-mls-r3"]
        dense = dict(samples=10000, methods=["dmls", "sor+jet24"])
    else:
        grid_models = list(MODELS)
        grid = dict(samples=20000, noises=[0.0025, 0.005, 0.01],
                    outliers=[(0.0, 0.0), (0.02, 0.01)], methods=all_methods)
        scaling = dict(model="dragon", sizes=[25000, 100000, 400000, 1000000],
                       repeats={25000: 3, 100000: 3, 400000: 3, 1000000: 1},
                       methods=["dmls", "delaunay", "knn20", "jet24", "pcl-mls-r3"],
                       largest_without=["knn20"])
        sweep = dict(models=["armadillo", "fandisk"], radii=[1, 1.5, 8, 12],
                     noises=[0.0025, 0.005, 0.01], outliers=[(0.0, 0.0)])
        scan_methods = ["dmls", "knn20", "jet24", "sor+jet24", "bilateral40", "bilateral120",
                        "pcl-mls-r3", "pcl-sor+mls-r3"]
        dense = dict(samples=100000,
                     methods=["dmls", "delaunay", "sor+jet24", "pcl-mls-r3", "pcl-sor+mls-r3"])
    if args.models:
        grid_models = [m for m in args.models.split(",") if m in MODELS]
        sweep["models"] = [m for m in sweep["models"] if m in grid_models]
    seed = 1

    if "grid" in parts:
        rows = []
        for model in grid_models:
            for noise in grid["noises"]:
                for uniform, clustered in grid["outliers"]:
                    rows += run_case(runner, "grid", model, MODELS[model], grid["samples"], noise,
                                     uniform, clustered, seed, grid["methods"])
                    write_tsv(os.path.join(output, "grid.tsv"), rows)
                    print("grid: %s noise %g outliers %g+%g done (%.0f s)" %
                          (model, noise, uniform, clustered, time.monotonic() - start),
                          flush=True)
    if "dense" in parts:
        rows = []
        for model in grid_models:
            rows += run_case(runner, "dense", model, MODELS[model], dense["samples"], 0.005,
                             0.02, 0.01, seed, dense["methods"])
            write_tsv(os.path.join(output, "dense.tsv"), rows)
            print("dense: %s done (%.0f s)" % (model, time.monotonic() - start), flush=True)
    if "scaling" in parts:
        rows = []
        for size in scaling["sizes"]:
            # The largest size once, and without what the time budget cannot afford there.
            methods = [m for m in scaling["methods"] if size < max(scaling["sizes"]) or
                       m not in scaling.get("largest_without", [])]
            rows += run_case(runner, "scaling", scaling["model"], MODELS[scaling["model"]], size,
                             0.005, 0.0, 0.0, seed, methods, repeats=scaling["repeats"][size])
            write_tsv(os.path.join(output, "scaling.tsv"), rows)
            print("scaling: %d points done (%.0f s)" % (size, time.monotonic() - start),
                  flush=True)
    if "sweep" in parts and with_pcl:
        rows = []
        methods = ["pcl-mls-r%g" % r for r in sweep["radii"]]
        for r in sweep["radii"]:
            FAMILY_OF["pcl-mls-r%g" % r] = "PCL MLS"
            PARAMETER_OF["pcl-mls-r%g" % r] = "r=%gs" % r
        for model in sweep["models"]:
            for noise in sweep["noises"]:
                for uniform, clustered in sweep["outliers"]:
                    rows += run_case(runner, "sweep", model, MODELS[model], grid["samples"], noise,
                                     uniform, clustered, seed, methods)
        write_tsv(os.path.join(output, "sweep.tsv"), rows)
        print("sweep done (%.0f s)" % (time.monotonic() - start), flush=True)
    if "scan" in parts:
        rows = scan_part(runner, scan_methods, output)
        write_tsv(os.path.join(output, "scan.tsv"), rows)
        print("scan done (%.0f s)" % (time.monotonic() - start), flush=True)

    info.update({"seconds": time.monotonic() - start, "quick": args.quick, "pcl": with_pcl,
                 "grid_samples": grid["samples"], "scaling_model": scaling["model"],
                 "failures": len(runner.failures)})
    machine_path = os.path.join(output, "machine.tsv")
    if parts != {"grid", "dense", "scaling", "sweep", "scan"} and os.path.exists(machine_path):
        # A partial run keeps the description of the last full one.
        machine_path = os.path.join(work, "machine.tsv")
    with open(machine_path, "w") as f:
        f.write("".join("# %s\n" % line for line in SPDX))
        for key, value in info.items():
            f.write("%s\t%s\n" % (key, value))
    count = report.write(output, quick=args.quick, readme=readme)
    for failure in runner.failures:
        print("FAILED: " + failure, file=sys.stderr)
    print("benchmark: %d rows, %d failed runs, %.0f s; report in %s" %
          (count, len(runner.failures), time.monotonic() - start, output))
    return 1 if runner.failures or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
