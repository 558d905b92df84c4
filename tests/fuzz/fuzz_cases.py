#!/usr/bin/env python3
"""Input that cannot crash (issue 16, item 4): mutate every shipped case file and run
`floesph run` on each mutant under a time and memory limit.

    python3 tests/fuzz/fuzz_cases.py --binary build/release/apps/floesph [--cases cases]
        [--budget 240] [--per-run 8] [--seed 1] [--keep DIR]

Mutations (one or two per input, chosen at random): a line deleted, duplicated or swapped with
another; random bytes inserted; a number replaced by a huge, tiny, zero, negative, NaN or
infinite one; a value added to or removed from a line; a rectangle made degenerate or inside
out; the spacing set to zero or negative; t_end set to 1e30.

Every outcome must be one of
  * exit 0, 1 or 2, with a message on stderr for 1 and 2 that is not a leaked library
    diagnostic (HDF5-DIAG, "terminate called", a Boost exception name, "Assertion"), or
  * still running at the time limit (a long but valid run): it is then sent SIGINT and must
    stop cleanly (exit 130) within 20 s: issue 16 item 2's interruption.
A signal (a crash), a hang after SIGINT, or more than 4 GiB of address space (RLIMIT_AS: an
allocation beyond it fails inside the program, which must report it, not die) is a failure.
The run stops after --budget seconds of wall time. Prints the counts per outcome and every
failure with its input (kept under --keep when given). Exit status 1 when anything failed.
"""

import argparse
import glob
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

