"""A fault campaign: interrupt workflows at random, run a second one beside the first, fill the disk
under results/, and check after every recovery that no finished result changed and nothing
half-written looks like one.

    .venv/bin/python bench/faults.py [--faults 24] [--seed 1] [--work /tmp/bed-impact-faults]

It runs (as root, for the small tmpfs of the last phase; about 17 minutes on 2 cores):

1. **reference**: the targets below, uninterrupted, in a fresh working directory; the digest of every
   result (tools/digest.py) is what every recovery must give.
2. **interruptions**: the same targets in another fresh directory; each round starts the plain
   command, waits a random time (an engine job running, for the faults aimed at one), and sends one
   fault, chosen at random: SIGINT, SIGTERM or SIGKILL to one running engine process; SIGINT, SIGTERM
   or SIGKILL to the Snakemake process alone; SIGINT to the workflow's whole process group (what Ctrl-C
   sends). After the workflow has stopped, the tree is checked: every result file the reference has
   is byte-identical to it (as tools/digest.py sees it) unless Snakemake marks it incomplete (the next
   command makes it again), and no other file looks like a result (scratch directories of live runs,
   the hidden ``.partial`` files of summaries being written, are allowed). Then the next round.
3. **beside**: after the last fault, the plain command completes the targets while a second
   workflow builds other targets in the same directory; both must succeed, and the whole tree equals
   the reference.
4. **full disk**: results/ a tmpfs of two fifths of the reference's size; the plain command must fail
   with an error naming a path under results/ and the free space, leave nothing half-written, and
   after the tmpfs is enlarged complete to the reference with the same plain command.

The report (a table of every fault and its outcome, and the totals) is printed as Markdown and
written as JSON beside the working directory; bench/README.md quotes it.
"""

from __future__ import annotations

import argparse
import base64
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil

from tools.digest import digest_tree

ROOT = Path(__file__).resolve().parent.parent

#: the quick fouling map (config/fouling_quick.yaml) and a part of the thesis's study
QUICK = ROOT / "config" / "fouling_quick.yaml"
TARGETS = [
    "results/fouling/main/outcomes.csv",
    "results/figures/fig4_1_contact_time.png",
    "results/figures/fig4_4_force_overlap.png",
    "results/figures/fig4_5_energies.png",
    "results/figures/restitution_vs_speed.png",
    "results/tables/oblique.csv",
    "results/figures/fig4_10_velocity_ratio_7_5_layers.png",
]
#: what the second workflow builds beside the first (outputs the first does not touch)
BESIDE = [
    "results/collisions/hertz/sphere-sphere/steel-nylon/v1.234/summary.json",
    "results/collisions/gaebler/sphere-wall/steel-perspex/v2.345/summary.json",
    "results/oblique/gaebler/sphere-sphere/nylon-nylon/v1.5/theta33/summary.json",
]
FAULTS = [
    ("engine", signal.SIGINT),
    ("engine", signal.SIGTERM),
    ("engine", signal.SIGKILL),
    ("snakemake", signal.SIGINT),
    ("snakemake", signal.SIGTERM),
    ("snakemake", signal.SIGKILL),
    ("group", signal.SIGINT),
]


def snakemake(work: Path, targets: list[str], log: Path) -> subprocess.Popen:
    """The plain command, in a session of its own (its process group is what Ctrl-C would reach)."""
    cmd = [str(ROOT / ".venv" / "bin" / "snakemake"), *targets, "-c2", "--snakefile", str(ROOT / "Snakefile")]
    cmd += ["--directory", str(work), "--configfile", str(QUICK)]
    return subprocess.Popen(
        cmd, stdout=open(log, "w"), stderr=subprocess.STDOUT, start_new_session=True, preexec_fn=default_sigint
    )


def default_sigint() -> None:
    """SIGINT as a terminal's Ctrl-C finds it: a campaign started in the background by a shell
    inherits SIGINT ignored, and Python then never raises KeyboardInterrupt."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def engines(proc: subprocess.Popen) -> list[psutil.Process]:
    """The engine processes the workflow runs now."""
    try:
        children = psutil.Process(proc.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    out = []
    for c in children:
        try:
            if c.exe().endswith("/liggghts") or c.name() == "liggghts":
                out.append(c)
        except psutil.Error:
            pass
    return out


def session(sid: int) -> list[psutil.Process]:
    """The processes still in the workflow's session (its orphaned jobs after a SIGKILL)."""
    out = []
    for p in psutil.process_iter(["cmdline"]):
        try:
            if os.getsid(p.pid) == sid:
                out.append(p)
        except (OSError, psutil.Error):
            pass
    return out


def incomplete(work: Path) -> set[str]:
    """The outputs Snakemake marks incomplete (relative to the working directory)."""
    root = work / ".snakemake" / "incomplete"
    marked = set()
    for path in root.rglob("*") if root.is_dir() else []:
        if path.is_file() and path.name != "migration_underway":
            parts = [p.lstrip("@") for p in path.relative_to(root).parts]
            try:
                marked.add(base64.urlsafe_b64decode("".join(parts)).decode())
            except ValueError:
                pass
    return marked


