"""`run-case <study> --slurm` against a real Slurm: Debian's slurmctld, slurmd
and munge started on this machine for the module (one node, its CPUs, a
short MaxTime, everything in a temporary folder, its own ports, localhost
only), and stopped whatever happens.  `make deps` installs the packages."""
import json
import os
import shutil
import socket
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

from pycase import cli, slurm
from pycase.config import ConfigError
from pycase.run import Run
from reference_runs import assert_same_statistics, read_reference, read_run

pytestmark = pytest.mark.solver
DAEMONS = ("munged", "slurmctld", "slurmd")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _config(root: Path, node: str) -> str:
    return "\n".join([
        "ClusterName=pycase-test", f"SlurmctldHost={node}(127.0.0.1)",
        f"SlurmctldPort={_free_port()}", f"SlurmdPort={_free_port()}",
        "AuthType=auth/munge", f"AuthInfo=socket={root}/socket/munge.socket", "CredType=cred/munge",
        # what works without cgroups or accounting (a container, as root)
        "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "JobAcctGatherType=jobacct_gather/none",
        "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core", "SchedulerType=sched/backfill",
        f"StateSaveLocation={root}/state", f"SlurmdSpoolDir={root}/spool",
        f"SlurmctldPidFile={root}/slurmctld.pid", f"SlurmdPidFile={root}/slurmd.pid",
        f"SlurmctldLogFile={root}/log/slurmctld.log", f"SlurmdLogFile={root}/log/slurmd.log",
        "SlurmUser=root", "SlurmdUser=root", "ReturnToService=2", "JobRequeue=1",
        "MinJobAge=1800",  # finished jobs stay known to scontrol for the test's checks
        "KillWait=10",
        f"NodeName={node} NodeAddr=127.0.0.1 CPUs={os.cpu_count()} State=UNKNOWN",
        f"PartitionName=test Nodes={node} Default=YES MaxTime=10 State=UP", ""])


@pytest.fixture(scope="module")
def slurm_cluster():
    """A one-node Slurm on localhost: {'SLURM_CONF': path}."""
    missing = [tool for tool in (*DAEMONS, "sbatch", "scontrol", "sinfo") if shutil.which(tool) is None]
    assert not missing, f"{missing} not installed: make deps installs slurm-wlm and munge"
    if os.geteuid() != 0:
        pytest.skip("the test's Slurm runs its daemons as root (SlurmdUser=root)")
    # munged wants its socket's folder and every one above it searchable by
    # all: pytest's own temporary folders are not (0700)
    root = Path(tempfile.mkdtemp(prefix="pycase-slurm-"))
    root.chmod(0o755)
    for sub, mode in (("munge", 0o700), ("socket", 0o755), ("state", 0o700), ("spool", 0o700), ("log", 0o700)):
        (root / sub).mkdir(mode=mode)
    key = root / "munge" / "munge.key"
    key.write_bytes(os.urandom(1024))
    key.chmod(0o400)
    conf = root / "slurm.conf"
    conf.write_text(_config(root, socket.gethostname().split(".")[0]))
    env = dict(os.environ, SLURM_CONF=str(conf))
    started = []
    try:
        started.append(subprocess.Popen(
            ["munged", "-F", f"--key-file={key}", f"--socket={root}/socket/munge.socket",
             f"--pid-file={root}/munge/munged.pid", f"--log-file={root}/munge/munged.log",
             f"--seed-file={root}/munge/seed"], env=env))
        _wait(lambda: (root / "socket" / "munge.socket").exists(), 30, "munged's socket")
        for daemon in ("slurmctld", "slurmd"):
            started.append(subprocess.Popen([daemon, "-D"], env=env, stdout=subprocess.DEVNULL,
                                            stderr=subprocess.DEVNULL))
        _wait(lambda: subprocess.run(["sinfo", "-h", "-o", "%t"], env=env, capture_output=True,
                                     text=True).stdout.strip() == "idle", 60, "the node idle in sinfo")
        yield {"SLURM_CONF": str(conf)}
    finally:
        # the jobs first (their processes belong to slurmstepd, not to the daemons), then the daemons
        subprocess.run(["scancel", "--full", "--partition=test"], env=env, capture_output=True)
        with_jobs = lambda: subprocess.run(["squeue", "-h"], env=env, capture_output=True, text=True).stdout
        deadline = time.time() + 30
        while started and with_jobs().strip() and time.time() < deadline:
            time.sleep(1)
        for proc in reversed(started):
            proc.terminate()
        for proc in reversed(started):
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                proc.kill()
        shutil.rmtree(root, ignore_errors=True)


