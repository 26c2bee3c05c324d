#!/usr/bin/env python3
"""bench/run_bench.py — runs the benchmark scenes on every implementation and compares them.

Each implementation runs in its own process (gl_compat and Debian's OSMesa both export the GL
entry points), built from the same scene code: bench_ours (gl_compat) and bench_ref (OSMesa).

  gl_compat-1t     bench_ours, GL_COMPAT_THREADS=1, GL_COMPAT_PROFILE=exact
  gl_compat-lp-1t  bench_ours, GL_COMPAT_THREADS=1, GL_COMPAT_PROFILE=llvmpipe
  gl_compat-all    bench_ours, GL_COMPAT_THREADS unset (the library's default: all cores), exact
  llvmpipe-1t    bench_ref,  LP_NUM_THREADS=1
  llvmpipe-all   bench_ref,  LP_NUM_THREADS unset (llvmpipe's default: all cores)
  llvmpipe-noaos bench_ref,  LP_NUM_THREADS=1, GALLIVM_PERF=no_quad_lod,no_aos_sampling
  softpipe       bench_ref,  GALLIUM_DRIVER=softpipe (single-threaded; fewer frames, it is slow)

Error against a ground truth (issue 5): for every scene with a description (bench/SceneDesc.cpp)
each implementation also renders one frame at --truth-size with --ppm, and bench_truth (--truth)
measures it against the scene's ground truth (bench/Truth.cpp: analytic geometry, ≥ 16×16
stratified samples per pixel in double, adaptive to a standard error of 0.25/255; cached in
--truth-cache): RMSE, PSNR, mean and max error in 1/255, and the difference against llvmpipe-1t.

Scaling (unless --no-scaling): time against resolution (--scaling-sizes, scene
--scaling-scene) and against triangle count (the "[scaling]" grid scenes and tris8k), for the
implementations in --scaling-impls. plot_bench.py then draws the PNG plots (matplotlib).

Every (scene, implementation) process run is repeated --repeats times, interleaved round by
round so that machine drift hits every implementation alike; the figures are medians over the
runs of each run's median frame time. Ratios are speed ratios (llvmpipe ms / X ms: above 1 means
X is faster) against llvmpipe with the same thread count: 1 thread against 1 thread (softpipe
counts as 1 thread), all cores against all cores. These machines are noisy: compare only figures
from one run of this script (DESIGN.md "Performance").

Writes results.json (--out) and results.md beside it, and prints the markdown table.
Exit status: 0 when every run that was attempted succeeded (a missing bench_ours is skipped with
a message, not a failure), 1 otherwise.
"""
import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import time

# Knobs this script controls; they are removed from the inherited environment so a stray
# setting in the caller's shell cannot silently change what an entry measures.
CONTROLLED_ENV = ("GL_COMPAT_THREADS", "GL_COMPAT_PROFILE", "LP_NUM_THREADS", "GALLIUM_DRIVER",
                  "LIBGL_ALWAYS_SOFTWARE", "GALLIVM_PERF")
# Knobs recorded (not changed) because they alter what runs.
RECORDED_ENV = ("GL_COMPAT_GENERIC", "LP_PERF", "LP_DEBUG")

IMPLS = [
    {"name": "gl_compat-1t", "binary": "ours",
     "env": {"GL_COMPAT_THREADS": "1", "GL_COMPAT_PROFILE": "exact"},
     "threads": "1", "baseline": "llvmpipe-1t"},
    {"name": "gl_compat-lp-1t", "binary": "ours",
     "env": {"GL_COMPAT_THREADS": "1", "GL_COMPAT_PROFILE": "llvmpipe"},
     "threads": "1", "baseline": "llvmpipe-1t"},
    {"name": "gl_compat-all", "binary": "ours", "env": {"GL_COMPAT_PROFILE": "exact"}, "threads": "all",
     "baseline": "llvmpipe-all"},
    {"name": "llvmpipe-1t", "binary": "ref", "env": {"LP_NUM_THREADS": "1"}, "threads": "1",
     "baseline": "llvmpipe-1t", "expect_renderer": "llvmpipe"},
    {"name": "llvmpipe-all", "binary": "ref", "env": {}, "threads": "all",
     "baseline": "llvmpipe-all", "expect_renderer": "llvmpipe"},
    {"name": "llvmpipe-noaos", "binary": "ref",
     "env": {"LP_NUM_THREADS": "1", "GALLIVM_PERF": "no_quad_lod,no_aos_sampling"}, "threads": "1",
     "baseline": "llvmpipe-1t", "expect_renderer": "llvmpipe"},
    {"name": "softpipe", "binary": "ref", "env": {"GALLIUM_DRIVER": "softpipe"}, "threads": "1",
     "baseline": "llvmpipe-1t", "slow": True, "expect_renderer": "softpipe"},
]