def check(work: Path, reference: dict[str, str]) -> dict:
    """Every result file the reference has is identical unless marked incomplete; nothing else looks
    like a result."""
    got = digest_tree(work / "results")
    marked = {m.removeprefix("results/") for m in incomplete(work)}
    # a run's record marks its whole run directory
    marked |= {str(Path(m).parent) + "/" for m in marked if m.endswith("run/run.json")}
    changed = [k for k in got if k in reference and got[k] != reference[k]]
    bad = [k for k in changed if k not in marked and not any(k.startswith(m) for m in marked if m.endswith("/"))]
    strays = [k for k in got if k not in reference and not Path(k).name.startswith(".") and not k.endswith(".partial")]
    finished = sum(1 for k in got if k in reference and got[k] == reference[k])
    return {"finished": finished, "incomplete_marked": len(changed) - len(bad), "changed": bad, "strays": strays}


def _complete(work: Path, reference: dict) -> bool:
    got = digest_tree(work / "results") if (work / "results").is_dir() else {}
    return all(got.get(t.removeprefix("results/")) == reference[t.removeprefix("results/")] for t in TARGETS)


def wait(proc: subprocess.Popen, timeout: float = 900) -> int:
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        return proc.wait()


def reference_run(base: Path) -> dict[str, str]:
    work = base / "reference"
    t0 = time.monotonic()
    proc = snakemake(work, TARGETS + BESIDE, base / "reference.log")
    if wait(proc, 3600) != 0:
        raise SystemExit(f"the reference run failed: {base / 'reference.log'}")
    print(f"reference: {time.monotonic() - t0:.0f} s", flush=True)
    return digest_tree(work / "results")


# long: the campaign's interruption loop: a fault, the recovery, the comparison, each logged as one record
def interruptions(base: Path, reference: dict, n: int, rng: random.Random) -> tuple[list[dict], Path]:
    work = base / "interrupted"
    work.mkdir()
    rounds = []
    while sum("at_s" in r for r in rounds) < n:
        if _complete(work, reference):  # nothing left to interrupt: start the targets over
            shutil.rmtree(work / "results")
            rounds.append({"fault": "none: the targets were complete, results/ removed to start over"})
        log = base / f"round{len(rounds) + 1:02d}.log"
        proc = snakemake(work, TARGETS, log)
        target, sig = rng.choice(FAULTS)
        delay = rng.uniform(2.0, 25.0)
        t0 = time.monotonic()
        victim = None
        while time.monotonic() - t0 < delay and proc.poll() is None:
            time.sleep(0.2)
        if target == "engine":  # wait (a little longer) for an engine job to hit
            while proc.poll() is None and not engines(proc) and time.monotonic() - t0 < delay + 30:
                time.sleep(0.1)
        if proc.poll() is not None:
            continue  # it finished before the fault: the next round starts over
        if target == "engine":
            found = engines(proc)
            if not found:
                os.killpg(proc.pid, signal.SIGINT)
                wait(proc)
                continue  # no engine ran: not a fault of this kind; try again
            victim = rng.choice(found)
            victim.send_signal(sig)
        elif target == "snakemake":
            os.kill(proc.pid, sig)
        else:
            os.killpg(proc.pid, sig)
        at = time.monotonic() - t0
        code = wait(proc)
        orphans = [" ".join(o.info["cmdline"] or [])[-80:] for o in session(proc.pid)]  # (after a SIGKILL)
        early = check(work, reference)
        t_left = time.monotonic()
        while session(proc.pid) and time.monotonic() - t_left < 900:
            time.sleep(0.5)
        state = check(work, reference)
        text = log.read_text(errors="replace")
        rounds.append(
            {
                "fault": f"{signal.Signals(sig).name} to {target if target != 'group' else 'the process group'}",
                "at_s": round(at, 1),
                "exit": code,
                "finished_results": state["finished"],
                "incomplete_marked": state["incomplete_marked"],
                "changed": state["changed"],
                "strays": state["strays"],
                "orphans": orphans[:10],
                "orphans_ran_s": round(time.monotonic() - t_left, 1),
                "changed_while_orphans_ran": early["changed"],
                "stale_lock_cleared": "removed the lock of a killed workflow" in text,
                "interrupted_run_refused": "was stopped by SIGINT or SIGTERM before its end" in text,
            }
        )
        r = rounds[-1]
        print(
            f"fault {len(rounds):2d}: {r['fault']:<32} at {at:5.1f} s, exit {code:3d}, {r['finished_results']} results "
            f"identical, {len(r['changed'])} changed, {len(r['strays'])} strays; "
            f"{len(r['orphans'])} orphans ran {r['orphans_ran_s']} s, {len(r['changed_while_orphans_ran'])} changed "
            f"while they ran {r['changed_while_orphans_ran'][:3]}",
            flush=True,
        )
    return rounds, work


