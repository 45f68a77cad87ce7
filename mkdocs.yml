site_name: pipeCfdDem
site_description: CFD-DEM of coarse particles in vertical pipe upflow (denseParticleFoamLoth and pycase)
docs_dir: docs
site_dir: build/site
theme:
  name: mkdocs
strict: true
hooks:
  - docs/hooks/generated_pages.py
exclude_docs: |
  hooks/
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - The CLI: cli.md
  - The run directory: run-directory.md
  - The models: models.md
  - Verification: verification.md
  - Performance: performance.md
  - Parallel runs and clusters: clusters.md
  - Results:
      - results/index.md
      - Table 2, paper mesh (paper preset), 4 s: results/paper/README.md
      - "Table 2, paper mesh: the report": results/paper/report.md
      - Table 2 row 1, paper mesh, 4 s: results/paper-row1-4s/README.md
      - "paper mesh, row 1: the run": results/paper-row1-4s/results/report.md
      - Volume smoothing, row 2: results/smoothing-row2/README.md
      - "smoothing, quick, none: the run": results/smoothing-row2/quick-smooth0dp/results/report.md
      - "smoothing, quick, 2 d_p: the run": results/smoothing-row2/quick-smooth2dp/results/report.md
      - "smoothing, paper mesh, 2 d_p: the run": results/smoothing-row2/paper-smooth2dp/results/report.md
      - Lift map in the paper runs' water: results/lift-map-paper-laden/README.md
      - Lift map, quick water run: results/lift-map-quick-water/README.md
      - Coupling interval, quick row 1: results/coupling-study-quick-1/README.md
      - Coupling interval, quick row 1, the report: results/coupling-study-quick-1/report.md
      - Coupling interval, quick row 2: results/coupling-study-quick-2/README.md
      - Coupling interval, the report: results/coupling-study-quick-2/report.md
      - DEM loops, quick row 1: results/loop-study-quick-1/README.md
      - Fluid solver, quick row 1: results/fluid-solver-quick-1/README.md
      - Fluid solver, the report: results/fluid-solver-quick-1/report.md
      - Lift study, 2.32 mm, quick: results/lift-study-quick-2.32mm/README.md
      - Lift study, the report: results/lift-study-quick-2.32mm/report.md
      - DEM loops, the report: results/loop-study-quick-1/report.md
      - Lift study, row 2, quick: results/lift-study-quick-row2/README.md
      - Lift study, row 2, the report: results/lift-study-quick-row2/report.md
      - Modulation study, rows 1–3, quick: results/modulation-study-quick-rows1-3/README.md
      - Modulation study, the report: results/modulation-study-quick-rows1-3/report.md
      - Pressure-gradient force, quick row 1: results/pressure-gradient-quick-1/README.md
      - Pressure-gradient force, the report: results/pressure-gradient-quick-1/report.md
      - Pressure drop against C_v, quick: results/quick-cv-4.5ms/README.md
      - "quick, water alone: the run": results/quick-cv-4.5ms/water/results/report.md
      - "quick, C_v 1 %: the run": results/quick-cv-4.5ms/cv1/results/report.md
      - "quick, C_v 2.5 %: the run": results/quick-cv-4.5ms/cv2.5/results/report.md
      - "quick, C_v 5 %: the run": results/quick-cv-4.5ms/cv5/results/report.md
  - Limits: limits.md
  - Tests: testing.md
  - Contributing: contributing.md