def log(msg):
    print(msg, flush=True)


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ours", help="path to bench_ours (gl_compat); skipped if missing")
    p.add_argument("--ref", help="path to bench_ref (Debian OSMesa); skipped if missing")
    p.add_argument("--out", default=os.path.join("bench", "results.json"),
                   help="results.json path (default: ./bench/results.json); results.md beside it")
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--warmup", type=int, default=5)
    p.add_argument("--slow-frames", type=int, default=20, help="frames for softpipe")
    p.add_argument("--slow-warmup", type=int, default=1, help="warm-up frames for softpipe")
    p.add_argument("--repeats", type=int, default=3,
                   help="process runs per entry (softpipe, being slow, runs once)")
    p.add_argument("--scenes", help="comma-separated scene names (default: all)")
    p.add_argument("--impls", help="comma-separated implementation names (default: all): "
                   + ",".join(i["name"] for i in IMPLS))
    p.add_argument("--timeout", type=float, default=900, help="seconds per process run")
    p.add_argument("--truth", help="path to bench_truth; without it no error is measured")
    p.add_argument("--truth-size", type=int, default=512,
                   help="image side for the error measurement (default 512)")
    p.add_argument("--truth-cache", help="ground-truth cache directory (default: truth/ beside --out)")
    p.add_argument("--max-rounds", type=int, default=64,
                   help="ground truth: cap on rounds of 16×16 samples per pixel (default 64)")
    p.add_argument("--no-scaling", action="store_true", help="skip the scaling curves")
    p.add_argument("--scaling-scene", default="texquad_tri", help="scene of the resolution curve")
    p.add_argument("--scaling-sizes", default="256,512,1024,2048")
    p.add_argument("--scaling-tri-size", type=int, default=512,
                   help="image side of the triangle-count curve (default 512)")
    p.add_argument("--scaling-frames", type=int, default=10)
    p.add_argument("--scaling-impls", default="gl_compat-1t,gl_compat-all,llvmpipe-1t,llvmpipe-all")
    p.add_argument("--no-plots", action="store_true", help="do not run plot_bench.py")
    return p.parse_args()


def usable(path):
    return bool(path) and os.path.isfile(path) and os.access(path, os.X_OK)


def list_scenes(binary):
    out = subprocess.run([binary, "--list"], check=True, capture_output=True, text=True).stdout
    scenes = []
    for line in out.splitlines():
        if line.strip():
            name, _, summary = line.partition("\t")
            scenes.append((name, summary))
    return scenes


def impl_env(impl):
    env = {k: v for k, v in os.environ.items() if k not in CONTROLLED_ENV}
    env.update(impl["env"])
    return env


