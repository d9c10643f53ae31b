#!/usr/bin/env python3
# The resident memory of a poisson_mesh_merge run over time, by step: runs the command given
# (without --quiet, so that the program prints its progress on stderr), samples its VmRSS every
# 20 ms, and prints one line per step as the progress names it (the time it begins, the memory
# then and the largest so far), the peak and when it happened, and the memory every half second.
# Linux only (/proc). Usage:
#   benchmark/Poisson_mesh_merging/memory_timeline.py build/examples/Poisson_mesh_merging/poisson_mesh_merge \
#       merge --source S.off --target T.off --source-roi R.sel --feature F.sel --target-roi TR.sel -o out.off
import re
import subprocess
import sys
import threading
import time


def main(argv):
    if len(argv) < 2:
        sys.exit("usage: memory_timeline.py PROGRAM ARGUMENTS...")
    start = time.time()
    proc = subprocess.Popen(argv[1:], stderr=subprocess.PIPE)
    samples = []  # (seconds, MB)

    def sample():
        while proc.poll() is None:
            try:
                with open(f"/proc/{proc.pid}/status") as status:
                    for line in status:
                        if line.startswith("VmRSS"):
                            samples.append((time.time() - start, int(line.split()[1]) / 1024))
            except OSError:
                pass
            time.sleep(0.02)

    sampler = threading.Thread(target=sample)
    sampler.start()
    events, pending = [], b""
    while True:  # progress lines end with \r (updates) or \n
        chunk = proc.stderr.read1(4096)
        if not chunk:
            break
        parts = re.split(rb"[\r\n]", pending + chunk)
        pending = parts[-1]
        events += [(time.time() - start, p.decode(errors="replace")) for p in parts[:-1] if p.strip()]
    proc.wait()
    sampler.join()
    if not samples:
        sys.exit(f"no memory sample (exit status {proc.returncode})")

    def memory_until(t):
        before = [mb for s, mb in samples if s <= t]
        return (before[-1], max(before)) if before else (0., 0.)

    last = None
    for t, text in events:
        step = re.sub(r"[\d\[\]./%s ]+", "", text.split("(")[0])[:20]  # the step's name, no counts
        if step != last:
            now, most = memory_until(t)
            print(f"{t:8.2f} s  {now:7.0f} MB  (max so far {most:7.0f})  {text[:90]}")
            last = step
    peak_t, peak = max(samples, key=lambda s: s[1])
    print(f"peak {peak:.0f} MB at {peak_t:.2f} s; exit status {proc.returncode}")
    trace, next_t = [], 0.
    for t, mb in samples:
        if t >= next_t:
            trace.append(f"{t:.1f}:{mb:.0f}")
            next_t += 0.5
    print(" ".join(trace))
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv))
