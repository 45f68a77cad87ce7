"""Studies as Slurm jobs (`run-case <study> --slurm`; docs/clusters.md).

A study submitted to Slurm is generated here as it would be for a local
run (its run directories, case.json and all), then its unfinished runs
become a job array, one task per run (one array per process count), each
task running `run-case run --resume DIR` on its run's process count.  Slurm signals the job's shell `stop_before` seconds before
its time limit (`#SBATCH --signal=B:TERM@S`); the script passes the signal
to run-case, which has the solver write its time and stop, and
the task requeues itself (`scontrol requeue`: the same job id, pending
again) until its run is finished.  One more job, dependent on all of them
(`afterany`), runs the study's own command with `--collect`: the summary,
figures and report of every run finished, without running any; it first
asks `run-case slurm-report-gate` whether a run task is still queued (a
task's requeue can release afterany) and, if one is, is submitted again
after it (slurm/report.json names the current report job).

Each run directory keeps its job in `.slurm-job.json`, which `run-case
status` reads to add the job's Slurm state to what the files say.
"""
from __future__ import annotations

import contextlib
import contextvars
import json
import re
import shlex
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from .atomic import atomic_write
from .config import ConfigError
from .run import Run

JOB_RECORD = ".slurm-job.json"
SCRIPTS = "slurm"  # the study folder's subfolder of job scripts and their logs
REPORT_RECORD = "report.json"  # in SCRIPTS: the report job and the run arrays it waits for
REPORT_RESUBMITTED = 75  # the gate's exit code when it has submitted the report job again (EX_TEMPFAIL)
# What a task's log says when the task stops its run for the time limit and
# requeues itself; the report gate submits such a task again when Slurm
# did not requeue it (at most GATE_RESUBMITS times a run)
STOPPED_FOR_REQUEUE = "run-case: stopped before the time limit"
REQUEUE_REFUSED = "run-case: scontrol refused the requeue"
GATE_RESUBMITS = 3
# Whether a run directory holds its finished run (a task's script asks it
# when run-case has ended: finished, or stopped by the signal, or failed)
FINISHED_CHECK = "import sys; from pycase.slurm import run_finished; sys.exit(0 if run_finished(sys.argv[1]) else 1)"


@dataclass
class SlurmOptions:
    """What every job of a study asks Slurm for."""

    time_limit: str = "24:00:00"  # per job, in sbatch's --time formats
    stop_before: int = 120  # s before the time limit at which run-case is asked to write and stop
    partition: str | None = None
    account: str | None = None
    sbatch_file: Path | None = None  # extra "#SBATCH ..." lines, copied into every script

    def validate(self) -> "SlurmOptions":
        """Check every option before anything is written or submitted."""
        limit = time_limit_seconds(self.time_limit)
        if not (isinstance(self.stop_before, int) and 0 < self.stop_before < limit):
            raise ConfigError("stop_before", self.stop_before,
                              f"seconds before the time limit ({limit} s) at which a job's run writes and stops",
                              f"an integer between 1 and {limit - 1}")
        for name, value in (("partition", self.partition), ("account", self.account)):
            if value is not None and not re.fullmatch(r"[A-Za-z0-9_.,-]+", value):
                raise ConfigError(name, value, "not a Slurm name", "letters, digits, '_', '.', ',' and '-'")
        self.extra_lines()
        if shutil.which("sbatch") is None:
            raise ConfigError("slurm", "sbatch", "Slurm's sbatch is not on PATH",
                              "a machine with Slurm's client commands (a cluster's login node)")
        return self

    def extra_lines(self) -> list[str]:
        """The sbatch file's '#SBATCH' lines (blank lines and '#' comments skipped)."""
        if self.sbatch_file is None:
            return []
        path = Path(self.sbatch_file)
        if not path.is_file():
            raise ConfigError("sbatch_file", str(path), "no such file", "a file of '#SBATCH ...' lines")
        lines = []
        for number, line in enumerate(path.read_text().splitlines(), 1):
            line = line.strip()
            if not line or (line.startswith("#") and not line.startswith("#SBATCH")):
                continue
            if not line.startswith("#SBATCH "):
                raise ConfigError("sbatch_file", f"{path}:{number}", f"not an #SBATCH line: {line!r}",
                                  "lines of the form '#SBATCH --option=value'")
            lines.append(line)
        return lines