def _wait(ready, seconds: float, what: str) -> None:
    deadline = time.time() + seconds
    while not ready():
        assert time.time() < deadline, f"Slurm test set-up: no {what} after {seconds} s"
        time.sleep(0.5)


def test_time_limit_formats():
    """sbatch's --time formats in seconds, and what is refused."""
    assert [slurm.time_limit_seconds(t) for t in ("3", "2:30", "1:00:00", "1-2", "1-2:3", "1-0:0:5")] == \
        [180, 150, 3600, 93600, 93780, 86405]
    for bad in ("0", "1h", "", "-3"):
        with pytest.raises(ConfigError):
            slurm.time_limit_seconds(bad)


def test_bad_slurm_options_are_refused_before_anything_is_written(tmp_path, capsys):
    extra = tmp_path / "extra.sbatch"
    extra.write_text("#SBATCH --qos=short\n--mem=4G\n")
    for options, said in ((["--time-limit", "2", "--stop-before", "120"], "stop_before"),
                          (["--time-limit", "2h"], "time_limit"), (["--partition", "a b"], "partition"),
                          (["--sbatch-file", str(extra)], "not an #SBATCH line")):
        out = tmp_path / "study"
        assert cli.main(["loop-study", "--preset", "smoke", "--slurm", *options, "--out", str(out)]) == 2
        assert said in capsys.readouterr().err and not out.exists()


def _released(env: dict) -> None:
    """Slurm holds a requeued job for 2 minutes (its fixed BeginTime after a
    requeue); the test lets it go at once."""
    pending = subprocess.run(["squeue", "-h", "-t", "PD", "-o", "%i %r"], env=env, capture_output=True,
                             text=True).stdout.split("\n")
    for job, reason in (line.split() for line in pending if line.strip()):
        if reason == "BeginTime":
            subprocess.run(["scontrol", "update", f"JobId={job}", "StartTime=now"], env=env, capture_output=True)


