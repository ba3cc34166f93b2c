#!/usr/bin/env python3
"""`twoscale batch` interrupted: SIGINT to the batch alone (as `kill -INT` would send it) while a
case's solver runs. The batch must pass SIGTERM on to its child, wait for it, say which case was
interrupted, exit 130, and leave that case unfinished (no inputs.hash, outcome.json
"interrupted") with no process of it left behind; a next batch then runs the case in that folder.
A batch killed with SIGKILL leaves no solver running either.

    interrupt_test.py TWOSCALE GOLDEN WORK
"""

import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time


def fail(message):
    print("FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def processes_writing_to(folder):
    """Pids whose command line names `folder` (the case's children)."""
    pids = []
    for entry in pathlib.Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            command = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if str(folder) in command and int(entry.name) != os.getpid():
            pids.append(int(entry.name))
    return pids


def main(twoscale, golden, work):
    work = pathlib.Path(work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    for name in ("lap_plates.k", "lap_plates.csv"):
        shutil.copy(pathlib.Path(golden) / "lap_plates" / name, work / name)
    # 2 ms: a few hundred times the fast tests' runs, so that it is surely still running.
    (work / "cases.toml").write_text(
        f'schema = 1\ndeck = "lap_plates.k"\nconnections = "lap_plates.csv"\ndatabase = "{golden}/database"\n'
        'end_time = 2.0\n[[case]]\nname = "long"\n')
    out = work / "out"
    batch = subprocess.Popen([twoscale, "batch", "cases.toml", "-o", str(out), "--jobs", "2"], cwd=work,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    run_log = out / "long" / "run.log"
    deadline = time.monotonic() + 60
    while not run_log.exists():
        if batch.poll() is not None or time.monotonic() > deadline:
            fail(f"the solver never started (batch exit {batch.poll()}):\n" + batch.communicate()[1])
        time.sleep(0.05)
    time.sleep(0.5)
    batch.send_signal(signal.SIGINT)
    try:
        _, messages = batch.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        batch.kill()
        fail("the batch did not end within 60 s of SIGINT")
    if batch.returncode != 130:
        fail(f"exit {batch.returncode}, expected 130:\n{messages}")
    if "interrupted: long left unfinished" not in messages:
        fail("the interrupted case is not named:\n" + messages)
    case = out / "long"
    if (case / "inputs.hash").exists():
        fail("an interrupted case has an inputs.hash: the next batch would skip it")
    outcome = json.loads((case / "outcome.json").read_text())
    if outcome.get("status") != "interrupted" or outcome.get("stage") != "run":
        fail(f"outcome.json: {outcome}")
    log = (case / "results" / "messages.log")
    if log.exists() and "normal termination" in log.read_text():
        fail("the solver was not stopped: its run ended normally")
    left = processes_writing_to(case)
    if left:
        fail(f"processes of the case left running: {left}")

    # The folder an interrupt left takes the next batch's run of the case (a shorter one, to end soon).
    cases = (work / "cases.toml").read_text().replace("end_time = 2.0", "end_time = 0.005")
    (work / "cases.toml").write_text(cases)
    again = subprocess.run([twoscale, "batch", "cases.toml", "-o", str(out), "--jobs", "2"], cwd=work,
                           capture_output=True, text=True, timeout=120)
    if again.returncode != 0 or "long: finished" not in again.stderr:
        fail(f"the rerun: exit {again.returncode}\n{again.stderr}")

    # A batch killed outright (SIGKILL: it cannot pass anything on) takes its running solver with
    # it: the kernel sends the run SIGTERM when its parent dies, and the run stops cleanly.
    (work / "cases.toml").write_text(cases.replace("end_time = 0.005", "end_time = 2.0"))
    killed_out = work / "killed"
    batch = subprocess.Popen([twoscale, "batch", "cases.toml", "-o", str(killed_out), "--jobs", "2"], cwd=work,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    run_log = killed_out / "long" / "run.log"
    deadline = time.monotonic() + 60
    while not run_log.exists():
        if batch.poll() is not None or time.monotonic() > deadline:
            fail(f"the solver never started under the batch to be killed (batch exit {batch.poll()})")
        time.sleep(0.05)
    time.sleep(0.5)
    batch.kill()
    batch.wait()
    deadline = time.monotonic() + 30
    while processes_writing_to(killed_out / "long") and time.monotonic() < deadline:
        time.sleep(0.1)
    left = processes_writing_to(killed_out / "long")
    if left:
        for pid in left:
            os.kill(pid, signal.SIGKILL)
        fail(f"the solver outlived its batch killed with SIGKILL by 30 s: {left}")
    log = killed_out / "long" / "results" / "messages.log"
    if log.exists() and "interrupted: SIGTERM" not in log.read_text() and "normal termination" in log.read_text():
        fail("the orphaned solver ran on to its end instead of stopping")
    print("interrupt test passed")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        fail("usage: interrupt_test.py TWOSCALE GOLDEN WORK")
    main(*sys.argv[1:])