def time_limit_seconds(limit: str) -> int:
    """sbatch's --time in seconds: M, M:S, H:M:S, D-H, D-H:M or D-H:M:S."""
    text = str(limit).strip()
    match = re.fullmatch(r"(?:(\d+)-)?(\d+)(?::(\d+))?(?::(\d+))?", text)
    if not match:
        raise ConfigError("time_limit", limit, "not a Slurm time limit",
                          "minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS")
    days, a, b, c = match.groups()
    if days is not None:  # D-H[:M[:S]]
        seconds = int(days) * 86400 + int(a) * 3600 + int(b or 0) * 60 + int(c or 0)
    elif c is not None:  # H:M:S
        seconds = int(a) * 3600 + int(b) * 60 + int(c)
    elif b is not None:  # M:S
        seconds = int(a) * 60 + int(b)
    else:  # M
        seconds = int(a) * 60
    if seconds <= 0:
        raise ConfigError("time_limit", limit, "a job needs some time", "a positive time limit")
    return seconds


# ---- how a study's runs are dispatched --------------------------------------
# None: run here (the default); a Submission: submit them; COLLECT: run none,
# summarise those finished (the report job).
COLLECT = "collect"
_dispatch: contextvars.ContextVar = contextvars.ContextVar("dispatch", default=None)


@dataclass
class Submission:
    options: SlurmOptions
    command: list[str]  # the study's command line (without the program), for the report job
    study: str


class Submitted(Exception):
    """Every unfinished run of a study is submitted (not an error): the
    jobs, for the command to print."""

    def __init__(self, jobs: list[tuple[str, str]], folder: Path):
        self.jobs, self.folder = jobs, folder
        super().__init__(", ".join(f"{name}: job {job}" for name, job in jobs))


@contextlib.contextmanager
def dispatching(how):
    token = _dispatch.set(how)
    try:
        yield
    finally:
        _dispatch.reset(token)


def dispatch():
    return _dispatch.get()


def run_case_program() -> str:
    """The run-case executable the jobs call: this one."""
    found = shutil.which("run-case")
    here = Path(sys.executable).with_name("run-case")
    return str(here if here.exists() else Path(found).resolve() if found else "run-case")


def _header(name: str, n_tasks: int, log: Path, options: SlurmOptions, extra: list[str]) -> list[str]:
    lines = ["#!/bin/bash", f"#SBATCH --job-name={name}", f"#SBATCH --ntasks={n_tasks}",
             f"#SBATCH --time={options.time_limit}", f"#SBATCH --output={log}", "#SBATCH --open-mode=append"]
    lines += [f"#SBATCH --partition={options.partition}"] if options.partition else []
    lines += [f"#SBATCH --account={options.account}"] if options.account else []
    return lines + extra


def array_name(n_procs: int) -> str:
    """The job array of a study's runs on n_procs processes (slurm/<name>.sbatch)."""
    return f"runs-np{n_procs}"


def run_log(folder: Path, n_procs: int, index: int) -> Path:
    """The Slurm log of one task of the array (its --output)."""
    return Path(folder).resolve() / SCRIPTS / f"{array_name(n_procs)}-{index}.log"


def array_script(run_dirs: list[Path], n_procs: int, study: str, options: SlurmOptions, cwd: Path) -> str:
    """The batch script of a study's runs on n_procs processes, a job array
    with one task per run: each task runs its run to the end time, writing
    and stopping when Slurm's signal comes, and requeues itself while the
    run is not finished.  `sbatch --array=I` on it runs task I alone."""
    run_dirs = [Path(d).resolve() for d in run_dirs]
    folder = run_dirs[0].parent
    log = run_log(folder, n_procs, 0).with_name(f"{array_name(n_procs)}-%a.log")
    lines = _header(f"{study}-{array_name(n_procs)}", n_procs, log, options, options.extra_lines())
    lines += [f"#SBATCH --array=0-{len(run_dirs) - 1}", f"#SBATCH --signal=B:TERM@{options.stop_before}",
              "#SBATCH --requeue", "",
              f"# Written by run-case {study} --slurm: task I runs runs[I] to its end time.",
              "# Slurm signals this shell before the time limit; run-case then has the solver",
              "# write its time and stop, and the task requeues itself to go on.",
              "runs=(", *[f"    {shlex.quote(str(d))}  # task {i}" for i, d in enumerate(run_dirs)], ")",
              'run_dir="${runs[$SLURM_ARRAY_TASK_ID]}"',
              f"cd {shlex.quote(str(cwd))}",
              'echo "run-case: task ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} (restart ${SLURM_RESTART_COUNT:-0})'
              ' on $(hostname) at $(date -Is): $run_dir"',
              f'{shlex.quote(run_case_program())} run --resume "$run_dir" --quiet &',
              "pid=$!",
              "signalled=0",
              "trap 'signalled=1; kill -TERM $pid 2>/dev/null' TERM",
              "wait $pid",
              "while kill -0 $pid 2>/dev/null; do wait $pid; done  # the trap ends the first wait early",
              "# what the run's files say, not an exit code: the signal may come as the run ends",
              f"if {shlex.quote(sys.executable)} -c {shlex.quote(FINISHED_CHECK)} \"$run_dir\"; then",
              "    exit 0",
              "elif [ $signalled -eq 1 ]; then",
              f'    echo "{STOPPED_FOR_REQUEUE} at $(date -Is): requeued"',
              '    scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}" || '
              f'{{ echo "{REQUEUE_REFUSED} (exit $?)"; exit 1; }}',
              "    exit 0",
              "fi",
              'echo "run-case: $run_dir did not finish and was not stopped by the time limit (its log says why)"',
              "exit 1", ""]
    return "\n".join(lines)