def test_a_study_runs_as_slurm_jobs_stopped_at_their_limit_and_requeued(slurm_cluster, tmp_path, monkeypatch,
                                                                          capsys, built):
    """The smoke pressure-gradient study (two runs) as a Slurm job array whose 2-minute limit,
    with the runs asked to stop 50 s before it, is shorter than a run (about
    110 s each on one core, measured): each
    run is stopped by its limit at least once, requeued and resumed, and
    finishes; its results are the local run's (the stored smoke reference)
    within their statistical error; the report job ran after both; and
    `run-case status` told the states on the way."""
    for name, value in slurm_cluster.items():
        monkeypatch.setenv(name, value)
    monkeypatch.chdir(tmp_path)
    env = dict(os.environ)
    folder = tmp_path / "loops"
    extra = tmp_path / "extra.sbatch"
    extra.write_text("# the site's own lines, copied into every script\n#SBATCH --comment=pycase-test\n")
    assert cli.main(["pressure-gradient-study", "--preset", "smoke", "--slurm", "--time-limit", "2", "--stop-before", "50",
                     "--sbatch-file", str(extra), "--out", str(folder)]) == 0
    printed = capsys.readouterr().out
    runs = ("pg-full", "pg-carrier-acceleration")
    records = {name: slurm.job_record(folder / name) for name in runs}
    jobs = {name: record["job_id"] for name, record in records.items()}
    report_job = json.loads((folder / "slurm" / "report.json").read_text())["job_id"]
    array = jobs["pg-full"].split("_")[0]
    assert [jobs[name] for name in runs] == [f"{array}_0", f"{array}_1"]  # the study is one job array
    assert f"submitted as Slurm job {jobs['pg-full']}" in printed and "after the runs" in printed
    script = (folder / "slurm" / "runs-np1.sbatch").read_text()
    assert "#SBATCH --signal=B:TERM@50" in script and "#SBATCH --comment=pycase-test" in script
    assert "#SBATCH --ntasks=1" in script and "#SBATCH --array=0-1" in script
    assert f"{folder / 'pg-carrier-acceleration'}  # task 1" in script

    def current_report_job():
        # the report job submits itself again while a requeued run is queued (slurm.report_script),
        # rewriting report.json before it ends
        return json.loads((folder / "slurm" / "report.json").read_text())["job_id"]

    seen = []
    deadline = time.time() + 40 * 60
    while time.time() < deadline:
        _released(env)
        assert cli.main(["status", str(folder)]) == 0
        seen += capsys.readouterr().out.splitlines()
        report_job = current_report_job()
        report_state = (slurm.job_fields(report_job) or {}).get("JobState")
        if report_state not in ("PENDING", "RUNNING", "CONFIGURING", "COMPLETING", None) \
                and current_report_job() == report_job:
            break
        time.sleep(5)
    # the task each run's record names now: the gate submits a task again if Slurm lost its requeue
    records = {name: slurm.job_record(folder / name) for name in runs}
    fields = {name: slurm.job_fields(record["job_id"]) for name, record in records.items()}
    report_fields = slurm.job_fields(report_job)
    logs = {name: Path(records[name]["log"]).read_text() for name in runs}
    report_log = folder / "slurm" / "report.log"
    assert report_fields["JobState"] == "COMPLETED", (report_fields, logs,
                                                      report_log.read_text() if report_log.exists() else None)
    for name in runs:
        assert Run(folder / name).finished, logs[name]
        assert fields[name]["JobState"] == "COMPLETED"
        assert "requeued" in logs[name], logs[name]  # stopped by its limit, then requeued or submitted again
        assert int(fields[name]["Restarts"]) >= 1 or records[name]["resubmitted"] >= 1, (fields[name], logs[name])
        assert fields[name]["EndTime"] <= report_fields["StartTime"]  # ISO times: the report after the runs
    assert (folder / "report.md").exists() and (folder / "convergence.csv").exists()
    assert "# Pressure-gradient study" in (folder / "report.md").read_text()
    # what status told on the way: a run's job pending or running, then requeued; the report job waiting
    run_lines = [line for line in seen if "/pg-" in line]
    assert any(f"Slurm job {jobs['pg-carrier-acceleration']}: running" in line for line in run_lines)
    assert any("requeued" in line for line in run_lines)
    assert any("summary and report: Slurm job " in line and ": pending (Dependency)" in line for line in seen)
    # The paper's F_p on one process is the smoke reference's case: stopped and resumed, the same statistics
    assert_same_statistics(read_run(folder / "pg-full"), read_reference("smoke"))


def test_runs_on_two_processes_run_as_slurm_tasks_of_two(slurm_cluster, tmp_path, monkeypatch, capsys, built):
    """MPI under Slurm: the smoke single-phase study (water alone at three
    speeds, 0.05 s each) on 2 processes is one job array of --ntasks=2
    tasks; each task's run-case starts mpirun inside its allocation, the
    solver runs on two ranks, the run is reconstructed and post-processed;
    the report job follows with the study's report."""
    for name, value in slurm_cluster.items():
        monkeypatch.setenv(name, value)
    monkeypatch.chdir(tmp_path)
    env = dict(os.environ)
    folder = tmp_path / "water"
    assert cli.main(["single-phase", "--preset", "smoke", "--end-time", "0.05", "--np", "2", "--slurm",
                     "--time-limit", "5", "--out", str(folder)]) == 0
    capsys.readouterr()
    script = (folder / "slurm" / "runs-np2.sbatch").read_text()
    assert "#SBATCH --ntasks=2" in script and "#SBATCH --array=0-2" in script
    report_job = json.loads((folder / "slurm" / "report.json").read_text())["job_id"]
    deadline = time.time() + 15 * 60
    while time.time() < deadline and (slurm.job_fields(report_job) or {}).get("JobState") in (
            "PENDING", "RUNNING", "CONFIGURING", "COMPLETING", None):
        _released(env)
        time.sleep(3)
    runs = [folder / f"uf{uf:g}" for uf in (1.5, 3, 4.5)]
    logs = {run.name: Path(slurm.job_record(run)["log"]).read_text() for run in runs}
    assert slurm.job_fields(report_job)["JobState"] == "COMPLETED", logs
    for run in runs:
        assert Run(run).finished, logs[run.name]
        solver_log = (run / "log.denseParticleFoamLoth").read_text()
        assert "nProcs : 2" in solver_log, solver_log[:2000]
        assert (run / "processor1").is_dir() and (run / "log.reconstructPar").exists()
        assert (run / "results" / "summary.json").exists()
    assert "| uf4.5 | done (earlier) |" in (folder / "report.md").read_text()  # the report job collects finished runs