def run_once(binary, impl, scene, args, size=None, frames=None, warmup=None, ppm=None):
    slow = impl.get("slow", False)
    if frames is None:
        frames = args.slow_frames if slow else args.frames
    if warmup is None:
        warmup = args.slow_warmup if slow else args.warmup
    cmd = [binary, "--scene", scene, "--size", str(size or args.size), "--frames", str(frames),
           "--warmup", str(warmup), "--json"]
    if ppm:
        cmd += ["--ppm", ppm]
    t0 = time.monotonic()
    try:
        proc = subprocess.run(cmd, env=impl_env(impl), capture_output=True, text=True,
                              timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return None, f"timed out after {args.timeout:.0f} s", time.monotonic() - t0
    wall = time.monotonic() - t0
    if proc.returncode != 0:
        return None, f"exit status {proc.returncode}: {proc.stderr.strip()[-500:]}", wall
    lines = [l for l in proc.stdout.splitlines() if l.strip()]
    try:
        result = json.loads(lines[-1])
    except (IndexError, json.JSONDecodeError) as e:
        return None, f"no JSON on stdout ({e}): {proc.stdout[-300:]!r}", wall
    if proc.stderr.strip():
        result["stderr"] = proc.stderr.strip()[-500:]
    return result, None, wall


def summarize(runs, impl):
    """Medians over process runs of each run's median frame time."""
    ms = statistics.median(r["median_ms"] for r in runs)
    first = runs[0]
    covered = first["covered_pixels"]
    tris = first["triangles_per_frame"]
    return {
        "median_ms": ms,
        "mpixels_per_s": covered / (ms * 1000.0) if ms > 0 else 0.0,
        "mtriangles_per_s": tris / (ms * 1000.0) if ms > 0 else 0.0,
        "peak_rss_kb": int(statistics.median(r["peak_rss_kb"] for r in runs)),
        "covered_pixels": covered,
        "triangles_per_frame": tris,
        "renderer": first["gl_renderer"],
        "gl_version": first["gl_version"],
        "image_hash": first["image_hash"],
        "frames": first["frames"],
        "warmup": first["warmup"],
        "threads": impl["threads"],
        "env": {**impl["env"], **{k: None for k in CONTROLLED_ENV if k not in impl["env"]}},
        "run_median_ms": [r["median_ms"] for r in runs],
        "spread": (max(r["median_ms"] for r in runs) - min(r["median_ms"] for r in runs))
                  / (2 * ms) if ms > 0 else 0.0,
        "run_min_ms": [r["min_ms"] for r in runs],
        "gl_errors": sorted({r["gl_error"] for r in runs if r["gl_error"]}),
        **({"gl_compat_stats_per_frame": first["gl_compat_stats_per_frame"]}
           if "gl_compat_stats_per_frame" in first else {}),
    }


def measure_errors(scenes, impls, binaries, args, failures):
    """One frame per (scene, implementation) at --truth-size with --ppm, then bench_truth per
    scene: the metrics against the ground truth and against llvmpipe-1t."""
    errors, truths = {}, {}
    if not usable(args.truth):
        log("run_bench: no bench_truth (--truth): error against the ground truth not measured")
        return errors, truths
    out_dir = os.path.dirname(os.path.abspath(args.out))
    img_dir = os.path.join(out_dir, "images")
    cache = args.truth_cache or os.path.join(out_dir, "truth")
    os.makedirs(img_dir, exist_ok=True)
    os.makedirs(cache, exist_ok=True)
    n = args.truth_size
    log(f"run_bench: error images at {n}×{n} against the ground truth (cache {cache})")
    for scene, _ in scenes:
        images = []
        for impl in impls:
            ppm = os.path.join(img_dir, f"{scene}_{impl['name']}_{n}.ppm")
            result, err, wall = run_once(binaries[impl["binary"]], impl, scene, args, size=n,
                                         frames=1, warmup=0, ppm=ppm)
            if err:
                failures.append(f"{scene} / {impl['name']} image: {err}")
                log(f"  image {scene:<14} {impl['name']:<15}: FAILED ({err})")
                continue
            images.append((impl["name"], ppm))
        t0 = time.monotonic()
        cmd = [args.truth, "--scene", scene, "--size", str(n), "--cache", cache,
               "--max-rounds", str(args.max_rounds),
               "--png", os.path.join(img_dir, f"{scene}_truth_{n}.png"), "--against", "llvmpipe-1t"]
        for name, ppm in images:
            cmd += ["--image", f"{name}={ppm}"]
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        out, errtext = proc.communicate(timeout=args.timeout)
        if proc.returncode != 0:
            if "unknown scene" in errtext:
                log(f"  truth {scene}: no scene description, no ground truth")
                continue
            failures.append(f"{scene} truth: exit {proc.returncode}: {errtext.strip()[-300:]}")
            log(f"  truth {scene}: FAILED ({errtext.strip()[-300:]})")
            continue
        data = json.loads(out.strip().splitlines()[-1])
        t = data["truth"]
        truths[scene] = {**t, "cached": data["cached"], "compute_s": data["compute_s"],
                         "digest": data["digest"], "size": n}
        for name, m in data["images"].items():
            errors[(scene, name)] = {**m, **({"vs_llvmpipe": data["vs_against"][name]}
                                           if name in data.get("vs_against", {}) else {})}
        log(f"  truth {scene:<14} {'cached' if data['cached'] else 'computed'} "
            f"({data['compute_s']:.1f} s to compute, {time.monotonic() - t0:.1f} s now): "
            f"standard error max {t['se_max_255']:.3f}/255, rms {t['se_rms_255']:.3f}/255, "
            f"{100 * t['pixels_at_target']:.1f}% of pixels ≤ {t['target_se_255']:.2f}/255, "
            f"{t['samples_per_pixel_mean']:.0f} samples/pixel on average")
        for name, m in data["images"].items():
            if "rmse_255" in m:
                log(f"    {name:<16} RMSE {m['rmse_255']:7.3f}  PSNR {m['psnr_db']:6.2f} dB  "
                    f"max {m['max_abs_255']:6.1f}")
    return errors, truths


def measure_scaling(all_scenes, impls, binaries, args, failures):
    """Time against resolution and against triangle count, one process run per point."""
    wanted = args.scaling_impls.split(",")
    chosen = [i for i in impls if i["name"] in wanted]
    names = [n for n, _ in all_scenes]
    tri_scenes = [n for n in ("grid1k", "tris8k", "grid10k", "grid100k", "grid1m") if n in names]
    series = {"resolution": {"scene": args.scaling_scene, "points": {}},
              "triangles": {"size": args.scaling_tri_size, "points": {}}}
    sizes = [int(x) for x in args.scaling_sizes.split(",") if x]
    jobs = [("resolution", args.scaling_scene, sz) for sz in sizes] + \
           [("triangles", sc, args.scaling_tri_size) for sc in tri_scenes]
    total = len(jobs) * len(chosen)
    done = 0
    log(f"run_bench: scaling curves, {total} runs")
    for kind, scene, size in jobs:
        for impl in chosen:
            done += 1
            # Beyond 2×10^5 triangles a frame can take seconds: 3 frames after 1 warm-up keep
            # the full run inside its ~10 minutes (the point is the curve's shape, not 1 %).
            big = scene in ("grid1m",)
            result, err, wall = run_once(binaries[impl["binary"]], impl, scene, args, size=size,
                                         frames=3 if big else args.scaling_frames,
                                         warmup=1 if big else 2)
            prefix = f"[{done:>3}/{total}] {kind:<10} {scene:<12} {size:>5}² {impl['name']:<15}"
            if err:
                log(f"{prefix}: FAILED ({err})")
                failures.append(f"scaling {scene} {size} / {impl['name']}: {err}")
                continue
            log(f"{prefix}: {result['median_ms']:9.3f} ms/frame ({wall:.1f} s)")
            series[kind]["points"].setdefault(impl["name"], []).append({
                "scene": scene, "size": size, "median_ms": result["median_ms"],
                "triangles_per_frame": result["triangles_per_frame"],
                "covered_pixels": result["covered_pixels"], "peak_rss_kb": result["peak_rss_kb"]})
    return series


def git_commit(path):
    try:
        return subprocess.run(["git", "-C", path, "rev-parse", "--short=12", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or None


def loadavg():
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "?"


def fmt(v, spec):
    return "—" if v is None else format(v, spec)


def markdown(results):
    meta = results["meta"]
    out = [f"# gl_compat benchmark — {meta['date']}", "",
           f"Timing at {meta['size']}×{meta['size']}, {meta['frames']} frames after {meta['warmup']} warm-up "
           f"(softpipe {meta['slow_frames']} after {meta['slow_warmup']}, one run), median of "
           f"{meta['repeats']} process runs; {meta['cpu_count']} cores ({meta['cpu_model']}); "
           f"commit {meta['git_commit'] or '?'}.",
           "“vs llvmpipe” is llvmpipe's ms/frame over this one's, against llvmpipe with the same "
           "thread count (above 1: faster than llvmpipe). “spread” is half the range of the "
           "per-run medians over their median: the run-to-run noise. Load average "
           f"{meta['loadavg_start']} at the start, {meta['loadavg_end']} at the end. "
           "Compare only within one run.", ""]
    if meta.get("truth_size"):
        out += [f"Error at {meta['truth_size']}×{meta['truth_size']} against each scene's ground truth "
                "(bench/Truth.cpp: the scene description sampled in double, ≥ 16×16 stratified samples "
                "per pixel, box filter, the texture as a continuous function), in 1/255 over R, G, B. "
                "“Δ llvmpipe” is the RMSE against llvmpipe-1t's image and the pixels that differ. "
                "The 8-bit floor is the RMSE of the truth rounded to bytes: no 8-bit image does better.",
                ""]
        out += summary_table(results)
    for scene, data in results["scenes"].items():
        out += [f"## {scene} — {data['summary']}", ""]
        t = data.get("truth")
        if t:
            out += [f"Ground truth {t['size']}²: standard error max {t['se_max_255']:.3f}/255, rms "
                    f"{t['se_rms_255']:.3f}/255; {100 * t['pixels_at_target']:.2f}% of pixels at ≤ "
                    f"{t['target_se_255']:.2f}/255 ({t['pixels_at_cap']} at the cap of "
                    f"{meta['truth_max_rounds'] * 256} samples); {t['samples_per_pixel_mean']:.0f} "
                    f"samples/pixel on average; 8-bit floor {t['rmse_8bit_floor_255']:.3f}; "
                    f"{'cached' if t['cached'] else 'computed'} ({t['compute_s']:.1f} s).", ""]
        out += ["| implementation | threads | ms/frame | spread | Mpixel/s | Mtri/s | vs llvmpipe "
                "| peak RSS MB | RMSE | PSNR dB | max err | Δ llvmpipe RMSE (px) | renderer |",
                "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
        for name, r in data["results"].items():
            e = r.get("error", {})
            vs = e.get("vs_llvmpipe")
            out.append(f"| {name} | {r['threads']} | {r['median_ms']:.3f} | "
                       f"±{100 * r['spread']:.0f}% | "
                       f"{r['mpixels_per_s']:.1f} | {r['mtriangles_per_s']:.3f} | "
                       f"{fmt(r.get('vs_llvmpipe'), '.2f')} | {r['peak_rss_kb'] / 1024:.1f} | "
                       f"{fmt(e.get('rmse_255'), '.3f')} | {fmt(e.get('psnr_db'), '.2f')} | "
                       f"{fmt(e.get('max_abs_255'), '.1f')} | "
                       f"{(format(vs['rmse_255'], '.3f') + ' (' + str(vs['pixels_differ']) + ')') if vs else '—'} | "
                       f"{r['renderer']} |")
        if data.get("notes"):
            out += [""] + [f"- {note}" for note in data["notes"]]
        out.append("")
    sc = results.get("scaling") or {}
    for kind, label in (("resolution", "resolution"), ("triangles", "triangle count")):
        ser = sc.get(kind)
        if not ser or not ser["points"]:
            continue
        head = (f"## Scaling with {label} — "
                + (f"scene {ser['scene']}" if kind == "resolution" else f"{ser['size']}² grid scenes")
                + " (ms/frame)")
        pts = ser["points"]
        xs = sorted({p["size"] if kind == "resolution" else p["triangles_per_frame"]
                     for v in pts.values() for p in v})
        out += [head, "", "| implementation | " + " | ".join(
            (f"{x}²" if kind == "resolution" else f"{x:,}") for x in xs) + " |",
            "|---|" + "---:|" * len(xs)]
        for name, v in pts.items():
            by = {(p["size"] if kind == "resolution" else p["triangles_per_frame"]): p["median_ms"] for p in v}
            out.append(f"| {name} | " + " | ".join(fmt(by.get(x), ".2f") for x in xs) + " |")
        out.append("")
    if results.get("plots"):
        out += ["## Plots", ""] + [f"- {p}" for p in results["plots"]] + [""]
    if results["skipped"]:
        out += ["## Skipped", ""] + [f"- {s}" for s in results["skipped"]] + [""]
    if results["failures"]:
        out += ["## Failures", ""] + [f"- {f}" for f in results["failures"]] + [""]
    return "\n".join(out)


def summary_table(results):
    """One line per scene: ms/frame and RMSE of each implementation side by side."""
    impls = []
    for data in results["scenes"].values():
        for name in data["results"]:
            if name not in impls:
                impls.append(name)
    out = ["## Summary: ms/frame / RMSE against the truth", "",
           "| scene | " + " | ".join(impls) + " |", "|---|" + "---:|" * len(impls)]
    for scene, data in results["scenes"].items():
        cells = []
        for name in impls:
            r = data["results"].get(name)
            if not r:
                cells.append("—")
                continue
            e = r.get("error", {}).get("rmse_255")
            cells.append(f"{r['median_ms']:.2f} / {fmt(e, '.2f')}")
        out.append(f"| {scene} | " + " | ".join(cells) + " |")
    return out + [""]


def plot(results, out_json):
    """Runs plot_bench.py with an interpreter that has matplotlib (Debian's python3-matplotlib
    lives in /usr/bin/python3's path, which a pyenv or venv python on PATH may not see)."""
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_bench.py")
    for py in (sys.executable, "/usr/bin/python3"):
        if not py or not os.path.exists(py):
            continue
        probe = subprocess.run([py, "-c", "import matplotlib"], capture_output=True)
        if probe.returncode == 0:
            proc = subprocess.run([py, script, out_json], capture_output=True, text=True)
            if proc.returncode != 0:
                log(f"run_bench: plot_bench.py failed: {proc.stderr.strip()[-500:]}")
                return []
            return [l for l in proc.stdout.splitlines() if l.endswith(".png")]
    log("run_bench: matplotlib not found (bash scripts/deps.sh bench installs it): no plots")
    return []


def main():
    args = parse_args()
    binaries = {"ours": args.ours, "ref": args.ref}
    wanted = set(args.impls.split(",")) if args.impls else None
    if wanted:
        unknown = wanted - {i["name"] for i in IMPLS}
        if unknown:
            sys.exit(f"run_bench: unknown implementation(s): {', '.join(sorted(unknown))}")
    skipped, failures = [], []
    impls = []
    for impl in IMPLS:
        if wanted and impl["name"] not in wanted:
            continue
        path = binaries[impl["binary"]]
        if not usable(path):
            msg = (f"{impl['name']}: bench_{impl['binary']} not found "
                   f"({path or 'no --' + impl['binary'] + ' given'}), skipped")
            log(f"run_bench: {msg}")
            skipped.append(msg)
            continue
        impls.append(impl)
    if not impls:
        sys.exit("run_bench: nothing to run (neither --ours nor --ref is an executable)")

    lister = next(binaries[i["binary"]] for i in impls)
    all_scenes = list_scenes(lister)
    if args.scenes:
        names = args.scenes.split(",")
        known = dict(all_scenes)
        missing = [n for n in names if n not in known]
        if missing:
            sys.exit(f"run_bench: unknown scene(s): {', '.join(missing)}")
        scenes = [(n, known[n]) for n in names]
    else:
        scenes = [(n, sm) for n, sm in all_scenes if not sm.startswith("[scaling]")]

    load_start = loadavg()
    if os.getloadavg()[0] > 0.5:
        log(f"run_bench: note: load average {load_start} — other work is running, expect noise")
    runs = {(s, i["name"]): [] for s, _ in scenes for i in impls}
    total = sum(1 if i.get("slow") else args.repeats for _ in scenes for i in impls)
    done = 0
    log(f"run_bench: {len(scenes)} scene(s) × {len(impls)} implementation(s) × "
        f"{args.repeats} run(s) at {args.size}×{args.size}")
    for rep in range(args.repeats):
        for scene, _ in scenes:
            for impl in impls:
                key = (scene, impl["name"])
                if rep > 0 and not runs[key]:
                    continue  # failed on its first run: do not retry it every round
                if rep > 0 and impl.get("slow"):
                    continue  # softpipe: one run of --slow-frames frames is the whole budget
                done += 1
                result, err, wall = run_once(binaries[impl["binary"]], impl, scene, args)
                prefix = f"[{done:>3}/{total}] {scene:<10} {impl['name']:<14} run {rep + 1}"
                if err:
                    log(f"{prefix}: FAILED ({err})")
                    failures.append(f"{scene} / {impl['name']} run {rep + 1}: {err}")
                    continue
                runs[key].append(result)
                log(f"{prefix}: {result['median_ms']:9.3f} ms/frame "
                    f"{result['mpixels_per_s']:8.1f} Mpixel/s  ({wall:.1f} s)")

    errors, truths = measure_errors(scenes, impls, binaries, args, failures)
    scaling = {} if args.no_scaling else measure_scaling(all_scenes, impls, binaries, args, failures)

    results = {
        "meta": {
            "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
            "host": platform.node(), "cpu_model": cpu_model(), "cpu_count": os.cpu_count(),
            "size": args.size, "frames": args.frames, "warmup": args.warmup,
            "slow_frames": args.slow_frames, "slow_warmup": args.slow_warmup,
            "repeats": args.repeats, "ours": args.ours, "ref": args.ref,
            "git_commit": git_commit(os.path.dirname(os.path.abspath(__file__))),
            "loadavg_start": load_start, "loadavg_end": loadavg(),
            "recorded_env": {k: os.environ[k] for k in RECORDED_ENV if k in os.environ},
            "ratio": "llvmpipe median ms / this median ms, same thread count",
            "truth_size": args.truth_size if args.truth else None,
            "truth_max_rounds": args.max_rounds,
            "error_units": "1/255 of full scale, over R, G and B",
        },
        "scaling": scaling,
        "scenes": {}, "ratios": {}, "skipped": skipped, "failures": failures,
    }
    for scene, summary in scenes:
        entry = {"summary": summary, "results": {}, "notes": []}
        if scene in truths:
            entry["truth"] = truths[scene]
        for impl in impls:
            r = runs[(scene, impl["name"])]
            if not r:
                continue
            s = summarize(r, impl)
            expect = impl.get("expect_renderer")
            if expect and expect not in s["renderer"]:
                entry["notes"].append(f"{impl['name']}: renderer is '{s['renderer']}', "
                                      f"expected {expect}")
            if s["gl_errors"]:
                entry["notes"].append(f"{impl['name']}: GL errors {s['gl_errors']}")
            if (scene, impl["name"]) in errors:
                s["error"] = errors[(scene, impl["name"])]
            entry["results"][impl["name"]] = s
        res = entry["results"]
        for impl in impls:
            r = res.get(impl["name"])
            base = res.get(impl["baseline"])
            if not r:
                continue
            r["compared_with"] = impl["baseline"] if base else None
            r["vs_llvmpipe"] = base["median_ms"] / r["median_ms"] if base and r["median_ms"] > 0 \
                else None
            if base and r["covered_pixels"] != base["covered_pixels"]:
                entry["notes"].append(
                    f"{impl['name']} covers {r['covered_pixels']} pixels, {impl['baseline']} "
                    f"{base['covered_pixels']}: the ratio compares different work")
        # Image checks, not judgements (the conformance suite judges differences): our output
        # must not depend on the thread count or on the run (DESIGN.md "Numerics"), and matching
        # llvmpipe's image bit for bit is worth knowing.
        for name, r in res.items():
            hashes = sorted({x["image_hash"] for x in runs[(scene, name)]})
            if len(hashes) > 1:
                entry["notes"].append(f"{name}: the image differs between runs ({hashes})")
        if "gl_compat-1t" in res and "gl_compat-all" in res and \
                res["gl_compat-1t"]["image_hash"] != res["gl_compat-all"]["image_hash"]:
            entry["notes"].append("gl_compat: the image depends on the thread count "
                                  "(1 thread and all threads differ)")
        if "llvmpipe-1t" in res:
            for name in ("gl_compat-1t", "gl_compat-lp-1t", "gl_compat-all"):
                if name in res:
                    same = res[name]["image_hash"] == res["llvmpipe-1t"]["image_hash"]
                    res[name]["image_matches_llvmpipe"] = same
                    entry["notes"].append(f"{name}: image {'identical to' if same else 'differs from'}"
                                          " llvmpipe's")
        ratios = {}
        for ours, ref in (("gl_compat-1t", "llvmpipe-1t"), ("gl_compat-lp-1t", "llvmpipe-1t"),
                          ("gl_compat-all", "llvmpipe-all"),
                          ("softpipe", "llvmpipe-1t")):
            if ours in res and ref in res:
                ratios[f"{ours} vs {ref}"] = res[ours]["vs_llvmpipe"]
        results["ratios"][scene] = ratios
        results["scenes"][scene] = entry

    out_json = os.path.abspath(args.out)
    os.makedirs(os.path.dirname(out_json), exist_ok=True)
    with open(out_json, "w") as f:
        json.dump(results, f, indent=2)
        f.write("\n")
    if not args.no_plots:
        results["plots"] = plot(results, out_json)
        with open(out_json, "w") as f:
            json.dump(results, f, indent=2)
            f.write("\n")
    md = markdown(results)
    out_md = os.path.join(os.path.dirname(out_json), "results.md")
    with open(out_md, "w") as f:
        f.write(md + "\n")
    log("")
    log(md)
    log(f"run_bench: wrote {out_json} and {out_md}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
