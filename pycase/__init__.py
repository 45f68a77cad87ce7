"""pycase: build, run and post-process denseParticleFoamLoth pipe cases."""