@pytest.mark.parametrize("case", ["finishes", "stopped", "requeue-refused", "finishes-as-signalled", "fails"])
def test_a_task_script_decides_by_the_runs_files(case, tmp_path, monkeypatch):
    """A task's script, run here with stand-ins for run-case and scontrol:
    it completes when the run finished, requeues only when the run was
    stopped by the signal and did not finish, even when the signal comes as
    the run ends (run-case's exit code is not what decides), fails when
    the run failed by itself, and fails saying so when scontrol refuses the
    requeue (the report gate then submits the task again)."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    refuse = "exit 1" if case == "requeue-refused" else "exit 0"
    (bin_dir / "scontrol").write_text(f"#!/bin/bash\necho \"$@\" >> {tmp_path}/scontrol.calls\n{refuse}\n")
    behaviour = {  # the stand-in run-case: what it does, and on SIGTERM
        "finishes": "touch \"$3/finished\"; exit 0",
        "stopped": "sleep 30 > /dev/null & s=$!; trap 'kill $s; exit 130' TERM; wait",
        "requeue-refused": "sleep 30 > /dev/null & s=$!; trap 'kill $s; exit 130' TERM; wait",
        "finishes-as-signalled": "sleep 30 > /dev/null & s=$!; trap 'kill $s; touch \"$3/finished\"; exit 143' TERM; wait",
        "fails": "exit 1",
    }[case]
    (bin_dir / "run-case").write_text(f"#!/bin/bash\n{behaviour}\n")
    for tool in ("scontrol", "run-case"):
        (bin_dir / tool).chmod(0o755)
    monkeypatch.setattr(slurm, "run_case_program", lambda: str(bin_dir / "run-case"))
    monkeypatch.setattr(slurm, "FINISHED_CHECK",
                        "import os, sys; sys.exit(0 if os.path.exists(sys.argv[1] + '/finished') else 1)")
    run_dir = tmp_path / "study" / "run-a"
    run_dir.mkdir(parents=True)
    script = tmp_path / "task.sbatch"
    script.write_text(slurm.array_script([run_dir], 1, "test-study", slurm.SlurmOptions(), tmp_path))
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}", SLURM_ARRAY_JOB_ID="41",
               SLURM_ARRAY_TASK_ID="0")
    proc = subprocess.Popen(["bash", str(script)], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    if case in ("stopped", "requeue-refused", "finishes-as-signalled"):
        time.sleep(1.0)  # the stand-in is waiting; Slurm's signal comes
        proc.send_signal(15)
    out, _ = proc.communicate(timeout=30)
    calls = (tmp_path / "scontrol.calls").read_text() if (tmp_path / "scontrol.calls").exists() else ""
    assert (proc.returncode, calls) == {"finishes": (0, ""), "stopped": (0, "requeue 41_0\n"),
                                        "requeue-refused": (1, "requeue 41_0\n"),
                                        "finishes-as-signalled": (0, ""), "fails": (1, "")}[case], out
    if case in ("stopped", "requeue-refused"):  # what the report gate reads in the task's log
        said = [line for line in out.splitlines() if line.startswith("run-case:")]
        assert said[-1].startswith({"stopped": slurm.STOPPED_FOR_REQUEUE,
                                    "requeue-refused": slurm.REQUEUE_REFUSED}[case]), out


@pytest.mark.parametrize("case", ["requeue-seen-ended", "requeued-state", "finished", "stopped-for-good",
                                  "requeue-lost", "requeue-lost-too-often", "squeue-fails-once",
                                  "squeue-never-answers"])
def test_the_report_gate_decides_by_slurms_states_and_the_runs_files(case, tmp_path, monkeypatch, capsys):
    """The gate with stand-ins for squeue (its answers scripted, one per
    call) and sbatch: a task that is requeueing shows as ended (CANCELLED)
    for a moment before it is pending again, so an ended task of an
    unfinished run is asked about again until it is queued (the report is
    submitted after it) or the settle time is over (the run stopped for
    good: the report goes on, saying which), unless its log says it
    stopped for the time limit to requeue itself: Slurm lost that requeue
    (seen once in the tests: the task ended FAILED), so the gate submits the
    task again and the report after it, up to slurm.GATE_RESUBMITS times a
    run; an ended task of a finished run lets the report go on at once; a
    squeue that fails is asked again, and one that never answers fails the
    gate rather than reporting on runs that may still run."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    answers = {  # squeue -t all -o '%i %A %T' for array 7 (task 7_0 is job 7, task 7_1 job 9)
        "requeue-seen-ended": ["7_0 7 COMPLETED\n7_1 9 CANCELLED", "7_0 7 COMPLETED\n7_1 9 CANCELLED",
                               "7_0 7 COMPLETED\n7_1 9 PENDING"],
        "requeued-state": ["7_0 7 COMPLETED\n7_1 9 REQUEUED"],
        "finished": ["7_0 7 COMPLETED\n7_1 9 CANCELLED"],
        "stopped-for-good": ["7_0 7 COMPLETED\n7_1 9 CANCELLED"],
        "requeue-lost": ["7_0 7 COMPLETED\n7_1 9 FAILED"],
        "requeue-lost-too-often": ["7_0 7 COMPLETED\n7_1 9 FAILED"],
        "squeue-fails-once": ["!slurm_load_jobs error: Socket timed out on send/recv operation",
                              "7_0 7 COMPLETED\n7_1 9 RUNNING"],
        "squeue-never-answers": ["!slurm_load_jobs error: Unable to contact slurm controller"],
    }[case]
    for i, answer in enumerate(answers):
        (tmp_path / f"answer{i}").write_text(answer.lstrip("!") + "\n")
    # the stand-in squeue: answer i on call i (the last one again after that); '!' answers fail
    fails = [i for i, a in enumerate(answers) if a.startswith("!")]
    (bin_dir / "squeue").write_text(
        "#!/bin/bash\n"
        f"n=$(cat {tmp_path}/calls 2>/dev/null || echo 0); echo $((n+1)) > {tmp_path}/calls\n"
        f"i=$(( n < {len(answers) - 1} ? n : {len(answers) - 1} ))\n"
        f"echo \"$@\" >> {tmp_path}/squeue.args\n"
        f"case \" {' '.join(map(str, fails))} \" in *\" $i \"*) cat {tmp_path}/answer$i >&2; exit 1;; esac\n"
        f"cat {tmp_path}/answer$i\n")
    (bin_dir / "sbatch").write_text(  # job ids 12, 13, ... in the order submitted
        f"#!/bin/bash\necho \"$@\" >> {tmp_path}/sbatch.calls\n"
        f"n=$(cat {tmp_path}/job 2>/dev/null || echo 11); echo $((n+1)) > {tmp_path}/job; echo $((n+1))\n")
    for tool in ("squeue", "sbatch"):
        (bin_dir / tool).chmod(0o755)
    monkeypatch.setenv("PATH", f"{bin_dir}:{os.environ['PATH']}")
    folder = tmp_path / "study"
    (folder / "slurm").mkdir(parents=True)
    (folder / "slurm" / "report.sbatch").write_text("#!/bin/bash\n")
    for index, name in enumerate(("run-a", "run-b")):
        (folder / name).mkdir()
        slurm.write_job_record(folder / name, f"7_{index}", folder / "slurm" / "runs-np1.sbatch",
                               folder / "slurm" / f"runs-np1-{index}.log",
                               resubmitted=slurm.GATE_RESUBMITS if case == "requeue-lost-too-often" else 0)
    last_said = {"stopped-for-good": "run-case: /x/run-b did not finish and was not stopped by the time limit",
                 "requeue-lost": "run-case: stopped before the time limit at 2026-12-21T10:52:50+00:00: requeued",
                 "requeue-lost-too-often": "run-case: scontrol refused the requeue (exit 1)"}.get(case)
    if last_said:  # run-b's task log, as the task script writes it
        (folder / "slurm" / "runs-np1-1.log").write_text(
            "run-case: task 7_1 (restart 0) on vm at 2026-12-21T10:51:50+00:00: /x/run-b\n"
            "slurmstepd-vm: error: *** JOB 9 ON vm CANCELLED AT 2026-12-21T10:52:47 ***\n" + last_said + "\n")
    finished_runs = {"run-a"} | ({"run-b"} if case == "finished" else set())
    monkeypatch.setattr(slurm, "run_finished", lambda run_dir: Path(run_dir).name in finished_runs)
    slurm.write_report_record(folder, "8", ["7"])
    calls = lambda: int((tmp_path / "calls").read_text())
    sbatched = lambda: (tmp_path / "sbatch.calls").read_text() if (tmp_path / "sbatch.calls").exists() else ""
    gate = lambda: slurm.report_gate(folder, settle_s=1.0, poll_s=0.05)
    if case == "squeue-never-answers":
        with pytest.raises(ConfigError, match="squeue could not be asked"):
            gate()
        assert calls() > 2 and sbatched() == ""
        return
    job = gate()
    assert "-t all" in (tmp_path / "squeue.args").read_text()  # ended tasks too: the default hides them
    record = json.loads((folder / "slurm" / "report.json").read_text())
    if case in ("requeue-seen-ended", "requeued-state", "squeue-fails-once"):
        assert job == "12" and record == {"job_id": "12", "after": ["7"]}
        assert sbatched().split()[0] == "--parsable" and "--dependency=afterany:9" in sbatched()
        assert calls() == len(answers)  # asked again only while the answer left it open
    elif case == "requeue-lost":  # run-b's task submitted again (job 12), the report after it (13)
        assert job == "13" and record == {"job_id": "13", "after": ["7", "12"]}
        assert sbatched().splitlines() == [f"--parsable --array=1 {folder / 'slurm' / 'runs-np1.sbatch'}",
                                           f"--parsable --dependency=afterany:12 {folder / 'slurm' / 'report.sbatch'}"]
        task = slurm.job_record(folder / "run-b")
        assert task["job_id"] == "12_1" and task["resubmitted"] == 1
        assert task["log"] == str(folder / "slurm" / "runs-np1-1.log")
        assert slurm.job_record(folder / "run-a")["job_id"] == "7_0"
        assert "run-b: its task 7_1 stopped for the time limit, but Slurm did not requeue it (FAILED): " \
               "submitted again as Slurm job 12_1" in capsys.readouterr().out
    else:
        assert job is None and sbatched() == "" and record == {"job_id": "8", "after": ["7"]}
        said = capsys.readouterr().out
        if case == "finished":
            assert calls() == 1 and said == ""
        else:  # watched for the settle time, then reported
            assert calls() > 3
            state = "FAILED" if case == "requeue-lost-too-often" else "CANCELLED"
            assert f"unfinished runs whose tasks ended and were not requeued: run-b (7_1 {state})" in said


