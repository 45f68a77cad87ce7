"""Pictures of the particles in the pipe (paper Figs. 3, 7, 11), rendered off
screen with pyvista: a 3-D view of the pipe segment around the profile plane
and the cross-section slab seen along the axis, particles drawn as spheres of
their diameter coloured by their axial velocity."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .atomic import atomic_path

SEGMENT = 0.05  # m of pipe shown on each side of the profile plane


def particles_picture(run_dir: Path, cfg, cloud: dict, t: float) -> Path:
    if not os.environ.get("DISPLAY"):
        # No X server: go straight to VTK's EGL window (else VTK tries X first and warns)
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista as pv

    radius = cfg.mesh.diameter / 2
    z0 = cfg.sampling.z_profile
    pts, u, d = cloud["points"], cloud["U"], cloud["d"]
    segment = np.abs(pts[:, 2] - z0) <= SEGMENT
    slab = np.abs(pts[:, 2] - z0) <= cfg.sampling.slab_half_width
    plotter = pv.Plotter(off_screen=True, shape=(1, 2), window_size=(1400, 900), border=False)
    clim = (float(u[:, 2].min()), float(u[:, 2].max())) if len(u) else (0.0, 1.0)
    for col, (sel, view) in enumerate(((segment, "side"), (slab, "axis"))):
        plotter.subplot(0, col)
        height = 2 * (SEGMENT if view == "side" else cfg.sampling.slab_half_width)
        pipe = pv.Cylinder(center=(0, 0, z0), direction=(0, 0, 1), radius=radius, height=height,
                           resolution=64, capping=False)
        plotter.add_mesh(pipe, color="lightgrey", opacity=0.15 if view == "side" else 0.4)
        if sel.any():
            cloud_pd = pv.PolyData(pts[sel])
            cloud_pd["U_z (m/s)"] = u[sel, 2]
            cloud_pd["d"] = d[sel]
            spheres = cloud_pd.glyph(geom=pv.Sphere(radius=0.5, theta_resolution=12, phi_resolution=12),
                                     scale="d", orient=False)
            plotter.add_mesh(spheres, scalars="U_z (m/s)", cmap="viridis", clim=clim,
                             show_scalar_bar=(col == 1))
        if view == "side":
            plotter.view_xz()
            plotter.camera.azimuth = 30
            plotter.camera.elevation = 10
            plotter.reset_camera()
            plotter.add_text(f"{segment.sum()} particles within ±{SEGMENT:g} m of z = {z0:g} m, t = {t:g} s",
                             font_size=10)
        else:
            plotter.view_xy()
            plotter.reset_camera()
            plotter.add_text(f"{slab.sum()} particles within ±{cfg.sampling.slab_half_width * 1e3:g} mm "
                             f"of z = {z0:g} m (seen along the axis)", font_size=10)
    plotter.add_text(f"C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1e3:g} mm, lift {cfg.lift}",
                     position="lower_left", font_size=9)
    path = Path(run_dir) / "results" / "figures" / "particles_3d.png"
    with atomic_path(path) as tmp:
        plotter.screenshot(str(tmp))
    plotter.close()
    return path
