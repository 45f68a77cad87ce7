"""What a run can end in besides its results (raised by the runner, the
locks and the divergence watch; the CLI turns them into exit codes)."""


class RunError(RuntimeError):
    pass


class Interrupted(RunError):
    """The run was stopped on request after writing a restartable time."""


class Diverged(RunError):
    """The solver was stopped because its numbers blew up."""