def test_the_report_job_waits_again_while_a_run_task_is_queued(slurm_cluster, tmp_path, monkeypatch, capsys):
    """The report job's gate (afterany also fires when a run task requeues
    itself): with a run array still queued (held here, so it never runs)
    it submits the report script again after that array's tasks, rewrites
    slurm/report.json with the new job (the arrays it waits for unchanged)
    and exits 75; once the array has ended, it lets the report go on (0)."""
    for name, value in slurm_cluster.items():
        monkeypatch.setenv(name, value)
    env = dict(os.environ)
    folder = tmp_path / "study"
    (folder / "slurm").mkdir(parents=True)
    (folder / "slurm" / "report.sbatch").write_text("#!/bin/bash\n#SBATCH --time=1\necho report\n")
    array = subprocess.run(["sbatch", "--parsable", "--hold", "--array=0-1", "--time=1", f"--chdir={tmp_path}",
                            "--wrap", "sleep 30"], env=env, capture_output=True, text=True, check=True).stdout
    array = array.strip().split(";")[0]
    slurm.write_report_record(folder, "1", [array])
    try:
        assert cli.main(["slurm-report-gate", str(folder)]) == slurm.REPORT_RESUBMITTED
        said = capsys.readouterr().out
        record = json.loads((folder / "slurm" / "report.json").read_text())
        assert record["after"] == [array] and record["job_id"] not in ("1", array), record
        assert f"the report is Slurm job {record['job_id']}" in said
        fields = slurm.job_fields(record["job_id"])
        assert fields["JobState"] == "PENDING" and fields["Reason"] == "Dependency", fields
        assert fields["Dependency"].startswith("afterany:"), fields
    finally:
        subprocess.run(["scancel", array], env=env, capture_output=True)
    _wait(lambda: not subprocess.run(["squeue", "-h", "-j", array], env=env, capture_output=True,
                                     text=True).stdout.strip(), 30, "the held array gone from squeue")
    subprocess.run(["scancel", record["job_id"]], env=env, capture_output=True)
    assert cli.main(["slurm-report-gate", str(folder)]) == 0
    assert json.loads((folder / "slurm" / "report.json").read_text()) == record  # not submitted again
