#!/usr/bin/env python3
"""bench/smoke_test.py — ctest `bench_smoke`: runs a bench binary for 2 frames of every scene at
64×64 (1 frame of the "[scaling]" triangle-count scenes) and checks that it exits 0 and prints one valid JSON object with the expected fields.
It measures nothing; it only keeps the bench code from rotting.

  smoke_test.py BENCH_BINARY
"""
import json
import subprocess
import sys

REQUIRED = ("scene", "frame_ms", "median_ms", "covered_pixels", "mpixels_per_s", "peak_rss_kb",
            "gl_renderer")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    listing = subprocess.run([binary, "--list"], capture_output=True, text=True, timeout=60)
    if listing.returncode != 0:
        sys.exit(f"bench_smoke: {binary} --list exited {listing.returncode}: {listing.stderr}")
    rows = [l.split("\t") for l in listing.stdout.splitlines() if l.strip()]
    scenes = [r[0] for r in rows]
    # The triangle-count series reaches 10^6 triangles per frame: one frame is enough to prove
    # it runs (and keeps the sanitizer build's smoke test inside its timeout).
    scaling = {r[0] for r in rows if len(r) > 1 and r[1].startswith("[scaling]")}
    if not scenes:
        sys.exit("bench_smoke: --list printed no scenes")
    failed = False
    for scene in scenes:
        frames = 1 if scene in scaling else 2
        cmd = [binary, "--scene", scene, "--size", "64", "--frames", str(frames), "--warmup", "0", "--json"]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        problem = None
        if proc.returncode != 0:
            problem = f"exit status {proc.returncode}: {proc.stderr.strip()}"
        else:
            try:
                lines = [l for l in proc.stdout.splitlines() if l.strip()]
                if len(lines) != 1:
                    raise ValueError(f"expected one line on stdout, got {len(lines)}")
                result = json.loads(lines[0])
                missing = [k for k in REQUIRED if k not in result]
                if missing:
                    raise ValueError(f"missing fields {missing}")
                if result["scene"] != scene or len(result["frame_ms"]) != frames:
                    raise ValueError("wrong scene name or frame count")
            except ValueError as e:  # json.JSONDecodeError is a ValueError
                problem = f"bad output ({e}): {proc.stdout[:300]!r}"
        print(f"bench_smoke: {scene}: {'FAILED: ' + problem if problem else 'ok'}")
        failed |= problem is not None
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
