"""Duct flow (thesis 4.2.1): laminar flow through a square duct, side n = 2a cells.

Reference: the series solution for fully developed flow in a rectangular duct (White, Viscous Fluid Flow, 3rd ed.
2006, eq. 3-48; Boussinesq 1868): for a square of half side a, mean velocity U = 0.1405770 G a^2 / mu, G the
driving pressure gradient (or body force density), mu = rho nu.

Two set-ups:
  periodic: body force G along z, periodic z (the thesis' "body force" runs); error of the mean velocity.
  inlet:    velocity inlet U at zlo, outflow at zhi, length 8 n; G measured as the slope of the section-mean
            pressure over the middle half; error of the mean velocity that passes against 0.1405770 G a^2 / mu.
Also recorded: steps until the mean velocity (periodic) or G (inlet) stays within 0.1 % of its final value, and
the mass flux through every section relative to the inflow rho0 U A (the thesis lost 3 % of it at L = 800).
"""
import glob
import os

import h5py
import numpy as np

TITLE = "square duct, force-driven (periodic) and velocity inlet / outflow"
DESCRIPTION = ("Side n = 2a cells, TRT (Lambda = 3/16), tau = 0.8. periodic: body force along the duct; inlet: "
               "velocity inlet u = 0.002 -> outflow, length 8 n, G from the pressure slope of the middle half. "
               "Notes: steps until steady (0.1 %), worst section mass flux relative to rho0 u A.")
REFERENCE = "series solution, mean velocity 0.1405770 G a^2 / mu (White 2006, eq. 3-48)"
THESIS = {"periodic": "a = 100, 150 000 iterations (Table 4-4); no error given",
          "inlet": "flux lost along the duct: 1e-4 -> 9.69e-5 at L = 800 (3 %)"}
ADVICE = ("Second order: the error falls 4x per doubling of n (+0.92 %, +0.24 %, +0.06 % at n = 10, 20, 40), "
          "so 10 cells across a duct already give 1 %; the inlet/outflow set-up passes the inflow through every "
          "section (worst section flux 3e-7 of rho0 u A at n = 10, 2e-8 at n = 20), unlike the thesis' 3 % loss.")
K = 0.1405770
TAU = 0.8
NU = (TAU - 0.5) / 3
# Inlet speed: low, because at Re ~ 0.2 the pressure drop over the duct, 3 G L = 683 u nu / n in density, must
# stay ~1 % (u = 0.05 gave 34 % at n = 10, and a 15 % lower mean velocity at mid-length for the same mass flux).
U_IN = 0.002

SIDES = {"quick": {"periodic": [10, 20], "inlet": [10]},
         "medium": {"periodic": [10, 20, 40], "inlet": [10, 20]},
         "full": {"periodic": [10, 20, 40, 80], "inlet": [10, 20, 40]}}


def runs(mode):
    out = []
    for series, sides in SIDES[mode].items():
        for n in sides:
            if series == "periodic":
                every = max(2, int(n * n / NU) // 40 // 2 * 2)
                steps = 40 * every  # n^2/nu: residual exp(-2 pi^2 nu t / n^2) ~ 3e-9
                params = dict(n=n, collision="trt", tau=TAU, force=1e-6, steps=steps, diag=steps // 10, every=every)
                size = (n, n, 2)
                template = "periodic.scene.in"
            else:
                length = 8 * n
                # Stokes flow (Re = u n / nu = 0.2): steady after a few viscous times and the acoustic transients.
                every = max(2, int(4 * n * n / NU + 20 * length * 3 ** 0.5) // 20 // 2 * 2)
                steps = 20 * every
                params = dict(n=n, length=length, collision="trt", tau=TAU, u=U_IN, steps=steps, diag=steps // 10,
                              every=every)
                size = (n, n, length)
                template = "inlet.scene.in"
            out.append(dict(name=f"{series}_n{n}", series=series, template=template, params=params, size=size,
                            ranks=2 if n >= 20 else 1, settings=dict(n=n, collision="trt", tau=TAU)))
    return out


def tolerance(run, mode, quantity):
    n = run["settings"]["n"]
    # Second order in 1/n with halfway bounce-back: about 1 % at n = 10 from the corners of the section (TRT's
    # magic Lambda makes only the planar parabola exact). The inlet adds the compressibility of the pressure
    # gradient (density varies along the duct by 3 G L ~ 1 %) and the entrance length.
    if run["series"] == "periodic":
        return (0.02 if n <= 10 else 0.01), "second-order convergence, ~1 % at n = 10 from the duct corners"
    return (0.03 if n <= 10 else 0.02), "as periodic plus compressibility (density drop ~1 % along the duct) and entrance effects"


def _snapshots(work):
    files = sorted(glob.glob(os.path.join(work, "out", "duct_*.h5")))
    out = []
    for f in files:
        step = int(os.path.basename(f)[5:-3])
        with h5py.File(f, "r") as h5:
            out.append((step, h5["density"][...], h5["velocity"][...]))  # (nz, ny, nx), (nz, ny, nx, 3)
    return out


def _inlet_measures(rho, u, n):
    a = n / 2.0
    nz = rho.shape[0]
    flux = (rho * u[..., 2]).sum(axis=(1, 2))  # per section z
    p = (rho.mean(axis=(1, 2)) - 1.0) / 3.0
    z = np.arange(nz)
    mid = slice(nz // 4, 3 * nz // 4)
    G = -np.polyfit(z[mid], p[mid], 1)[0]
    rho_mid = rho[mid].mean()
    u_mean = flux[mid].mean() / (rho_mid * n * n)
    u_series = K * G * a * a / (rho_mid * NU)
    return flux, G, u_mean, u_series


def evaluate(run, work):
    n = run["settings"]["n"]
    a = n / 2.0
    snaps = _snapshots(work)
    step, rho, u = snaps[-1]
    assert step == run["params"]["steps"], f"last snapshot at {step}"
    extra = {}
    if run["series"] == "periodic":
        F = run["params"]["force"]
        history = [(s, u_[..., 2].mean()) for s, _, u_ in snaps]
        value = history[-1][1]
        reference = K * F * a * a / NU
        flux = (rho * u[..., 2]).sum(axis=(1, 2))
        worst = np.abs(flux / flux.mean() - 1).max()
    else:
        flux, G, value, reference = _inlet_measures(rho, u, n)
        history = [(s, _inlet_measures(r_, u_, n)[1]) for s, r_, u_ in snaps]
        worst = np.abs(flux / (U_IN * n * n) - 1).max()
        extra["G"] = f"{G:.4e}"
    final = history[-1][1]
    steady = next((s for i, (s, v) in enumerate(history)
                   if all(abs(w / final - 1) < 1e-3 for _, w in history[i:])), history[-1][0])
    extra["steps to steady"] = steady
    extra["worst section flux"] = f"{worst:.1e} (relative)"
    return [dict(quantity="mean velocity", value=float(value), reference=float(reference),
                 error=float(value / reference - 1), extra=extra)]
