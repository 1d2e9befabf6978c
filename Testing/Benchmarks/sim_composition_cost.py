#!/usr/bin/env python3
"""Message volume of the composition of partial proxy images (Documentation/scale-out.md).

Models, for N ranks, an image of P pixels and B bytes per sent pixel, the messages and bytes
per rank of: the present gather to rank 0, binary swap and radix-k (IceT's default k = 8 where
it divides N). Each piece covers a fraction f(N) = min(1, c N^(-2/3)) of the image (a block
decomposition seen by one camera: the footprint of a cube of volume 1/N; c = 1.5 for the
silhouette), and sends only those pixels (the generator drops identity partials).
Critical path time = messages * latency + bytes / bandwidth on the busiest rank.
Prints a markdown table and the N above which the gather is slower than binary swap by more
than 2x. Plain Python, no ParaView needed.
Usage: sim_composition_cost.py [--pixels 262144] [--intervals 16] [--isovalues 2]
       [--latency 2e-6] [--bandwidth 10e9] [--nmax 4096]
"""
import argparse
import math


def per_pixel_bytes(intervals, isovalues, distortion=False):
    comps = isovalues * (2 if distortion else 1) + intervals + 1 + 4
    return 4 * comps + 4 + 8  # values, pixel id, entry parameter


def footprint(n, c=1.5):
    return min(1.0, c * n ** (-2.0 / 3.0))


def gather(n, p, b):
    f = footprint(n)
    sent = f * p * b
    return {"root_msgs": n - 1, "root_bytes": (n - 1) * sent, "rank_msgs": 1, "rank_bytes": sent}


def binary_swap(n, p, b):
    rounds = int(math.ceil(math.log2(n))) if n > 1 else 0
    # Round k exchanges half of what a rank holds (dense after the first exchange).
    f = footprint(n)
    bytes_ = sum(min(f, 0.5 ** k) * p * b / 2 for k in range(rounds)) if rounds else 0.0
    final = p * b / n  # the composed tile to rank 0
    return {"root_msgs": rounds + (n - 1), "root_bytes": bytes_ + (n - 1) * final,
            "rank_msgs": rounds + 1, "rank_bytes": bytes_ + final}


def radix_k(n, p, b, k=8):
    groups = []
    m = n
    while m > 1:
        g = k if m % k == 0 else (2 if m % 2 == 0 else m)
        groups.append(g)
        m //= g
    f = footprint(n)
    held = f * p * b
    msgs, bytes_ = 0, 0.0
    for g in groups:
        msgs += g - 1
        bytes_ += held * (g - 1) / g
        held /= g
    final = p * b / n
    return {"root_msgs": msgs + (n - 1), "root_bytes": bytes_ + (n - 1) * final,
            "rank_msgs": msgs + 1, "rank_bytes": bytes_ + final}


def path_time(cost, latency, bandwidth):
    return max(cost["root_msgs"] * latency + cost["root_bytes"] / bandwidth,
               cost["rank_msgs"] * latency + cost["rank_bytes"] / bandwidth)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pixels", type=int, default=512 * 512)
    ap.add_argument("--intervals", type=int, default=16)
    ap.add_argument("--isovalues", type=int, default=2)
    ap.add_argument("--latency", type=float, default=2e-6)
    ap.add_argument("--bandwidth", type=float, default=10e9)
    ap.add_argument("--nmax", type=int, default=4096)
    a = ap.parse_args()
    b = per_pixel_bytes(a.intervals, a.isovalues)
    p = a.pixels
    print("P = %d pixels, B = %d bytes per sent pixel, latency %.1e s, bandwidth %.1e B/s"
          % (p, b, a.latency, a.bandwidth))
    print("| N | gather: root msgs | root MB | per-rank MB | time ms | binary swap: msgs/rank | "
          "MB/rank | time ms | radix-k: msgs/rank | MB/rank | time ms |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    threshold = None
    n = 2
    while n <= a.nmax:
        g, s, r = gather(n, p, b), binary_swap(n, p, b), radix_k(n, p, b)
        tg, ts, tr = (path_time(c, a.latency, a.bandwidth) for c in (g, s, r))
        print("| %d | %d | %.1f | %.2f | %.2f | %d | %.2f | %.2f | %d | %.2f | %.2f |" % (
            n, g["root_msgs"], g["root_bytes"] / 1e6, g["rank_bytes"] / 1e6, tg * 1e3,
            s["rank_msgs"], s["rank_bytes"] / 1e6, ts * 1e3, r["rank_msgs"], r["rank_bytes"] / 1e6,
            tr * 1e3))
        if threshold is None and tg > 2 * min(ts, tr):
            threshold = n
        n *= 2
    print("gather slower than 2x the best tree composition from N = %s" % threshold)


if __name__ == "__main__":
    main()
