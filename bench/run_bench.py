#!/usr/bin/env python3
"""bench/run_bench.py — runs the benchmark scenes on every implementation and compares them.

Each implementation runs in its own process (gl_compat and Debian's OSMesa both export the GL
entry points), built from the same scene code: bench_ours (gl_compat) and bench_ref (OSMesa).

  gl_compat-1t     bench_ours, GL_COMPAT_THREADS=1, GL_COMPAT_PROFILE=exact
  gl_compat-lp-1t  bench_ours, GL_COMPAT_THREADS=1, GL_COMPAT_PROFILE=llvmpipe
  gl_compat-all    bench_ours, GL_COMPAT_THREADS unset (the library's default: all cores), exact
  llvmpipe-1t    bench_ref,  LP_NUM_THREADS=1
  llvmpipe-all   bench_ref,  LP_NUM_THREADS unset (llvmpipe's default: all cores)
  softpipe       bench_ref,  GALLIUM_DRIVER=softpipe (single-threaded; fewer frames, it is slow)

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
                  "LIBGL_ALWAYS_SOFTWARE")
# Knobs recorded (not changed) because they alter what runs.
RECORDED_ENV = ("GL_COMPAT_GENERIC", "GALLIVM_PERF", "LP_PERF", "LP_DEBUG")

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
    p.add_argument("--slow-frames", type=int, default=5, help="frames for softpipe")
    p.add_argument("--slow-warmup", type=int, default=1, help="warm-up frames for softpipe")
    p.add_argument("--repeats", type=int, default=3, help="process runs per entry")
    p.add_argument("--scenes", help="comma-separated scene names (default: all)")
    p.add_argument("--impls", help="comma-separated implementation names (default: all): "
                   + ",".join(i["name"] for i in IMPLS))
    p.add_argument("--timeout", type=float, default=900, help="seconds per process run")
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


def run_once(binary, impl, scene, args):
    slow = impl.get("slow", False)
    frames = args.slow_frames if slow else args.frames
    warmup = args.slow_warmup if slow else args.warmup
    cmd = [binary, "--scene", scene, "--size", str(args.size), "--frames", str(frames),
           "--warmup", str(warmup), "--json"]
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
           f"{meta['size']}×{meta['size']}, {meta['frames']} frames after {meta['warmup']} warm-up "
           f"(softpipe {meta['slow_frames']} after {meta['slow_warmup']}), median of "
           f"{meta['repeats']} process runs; {meta['cpu_count']} cores ({meta['cpu_model']}); "
           f"commit {meta['git_commit'] or '?'}.",
           "“vs llvmpipe” is llvmpipe's ms/frame over this one's, against llvmpipe with the same "
           "thread count (above 1: faster than llvmpipe). “spread” is half the range of the "
           "per-run medians over their median: the run-to-run noise. Load average "
           f"{meta['loadavg_start']} at the start, {meta['loadavg_end']} at the end. "
           "Compare only within one run.", ""]
    for scene, data in results["scenes"].items():
        out += [f"## {scene} — {data['summary']}", "",
                "| implementation | threads | ms/frame | spread | Mpixel/s | Mtri/s | vs llvmpipe "
                "| peak RSS MB | renderer |",
                "|---|---|---:|---:|---:|---:|---:|---:|---|"]
        for name, r in data["results"].items():
            out.append(f"| {name} | {r['threads']} | {r['median_ms']:.3f} | "
                       f"±{100 * r['spread']:.0f}% | "
                       f"{r['mpixels_per_s']:.1f} | {r['mtriangles_per_s']:.3f} | "
                       f"{fmt(r.get('vs_llvmpipe'), '.2f')} | {r['peak_rss_kb'] / 1024:.1f} | "
                       f"{r['renderer']} |")
        if data.get("notes"):
            out += [""] + [f"- {note}" for note in data["notes"]]
        out.append("")
    if results["skipped"]:
        out += ["## Skipped", ""] + [f"- {s}" for s in results["skipped"]] + [""]
    if results["failures"]:
        out += ["## Failures", ""] + [f"- {f}" for f in results["failures"]] + [""]
    return "\n".join(out)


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
        scenes = all_scenes

    load_start = loadavg()
    if os.getloadavg()[0] > 0.5:
        log(f"run_bench: note: load average {load_start} — other work is running, expect noise")
    runs = {(s, i["name"]): [] for s, _ in scenes for i in impls}
    total = len(runs) * args.repeats
    done = 0
    log(f"run_bench: {len(scenes)} scene(s) × {len(impls)} implementation(s) × "
        f"{args.repeats} run(s) at {args.size}×{args.size}")
    for rep in range(args.repeats):
        for scene, _ in scenes:
            for impl in impls:
                key = (scene, impl["name"])
                if rep > 0 and not runs[key]:
                    continue  # failed on its first run: do not retry it every round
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
        },
        "scenes": {}, "ratios": {}, "skipped": skipped, "failures": failures,
    }
    for scene, summary in scenes:
        entry = {"summary": summary, "results": {}, "notes": []}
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
