"""Post-processing: OpenFOAM's output of a finished (or running) case into the
run-directory contract files (results/summary.json, results/profiles.csv)."""
from .results import post_process  # noqa: F401