def report_script(folder: Path, command: list[str], study: str, options: SlurmOptions, cwd: Path) -> str:
    """The batch script of the study's summary, figures and report, after its
    runs (the job arrays in slurm/report.json)."""
    folder = Path(folder).resolve()
    scripts = folder / SCRIPTS
    program = shlex.quote(run_case_program())
    lines = _header(f"{study}-report", 1, scripts / "report.log", options, options.extra_lines())
    lines += ["", f"# Written by run-case {study} --slurm: after the runs, the study's summary,",
              "# figures and report from the runs finished (--collect runs none).",
              "# afterany also lets this job start when a run task requeues itself (that",
              "# instance ends CANCELLED before the task is pending again): while a run",
              "# task is still queued, the gate submits this script again after them and",
              f"# this job ends ({REPORT_RESUBMITTED}).",
              f"cd {shlex.quote(str(cwd))}",
              f"{program} slurm-report-gate {shlex.quote(str(folder))}; gate=$?",
              f"if [ $gate -eq {REPORT_RESUBMITTED} ]; then exit 0; elif [ $gate -ne 0 ]; then exit $gate; fi",
              " ".join(shlex.quote(a) for a in [run_case_program(), *command, "--collect"]) + "; code=$?",
              "# the report of what there is, even when a run did not finish (the summary says which)",
              f"{program} report {shlex.quote(str(folder))} || code=$?",
              "exit $code", ""]
    return "\n".join(lines)


def write_report_record(folder: Path, job: str, after: list[str]) -> None:
    """slurm/report.json: the report job and the run arrays it waits for
    (`run-case status` and the gate read it)."""
    atomic_write(Path(folder) / SCRIPTS / REPORT_RECORD,
                 json.dumps({"job_id": job, "after": list(after)}, indent=2) + "\n")


# Slurm's job states that end a job instance for good; every other state
# (PENDING, RUNNING, REQUEUED, COMPLETING, SUSPENDED, ...) means the task
# is still queued or running
ENDED_STATES = frozenset({"COMPLETED", "CANCELLED", "FAILED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY",
                          "PREEMPTED", "BOOT_FAIL", "DEADLINE"})
GATE_SETTLE_S = 60.0  # how long the gate watches an unfinished run's ended task for its requeue
GATE_POLL_S = 2.0