LEAKS = ("HDF5-DIAG", "terminate called", "boost::", "Assertion", "std::bad_alloc", "what():")
NUMBER = re.compile(r"(?<![A-Za-z_])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
ODD_NUMBERS = ("1e308", "-1e308", "1e-308", "0", "-0", "-1", "nan", "inf", "-inf", "1e30",
               "4294967297", "-2.5", "0x10", "1e", "")


def mutate(lines, rng):
    """One mutation of the case's lines (a list of str), returned as a new list, and its name."""
    lines = list(lines)
    body = [i for i, l in enumerate(lines) if l.strip() and not l.lstrip().startswith("#")]
    kind = rng.choice(["delete", "duplicate", "swap", "bytes", "number", "add_value",
                       "drop_value", "rectangle", "spacing", "t_end"])
    if not body:
        return lines + ["garbage"], "append garbage"
    i = rng.choice(body)
    if kind == "delete":
        del lines[i]
    elif kind == "duplicate":
        lines.insert(i, lines[i])
    elif kind == "swap":
        j = rng.choice(body)
        lines[i], lines[j] = lines[j], lines[i]
    elif kind == "bytes":
        junk = "".join(chr(rng.choice([0x00, 0x07, 0x1b, 0x7f, 0xe9, 0x263a, rng.randrange(32, 127)]))
                       for _ in range(rng.randrange(1, 6)))
        at = rng.randrange(len(lines[i]) + 1)
        lines[i] = lines[i][:at] + junk + lines[i][at:]
    elif kind == "number":
        nums = list(NUMBER.finditer(lines[i]))
        if nums:
            m = rng.choice(nums)
            lines[i] = lines[i][:m.start()] + rng.choice(ODD_NUMBERS) + lines[i][m.end():]
    elif kind == "add_value" and "=" in lines[i]:
        lines[i] = lines[i] + " " + rng.choice(["1", "0.5", "x", "-3", "1e9"])
    elif kind == "drop_value" and "=" in lines[i]:
        key, _, value = lines[i].partition("=")
        parts = value.split()
        if parts:
            parts.pop(rng.randrange(len(parts)))
        lines[i] = key + "= " + " ".join(parts)
    elif kind == "rectangle":
        rects = [k for k in body if re.match(r"\s*(plate|clamp|fluid_block|wall_block|tank)\s*=",
                                             lines[k])]
        if rects:
            k = rng.choice(rects)
            key, _, value = lines[k].partition("=")
            v = value.split()
            if len(v) >= 4:
                if rng.random() < 0.5:
                    v[2] = v[0]  # zero width
                else:
                    v[0], v[2] = v[2], v[0]  # inside out
                lines[k] = key + "= " + " ".join(v)
    elif kind == "spacing":
        for k in body:
            if re.match(r"\s*dx\s*=", lines[k]):
                lines[k] = "dx = " + rng.choice(["0", "-0.01", "1e-9", "nan", "100"])
                break
    elif kind == "t_end":
        for k in body:
            if re.match(r"\s*t_end\s*=", lines[k]):
                lines[k] = "t_end = 1e30"
                break
    return lines, kind


def limit_child():
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run_one(binary, case_file, out_dir, per_run):
    """Outcome name and the text the program printed."""
    cmd = [binary, "run", case_file, f"--output.dir={out_dir}", "--no-plots", "--no-progress",
           "--threads", "1"]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         preexec_fn=limit_child, cwd=os.path.dirname(case_file))
    try:
        out, err = p.communicate(timeout=per_run)
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGINT)
        try:
            out, err = p.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()
            out, err = p.communicate()
            return "hang after SIGINT", err.decode(errors="replace")
        text = err.decode(errors="replace")
        return ("long run, stopped cleanly" if p.returncode == 130
                else f"long run, SIGINT gave {p.returncode}"), text
    text = err.decode(errors="replace")
    code = p.returncode
    if code < 0:
        return f"signal {signal.Signals(-code).name}", text
    if code not in (0, 1, 2):
        return f"exit {code}", text
    if code in (1, 2):
        if not text.strip():
            return f"exit {code} without a message", text
        if any(leak in text for leak in LEAKS):
            return f"exit {code} with a leaked diagnostic", text
    return f"exit {code}", text


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--binary", required=True)
    ap.add_argument("--cases", default=os.path.join(os.path.dirname(__file__), "..", "..", "cases"))
    ap.add_argument("--budget", type=float, default=240.0, help="wall seconds in all (default 240)")
    ap.add_argument("--per-run", type=float, default=8.0, help="seconds before SIGINT (default 8)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", default=None, help="folder to copy failing inputs into")
    args = ap.parse_args(argv)
    binary = os.path.abspath(args.binary)
    files = sorted(glob.glob(os.path.join(os.path.abspath(args.cases), "*", "*.ini")))
    if not files or not os.access(binary, os.X_OK):
        print(f"error: no case files under {args.cases} or no executable {binary}", file=sys.stderr)
        return 2
    rng = random.Random(args.seed)
    counts, failures = {}, []
    t0 = time.monotonic()
    n = 0
    with tempfile.TemporaryDirectory(prefix="floesph_fuzz_") as tmp:
        while time.monotonic() - t0 < args.budget:
            src = files[n % len(files)]
            with open(src, encoding="utf-8") as f:
                lines = f.read().splitlines()
            kinds = []
            for _ in range(rng.choice([1, 1, 2])):
                lines, kind = mutate(lines, rng)
                kinds.append(kind)
            # the mutant sits beside the original, so that relative reference paths still resolve
            mutant = os.path.join(os.path.dirname(src), f".fuzz_{os.getpid()}_{n}.ini")
            with open(mutant, "w", encoding="utf-8", errors="surrogateescape") as f:
                f.write("\n".join(lines) + "\n")
            try:
                outcome, text = run_one(binary, mutant, os.path.join(tmp, f"out{n}"), args.per_run)
            finally:
                saved = open(mutant, encoding="utf-8", errors="replace").read()
                os.remove(mutant)
                shutil.rmtree(os.path.join(tmp, f"out{n}"), ignore_errors=True)
            bad = outcome.startswith(("signal", "hang", "long run, SIGINT")) or "without" in outcome \
                or "leaked" in outcome or outcome not in ("exit 0", "exit 1", "exit 2",
                                                          "long run, stopped cleanly")
            key = outcome if not bad else "FAIL: " + outcome
            counts[key] = counts.get(key, 0) + 1
            if bad:
                failures.append((src, "+".join(kinds), outcome, text.strip().splitlines()[-3:]))
                if args.keep:
                    os.makedirs(args.keep, exist_ok=True)
                    with open(os.path.join(args.keep, f"fail_{n}.ini"), "w", encoding="utf-8") as f:
                        f.write(saved)
            n += 1
    print(f"{n} mutated inputs from {len(files)} case files in {time.monotonic() - t0:.0f} s "
          f"(seed {args.seed}):")
    for key in sorted(counts):
        print(f"  {counts[key]:5d}  {key}")
    for src, kinds, outcome, tail in failures:
        print(f"FAIL {os.path.relpath(src)} [{kinds}]: {outcome}: {' | '.join(tail)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
