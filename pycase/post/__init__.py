"""Post-processing: OpenFOAM's output of a finished (or running) case into the
run-directory contract files (results/summary.json, results/profiles.csv):
readers (what OpenFOAM wrote) and results (profiles, pressure drop, summary;
post_process)."""