def task_states(jobs: list[str]) -> dict[str, tuple[str, str]] | None:
    """Every task of `jobs` (job arrays) that Slurm still knows, in any
    state: {task ("1_0", or "1_[0-3]" for tasks not yet started): (its
    job id, its state)}; {} when Slurm knows none of them (purged), None
    when Slurm could not be asked (squeue failed otherwise)."""
    if not jobs:
        return {}
    done = subprocess.run(["squeue", "-h", "-t", "all", "-o", "%i %A %T", "-j", ",".join(jobs)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        # squeue refuses ids it has purged: nothing of them is queued
        return {} if "Invalid job id" in done.stderr else None
    return {task: (job, state) for task, job, state in
            (line.split() for line in done.stdout.splitlines() if len(line.split()) == 3)}


def run_finished(run_dir: Path) -> bool:
    """Whether a run directory holds its finished run (the task script's
    FINISHED_CHECK and the report gate ask it)."""
    return Run(run_dir).finished


def _unfinished_tasks(folder: Path, arrays: list[str]) -> dict[str, Path]:
    """The study's run directories submitted as tasks of `arrays` whose run
    is not finished: {task id: directory}."""
    tasks = {}
    for run_dir in sorted(p for p in Path(folder).iterdir() if p.is_dir()):
        record = job_record(run_dir)
        if record and record["job_id"].split("_")[0] in arrays and not run_finished(run_dir):
            tasks[record["job_id"]] = run_dir
    return tasks


def report_gate(folder: Path, settle_s: float = GATE_SETTLE_S, poll_s: float = GATE_POLL_S,
                log=print) -> str | None:
    """What the report job does first (`run-case slurm-report-gate`): while
    a task of the runs it waits for is still queued, submit the report
    script again after those tasks and record it; the new job id, or None
    when no run task is queued and the report may go on.

    afterany lets the report start when a run task requeues itself, and
    for a moment that task's instance has ended (CANCELLED) before the task
    is pending again.  So a run whose files say it is not finished and
    whose task has ended is watched for up to `settle_s` seconds: a task
    requeued in that time is waited for.  One still ended whose log says
    it stopped for the time limit to requeue itself was not requeued by
    Slurm (seen once in the tests: the task ended FAILED): it is submitted
    again (`sbatch --array=I`, at most GATE_RESUBMITS times a run) and the
    report after it.  Any other is a run that stopped for good (failed or
    cancelled) and the report goes on without it.  When squeue cannot be
    asked for that long, the gate fails (no report of unfinished runs)."""
    path = Path(folder) / SCRIPTS / REPORT_RECORD
    # a report submitted with no runs to wait for may start before submit_plan has written its record
    record = json.loads(path.read_text()) if path.exists() else {"after": []}
    arrays = record["after"]
    unfinished = _unfinished_tasks(folder, arrays) if arrays else {}
    deadline = time.monotonic() + settle_s
    while True:
        states = task_states(arrays)
        if states is not None:
            still = sorted({job for job, state in states.values() if state not in ENDED_STATES})
            if still:
                job = sbatch(Path(folder) / SCRIPTS / "report.sbatch", "--dependency=afterany:" + ":".join(still))
                write_report_record(folder, job, arrays)
                return job
            ended = {task: states[task][1] for task in unfinished if task in states}
            if not ended:
                return None  # every run finished, or Slurm no longer knows its task
        if time.monotonic() >= deadline:
            if states is None:
                raise ConfigError("slurm", ",".join(arrays), f"squeue could not be asked for {settle_s:g} s",
                                  "a controller that answers; run the report again with --collect")
            again = {task: _submit_again(unfinished[task], task, state, log)
                     for task, state in sorted(ended.items()) if _meant_to_go_on(unfinished[task])}
            stopped = {task: state for task, state in ended.items() if task not in again}
            if stopped:
                log("run-case: unfinished runs whose tasks ended and were not requeued: "
                    + ", ".join(f"{unfinished[t].name} ({t} {s})" for t, s in sorted(stopped.items())))
            if not again:
                return None
            new_arrays = sorted({job.split("_")[0] for job in again.values()})
            job = sbatch(Path(folder) / SCRIPTS / "report.sbatch", "--dependency=afterany:" + ":".join(new_arrays))
            write_report_record(folder, job, arrays + new_arrays)
            return job
        time.sleep(poll_s)


def _meant_to_go_on(run_dir: Path) -> bool:
    """Whether the run's task stopped it for the time limit to requeue
    itself (its log's last run-case line says so), with resubmissions
    left."""
    record = job_record(run_dir)
    if record.get("resubmitted", 0) >= GATE_RESUBMITS or not Path(record["log"]).exists():
        return False
    said = [line for line in Path(record["log"]).read_text(errors="replace").splitlines()
            if line.startswith("run-case:")]
    return bool(said) and said[-1].startswith((STOPPED_FOR_REQUEUE, REQUEUE_REFUSED))


def _submit_again(run_dir: Path, task: str, state: str, log) -> str:
    """Submit a run's task again (`sbatch --array=I` on its array's script),
    record it; the new task's id."""
    record = job_record(run_dir)
    index = task.split("_")[1]
    job = f"{sbatch(Path(record['script']), f'--array={index}')}_{index}"
    write_job_record(run_dir, job, Path(record["script"]), Path(record["log"]), record.get("resubmitted", 0) + 1)
    log(f"run-case: {run_dir.name}: its task {task} stopped for the time limit, but Slurm did not requeue it "
        f"({state}): submitted again as Slurm job {job}")
    return job


def sbatch(script: Path, *options: str) -> str:
    """Submit a script; its job id."""
    done = subprocess.run(["sbatch", "--parsable", *options, str(script)], capture_output=True, text=True)
    if done.returncode != 0:
        raise ConfigError("slurm", str(script), f"sbatch refused it: {done.stderr.strip()}",
                          "options the cluster accepts (partition, account, time limit)")
    return done.stdout.strip().split(";")[0]


def write_job_record(run_dir: Path, job: str, script: Path, log: Path, resubmitted: int = 0) -> None:
    """.slurm-job.json: the run's task, its script and log, and how many
    times the report gate has submitted it again."""
    atomic_write(Path(run_dir) / JOB_RECORD, json.dumps(
        {"job_id": job, "script": str(script), "log": str(log), "resubmitted": resubmitted,
         "submitted": time.strftime("%Y-%m-%dT%H:%M:%S%z")}, indent=2) + "\n")


def job_record(run_dir: Path) -> dict | None:
    path = Path(run_dir) / JOB_RECORD
    return json.loads(path.read_text()) if path.exists() else None


def job_fields(job: str) -> dict[str, str] | None:
    """Slurm's fields of a job (`scontrol show job -o`), None when Slurm
    no longer knows it (purged after MinJobAge) or cannot be asked."""
    if shutil.which("scontrol") is None:
        return None
    done = subprocess.run(["scontrol", "show", "job", "-o", str(job)], capture_output=True, text=True)
    if done.returncode != 0 or not done.stdout.strip():
        return None
    return dict(re.findall(r"(\w+)=(\S*)", done.stdout.splitlines()[0]))


def job_state(run_dir: Path) -> str | None:
    """The Slurm state of the job a run was submitted as, in words; None
    for a run not submitted."""
    record = job_record(run_dir)
    return None if record is None else _state_of(record["job_id"])


def report_job_state(folder: Path) -> str | None:
    """The Slurm state of a study folder's report job; None if it has none."""
    path = Path(folder) / SCRIPTS / REPORT_RECORD
    return _state_of(json.loads(path.read_text())["job_id"]) if path.exists() else None


def _state_of(job: str) -> str:
    fields = job_fields(job)
    if fields is None:
        return f"Slurm job {job}: no longer known to Slurm"
    state, reason = fields.get("JobState", "?"), fields.get("Reason", "None")
    restarts = int(fields.get("Restarts", "0") or 0)
    text = f"Slurm job {job}: {state.lower()}"
    if state == "PENDING" and reason not in ("None", ""):
        text += f" ({reason})"
    if restarts:
        text += f", requeued {restarts} time{'s' if restarts > 1 else ''}"
    if state in ("FAILED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "CANCELLED", "BOOT_FAIL", "DEADLINE"):
        text += f" (exit code {fields.get('ExitCode', '?')}, reason {reason})"
    return text


def submit_plan(plan, folder: Path, submission: Submission, prepare, finished, log=print):
    """Write every unfinished run of `plan` (prepare(run, out): its run
    directory, as a local run would write it), submit them as job arrays
    (one per process count: a task's --ntasks is its array's), then the
    report job after them; raises Submitted with the jobs."""
    folder = Path(folder)
    scripts = folder / SCRIPTS
    scripts.mkdir(parents=True, exist_ok=True)
    cwd = Path.cwd()
    groups: dict[int, list] = {}
    for run in plan:
        out = folder / run.name
        if finished(run, out):
            log(f"run-case: {run.name}: finished before, not submitted")
            continue
        prepare(run, out)
        groups.setdefault(run.cfg.n_procs, []).append((run, out))
    jobs = []
    for n_procs, members in groups.items():
        script = scripts / f"{array_name(n_procs)}.sbatch"
        atomic_write(script, array_script([out for _, out in members], n_procs, submission.study,
                                          submission.options, cwd))
        array = sbatch(script)
        for index, (run, out) in enumerate(members):
            task = f"{array}_{index}"
            write_job_record(out, task, script, run_log(folder, n_procs, index))
            log(f"run-case: {run.name}: {run.label}: submitted as Slurm job {task} ({script})")
        jobs.append((array_name(n_procs), array))
    script = scripts / "report.sbatch"
    atomic_write(script, report_script(folder, submission.command, submission.study, submission.options, cwd))
    after = ["--dependency=afterany:" + ":".join(job for _, job in jobs)] if jobs else []
    job = sbatch(script, *after)
    write_report_record(folder, job, [j for _, j in jobs])
    log(f"run-case: the summary, figures and report: Slurm job {job}, after the runs ({script})")
    raise Submitted(jobs + [("report", job)], folder)