def beside(base: Path, work: Path, reference: dict) -> dict:
    """The plain command to completion, with a second workflow in the same directory beside it."""
    first = snakemake(work, TARGETS, base / "final.log")
    time.sleep(8.0)
    second = snakemake(work, BESIDE, base / "beside.log")
    overlapped = first.poll() is None
    codes = (wait(first), wait(second))
    got = digest_tree(work / "results")
    return {
        "exit_codes": codes,
        "identical_to_reference": got == reference,
        "differ": sorted(k for k in set(got) | set(reference) if got.get(k) != reference.get(k))[:20],
        "first_running_when_second_started": overlapped,
    }


def full_disk(base: Path, reference: dict) -> dict:
    work = base / "full_disk"
    results = work / "results"
    results.mkdir(parents=True)
    size_mb = max(4, int(0.4 * du_mb(base / "reference" / "results")))
    subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_mb}m", "tmpfs", str(results)], check=True)
    try:
        proc = snakemake(work, TARGETS + BESIDE, base / "full_disk.log")
        code = wait(proc)
        text = (base / "full_disk.log").read_text(errors="replace")
        named = [line.strip() for line in text.splitlines() if "no space left for" in line][:3]
        state = check(work, reference)
        subprocess.run(["mount", "-o", f"remount,size={4 * size_mb + 64}m", str(results)], check=True)
        again = snakemake(work, TARGETS + BESIDE, base / "full_disk_again.log")
        code_again = wait(again)
        got = digest_tree(results)
        return {
            "tmpfs_mb": size_mb,
            "exit": code,
            "error_names_the_path": bool(named) and all(str(results) in line for line in named),
            "errors": named,
            "workflow_note": "The disk that holds" in text,
            "changed": state["changed"],
            "strays": state["strays"],
            "rerun_exit": code_again,
            "identical_after_rerun": got == reference,
        }
    finally:
        subprocess.run(["umount", "-l", str(results)], check=False)


def du_mb(path: Path) -> float:
    return sum(p.stat().st_size for p in Path(path).rglob("*") if p.is_file()) / 1e6


def report(result: dict) -> str:
    rounds = result["rounds"]
    lines = [
        "| # | fault | at [s] | exit | results identical after | marked incomplete | changed | strays |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for i, r in enumerate(rounds, 1):
        if "at_s" not in r:
            lines.append(f"| {i} | {r['fault']} | | | | | | |")
            continue
        lines.append(
            f"| {i} | {r['fault']} | {r['at_s']} | {r['exit']} | {r['finished_results']} | "
            f"{r['incomplete_marked']} | {len(r['changed'])} | {len(r['strays'])} |"
        )
    faults = [r for r in rounds if "at_s" in r]
    survived = [r for r in faults if not r["changed"] and not r["strays"]]
    b, d = result["beside"], result["full_disk"]
    cleared = sum(r["stale_lock_cleared"] for r in faults)
    refused = sum(r["interrupted_run_refused"] for r in faults)
    lines += [
        "",
        f"- faults sent: {len(faults)}; survived (no finished result changed, nothing half-written): {len(survived)}",
        f"- a killed workflow's locks cleared by the next command: {cleared} times; "
        f"an engine's interrupted run refused (no result kept): {refused} times",
        f"- second workflow beside the first (the first still running when it started: "
        f"{b['first_running_when_second_started']}): exit codes {b['exit_codes']}, whole tree identical to the "
        f"reference: {b['identical_to_reference']}",
        f"- full disk ({d['tmpfs_mb']} MB tmpfs as results/): exit {d['exit']}, the error names the path under "
        f"results/: {d['error_names_the_path']}, the workflow's note: {d['workflow_note']}, "
        f"changed {len(d['changed'])}, strays {len(d['strays'])}; after enlarging it the same command: "
        f"exit {d['rerun_exit']}, identical to the reference: {d['identical_after_rerun']}",
        f"- total time {result['seconds'] / 60:.1f} min; reference run {result['reference_s']:.0f} s",
    ]
    if d["errors"]:
        lines += ["", "The full disk's first error:", "", "    " + d["errors"][0][:400]]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--faults", type=int, default=24)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", type=Path, default=Path("/tmp/bed-impact-faults"))
    args = ap.parse_args()
    if os.geteuid() != 0:
        raise SystemExit("the full-disk phase mounts a tmpfs: run as root")
    base = args.work
    if base.exists():
        for mnt in base.rglob("results"):
            subprocess.run(["umount", "-l", str(mnt)], check=False, capture_output=True)
        shutil.rmtree(base)
    base.mkdir(parents=True)
    rng = random.Random(args.seed)
    t0 = time.monotonic()
    reference = reference_run(base)
    reference_s = time.monotonic() - t0
    rounds, work = interruptions(base, reference, args.faults, rng)
    result = {"rounds": rounds, "reference_s": reference_s}
    result["beside"] = beside(base, work, reference)
    result["full_disk"] = full_disk(base, reference)
    result["seconds"] = time.monotonic() - t0
    (base.parent / f"{base.name}.json").write_text(json.dumps(result, indent=1, default=str) + "\n")
    print(report(result))
    ok = (
        all(not r.get("changed") and not r.get("strays") for r in rounds)
        and result["beside"]["identical_to_reference"]
        and result["full_disk"]["error_names_the_path"]
        and result["full_disk"]["identical_after_rerun"]
        and not result["full_disk"]["changed"]
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
