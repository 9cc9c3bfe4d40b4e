#!/usr/bin/python3
"""Runs the documents' runnable shell blocks, as a reader would, and fails on the first error.

    run_doc_commands.py --source DIR --bin DIR [--list] [--only FILE[:LINE]]

A block is runnable when its fence's info string is `sh runnable` (README.md and docs/*.md);
`sh runnable timeout=N` gives it N seconds instead of the default 60; `retry=1` (after the
timeout) runs a block that failed once more, printing the first failure: only for a block that
runs the real drivers in real time against rig-sim, which a stall of a shared machine's
hypervisor (tens of ms, seen on CI's VM) can fault as the bench PC would. Each block runs whole in
`bash -e -o pipefail`, in a fresh temporary folder holding links to the source tree's config/,
urdf/ and tools/ (so `config/sim.yaml` resolves as from the repository's root and no output lands
in the source tree), with --bin first on PATH, as the programs are after an install. Background
processes a block starts (`rig-sim ... &`) are ended with its process group when it ends. A
teleopd run must be bounded: every line that starts one names --duration, or runs an
experiment (its config sets loop.duration_s), or only checks (--check-config, --help, --version).
"""

import argparse
import glob
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

FENCE = re.compile(r"^```sh runnable(?:\s+timeout=(\d+))?(?:\s+retry=(\d))?\s*$")
DEFAULT_TIMEOUT_S = 60


def blocks(path):
    """(line of the fence, timeout, retries, text) of each runnable block in the file."""
    found, current, start, timeout, retries = [], None, 0, DEFAULT_TIMEOUT_S, 0
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if current is None:
                m = FENCE.match(line.rstrip("\n"))
                if m:
                    current, start = [], number
                    timeout = int(m.group(1)) if m.group(1) else DEFAULT_TIMEOUT_S
                    retries = int(m.group(2)) if m.group(2) else 0
            elif line.startswith("```"):
                found.append((start, timeout, retries, "".join(current)))
                current = None
            else:
                current.append(line)
    if current is not None:
        raise SystemExit(f"{path}:{start}: runnable block never closed")
    return found


def unbounded_teleopd(text):
    """The lines of a block that start teleopd with nothing that ends the run."""
    bad = []
    for line in text.replace("\\\n", " ").splitlines():
        code = line.split("#", 1)[0]
        if not re.search(r"(^|[\s;&|(])teleopd\s", code):
            continue
        if re.search(r"--duration|--check-config|--help|--version|config/experiments/", code):
            continue
        bad.append(line.strip())
    return bad


def run_block(source, bin_dir, path, line, timeout, text):
    where = f"{os.path.relpath(path, source)}:{line}"
    bad = unbounded_teleopd(text)
    if bad:
        return f"{where}: teleopd without --duration: {bad[0]}"
    with tempfile.TemporaryDirectory(prefix="teleop-doc-") as work:
        for name in ("config", "urdf", "tools"):
            os.symlink(os.path.join(source, name), os.path.join(work, name))
        env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
        started = time.monotonic()
        # Output to a file, not a pipe: a background process left running holds a pipe open.
        with tempfile.TemporaryFile(mode="w+", errors="replace") as log:
            proc = subprocess.Popen(["bash", "-e", "-o", "pipefail", "-c", text], cwd=work,
                                    env=env, stdout=log, stderr=subprocess.STDOUT,
                                    start_new_session=True)
            try:
                status = proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                status = None
            # The block's background processes are in its session's process group.
            for sig in (signal.SIGTERM, signal.SIGKILL):
                try:
                    os.killpg(proc.pid, sig)
                except ProcessLookupError:
                    break
                time.sleep(0.5)
            proc.wait()
            log.seek(0)
            out = log.read()
        elapsed = time.monotonic() - started
    tail = "\n".join(out.rstrip().splitlines()[-25:])
    if status is None:
        return f"{where}: did not end within {timeout} s\n{tail}"
    if status != 0:
        return f"{where}: exit {status}\n{tail}"
    print(f"ok   {where} ({elapsed:.1f} s)", flush=True)
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", required=True, help="the repository's root")
    parser.add_argument("--bin", required=True, help="the folder of the built programs")
    parser.add_argument("--list", action="store_true", help="list the blocks, run nothing")
    parser.add_argument("--only", help="FILE or FILE:LINE (relative to --source)")
    args = parser.parse_args()
    source, bin_dir = os.path.abspath(args.source), os.path.abspath(args.bin)
    files = [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs", "*.md")))
    failures, count = [], 0
    for path in files:
        for line, timeout, retries, text in blocks(path):
            where = f"{os.path.relpath(path, source)}:{line}"
            if args.only and not (where == args.only or where.startswith(args.only + ":")):
                continue
            count += 1
            if args.list:
                print(where)
                continue
            failure = run_block(source, bin_dir, path, line, timeout, text)
            for attempt in range(retries):
                if not failure:
                    break
                print(f"RETRY ({attempt + 1} of {retries}) after: " + failure, flush=True)
                failure = run_block(source, bin_dir, path, line, timeout, text)
            if failure:
                print("FAIL " + failure, flush=True)
                failures.append(failure.splitlines()[0])
    if not args.list:
        print(f"{count - len(failures)} of {count} runnable blocks passed")
    if count == 0:
        print("no runnable block found", file=sys.stderr)
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
