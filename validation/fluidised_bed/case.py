"""Liquid-fluidised bed: pressure drop against inlet velocity through minimum fluidisation, the velocity stepped up
and down (liggghts-lbm, method mem). bed.in pours N spheres (d = 8 cells, rho_p = 2 rho_f) in vacuum onto a
distributor, a LIGGGHTS wall two cells above the velocity inlet (the fluid passes it freely), in a column
periodic in x and y; a pressure outlet closes the top. Each velocity level (level.in) is one LIGGGHTS run that
continues the previous one from its restart file with the new inlet velocity (fix lbm_couple keeps its fluid in the
restart checkpoint; its bc may change at a restart, not during a run).

    zhi  pressure outlet            measured per level, over its last WINDOW LBM steps (block means of
    |   fluid                       every 5th LBM step): dP = p(H1) - p(H2) (entry 15, H1 between inlet and
    |   o O o O  bed (free spheres) distributor, H2 below the outlet), the median height of the solid (entry 16,
    |  O o O o O                    bed_height 0.5), the hydrodynamic force on the spheres (entry 6), the bottom
    ===== distributor (DEM wall)    layer's mean height; from the profile (one bin per lattice plane) the
    zlo  velocity inlet U           pressure gradient and solid fraction of the bed's interior

Quantities (evaluate() in analysis.py):
  - plateau dP A / W: the fluidised levels' (U >= 1.2 u_mf, up and down) mean pressure drop times the cross-section
    over the bed's buoyant weight W = N (rho_p - rho_f) V g: 1 when the fluid carries the whole bed (the force
    balance of the column); per level in the notes, with the channel diagnostic (analysis.channel_ratio).
  - packed-bed permeability: mu U / G of the ascending packed levels (those before the first level whose dP
    carries 0.8 of the weight), G the least-squares pressure gradient over
    the bed's interior planes (one diameter from the distributor and from the bed top), against Kozeny-Carman at
    the same planes' lattice voidage (Ergun's viscous term, 150 instead of 180, in the notes).
  - u_mf: where the Darcy line through the ascending packed levels' dP reaches the buoyant weight per area (the
    definition of Ergun's u_mf; the notes give it at the measured plateau too), against Ergun's u_mf at the bed's
    voidage eps = 1 - N V / (A H) at the last packed level, H = 2 (median height - distributor).
  - bed voidage at each ascending fluidised level against Richardson & Zaki's fluidisation form U = u_t eps^n
    (d/D = 0; u_t the unbounded terminal velocity from Schiller & Naumann, n(Re_t) as printed): the voidage of the
    bed's interior planes (one diameter from the distributor and from the bed top, as the permeability's), the
    homogeneous suspension the form describes; the whole bed's, 1 - N V / (A H), in the notes: it also counts the
    diffuse free surface and any gap below a lifted plug.
  - recorded: the hysteresis (descending packed levels' dP over the ascending ones' at the same U, and their
    voidages), the bottom layer's rise (its mean height over its start, in d), the hydrodynamic force over W.
The lattice pressure drop of the bed is (rho_p/rho_f - 1)(1 - eps) g H ~ 0.009 in lattice units (the fix's bed load
check, below its warning 0.01): the density under the bed rises by ~3 %; Mach 0.05 up to 2 u_mf, 0.11 at 4. Each
level starts
with the previous level's fluid: the inlet's step launches a pressure wave that rocks the bed (period ~600 LBM
steps here), and the column's compressibility sets the packed bed's pressure with a time constant ~3 nu L L_up / k
~ 500 steps: each level runs 4000 steps (6000 at the top) and is averaged over its last 2400 (four periods).
"""
from validation.drag_references import schiller_naumann, sphere_drag, terminal_velocity
from validation.packed_bed.case import staircase_bias

TITLE = "liquid-fluidised bed, velocity stepped up and down through u_mf: dP, u_mf, expansion (liggghts-lbm, mem)"
DESCRIPTION = ("N spheres d = 8 cells, rho_p = 2 rho_f, poured onto a distributor 2 cells above a velocity inlet, periodic "
               "sides, pressure outlet; tau 0.55 (nu 1/60 lattice), g such that the bed's lattice pressure drop is "
               "~0.009, Re_mf ~ 0.5, Ga 26; method mem, TRT, Hertz contacts (friction 0.3, restitution 0.3), 10 DEM "
               "steps per LBM step. The inlet velocity is stepped up, then down (one LIGGGHTS run per level, "
               "continued from the restart file); each level averaged over its last LBM steps.")
REFERENCE = ("Plateau: the bed's buoyant weight per area, N (rho_p - rho_f) V g / A. Packed: Kozeny-Carman, "
             "k = eps^3 d^2 / (180 (1 - eps)^2) (Carman 1937), Ergun 1952 for context. u_mf: Ergun's, at the "
             "simulated voidage (Kunii & Levenspiel 1991). Expansion: Richardson & Zaki 1954, U = u_t eps^n, "
             "d/D = 0, u_t from Schiller & Naumann 1933.")
THESIS = {}
ADVICE = ("method mem (with mem_cells, the default: the covered and fresh cells' momentum exchanged) runs a bed of "
          "150 free spheres (rho' 2, tau 0.55, d = 8) in contact stably through 12 velocity levels (Mach <= 0.10). "
          "Packed (5 d x 5 d, 150 spheres, lattice eps 0.396 inside): k +6.2 % from Kozeny-Carman (Ergun's 150: "
          "-11 %), linear in U to 0.7 u_mf; u_mf 1.06 mm/s, -10.9 % from Ergun's at the bed's eps 0.422. "
          "Fluidised: dP A / W = 0.995 / 1.000 at 1.2 / 1.9 u_mf, the bottom layer lifts and the interior expands "
          "as Richardson & Zaki (k = 1, n 3.34) predict, +1.3 / +1.4 / +4.9 % in eps at 1.9 / 2.8 / 3.8 u_mf "
          "(the whole bed from its median height +18 / +19 / +8 %: it counts the diffuse top); at 2.8 and 3.8 "
          "u_mf the flow opens a channel (the fastest column ~4x the mean velocity) and part of the bed rests on "
          "the distributor: dP A / W 0.978 / 0.973, and 0.84 / 0.80 on the way back down at 1.9 / 1.2 u_mf (the "
          "channel stays, 7x); the defluidised bed is looser (eps 0.46 for 0.42) and its dP 21 % lower "
          "(hysteresis). The plateau assertion fails on that (0.948; 0.928 without mem_cells). Put the "
          "distributor close to the inlet: with one diameter of free fluid below it the inflow gathered into the "
          "channel (plateau 0.84 instead of 0.93, packed k +12.5 %). Lubrication and friction 0.1 did not stop the "
          "channel, nor does a 6 d column (--full: plateau 0.92, 0.95 of the weight at 3.8 u_mf, 0.87 / 0.76 on "
          "the way down; its bed lifts as a plug at 1.9 u_mf, the interior still packed), nor d = 12 or tau 0.52 (one-off "
          "ladders: 0.88 and 0.86 back down at 1.9 u_mf), nor a perforated plate as the distributor (0.83 of the "
          "weight on the spheres back down), nor a 10 d column of 600 spheres (plateau 0.943). Friction holds part of "
          "the supported bed (one-off ladders without friction: plateau 0.967; psm noble 0.968, frictionless 0.979 "
          "but 2x u_mf); the bed coming down circulates as a spouted bed, spheres drawn into the channel.")

DX, DT = 1e-3, 1e-3  # m, s: a lattice velocity is 1 m/s, a lattice pressure 1000 Pa
RHO_F, RHO_P = 1000.0, 2000.0
D = 8e-3
NU = (0.55 - 0.5) / 3 * DX * DX / DT  # tau 0.55
G = 0.36  # m/s^2: the bed's lattice pressure drop ~0.009 (bed load line of the fix)
EVERY = 10  # DEM steps per LBM step: a Hertz contact (E 5e6 Pa) lasts ~10 DEM steps here
# The distributor, two cells above the inlet: with one diameter of free fluid below it, the inflow gathered
# into a channel through the bed at 3-4 u_mf (plateau 0.84 of the weight instead of 0.93, docs/validation_findings.md)
Z_D = 2e-3
SAMPLE = 100  # LBM steps per block mean and per profile row
WINDOW = {"quick": 1200, "medium": 2400, "full": 2400}  # LBM steps averaged at the end of each level
MATERIALS = """fix             m1 all property/global youngsModulus peratomtype {youngs}
fix             m2 all property/global poissonsRatio peratomtype 0.45
fix             m3 all property/global coefficientRestitution peratomtypepair 1 0.3
fix             m4 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        {dem_dt:.9g}"""
# The liquid bed's fluid, gravity, contacts and mem walls (halfway: interpolated ones gave the same plateau and
# expansion, docs/validation_findings.md); pour_g, pour_steps: the pour in vacuum before the first level.
# validation/gas_bed runs the same column with a gas-like set (its own dict).
LIQUID = dict(rho_p=RHO_P, tau=0.55, g=G, youngs="5.e6", pour_g=G, pour_steps=30000, mem_walls="halfway")
UP = [2.5e-4, 5e-4, 7.5e-4, 1.25e-3, 2e-3, 3e-3, 4e-3]
DOWN = [2e-3, 1.25e-3, 7.5e-4, 5e-4, 2.5e-4]
# (name, column width in d, column height in cells, spheres, [(inlet velocity m/s, LBM steps), ...])
PLAN = {
    # one packed level (~0.5 u_mf) and one fluidised (~2 u_mf) in a 3 d x 3 d column: ~40 s on one core
    "quick": [("N50_W3d", 3, 64, 50, [(5e-4, 2500), (2e-3, 2500)])],
    "medium": [("N150_W5d", 5, 96, 150, [(u, 6000 if u == UP[-1] else 4000) for u in UP + DOWN])],
}
PLAN["full"] = PLAN["medium"] + [("N216_W6d", 6, 96, 216, [(u, 6000 if u == UP[-1] else 4000) for u in UP + DOWN])]


def volume():
    return 3.14159265358979 / 6 * D ** 3


def terminal(rho_p=RHO_P):
    """(u_t, Re_t): the unbounded single sphere's terminal velocity, Schiller & Naumann."""
    weight = (rho_p - RHO_F) * volume() * G
    u_t = terminal_velocity(weight, lambda u: sphere_drag(u, D, NU, RHO_F, schiller_naumann), 1.0)
    return u_t, u_t * D / NU


def nu_of(phys):
    return (phys["tau"] - 0.5) / 3 * DX * DX / DT


def _levels(levels, planes, lz_m, phys):
    text = []
    with open(__file__.replace("case.py", "level.in")) as f:
        import string
        template = string.Template(f.read())
    materials = MATERIALS.format(dem_dt=DT / EVERY, youngs=phys["youngs"])
    for i, (u, steps) in enumerate(levels, start=1):
        text.append(template.substitute(
            level=i, previous=i - 1, u=f"{u:.9g}", steps=steps, materials=materials, z_d=Z_D, g=f"{phys['g']:.9g}",
            dx=DX, nu=f"{nu_of(phys):.10g}", dt=DT, every=EVERY, mem_walls=phys["mem_walls"], u_max=0.05, h1=Z_D / 2,
            h2=lz_m - 4 * DX, sample=SAMPLE, planes=planes, every_out=SAMPLE * EVERY, nevery=5 * EVERY, nrepeat=SAMPLE // 5,
            dem_steps=steps * EVERY))
    return "\n".join(text)


def _run(mode, name, width, planes, count, levels, phys=LIQUID, template="bed.in"):
    lx, lz = width * D, planes * DX
    params = dict(count=count, d_mm=D * 1e3, rho_p=phys["rho_p"], z_d=Z_D, lx=f"{lx:.9g}", lz=f"{lz:.9g}",
                  lz_pour=0.2, nu=f"{nu_of(phys):.10g}",
                  materials=MATERIALS.format(dem_dt=DT / EVERY, youngs=phys["youngs"]), pour_lo=Z_D + 4 * DX,
                  pour_hi=0.195, radius=D / 2, seed=32452867, g=f"{phys['pour_g']:.9g}",
                  pour_steps=phys["pour_steps"], bottom_top=Z_D + D, levels=_levels(levels, planes, lz, phys),
                  steps=sum(s for _, s in levels))
    params.update(levels_exact=levels, window=WINDOW[mode], area=lx * lx, height=lz, g_level=phys["g"])
    n = round(width * D / DX)
    settings = dict(d=8, width_d=width, N=count, tau=phys["tau"], rho_ratio=phys["rho_p"] / RHO_F, method="mem",
                    eps_nominal=0.40, levels=len(levels))
    return dict(name=name, series=f"{width} d x {width} d, {count} spheres", program="liggghts-lbm",
                template=template, params=params, size=(n, n, planes), ranks=1, settings=settings)


def runs(mode):
    return [_run(mode, *p) for p in PLAN[mode]]


PLATEAU = "plateau dP A / W"
FORCE = "hydrodynamic force / W (fluidised)"
PERMEABILITY = "packed-bed permeability (interior)"
U_MF = "u_mf"
VOIDAGE = "bed voidage at U = "  # + the level's velocity
RECORDED = ("hysteresis", "bottom layer")


def tolerance(run, mode, quantity):
    st = run["settings"]
    if quantity in (PLATEAU, FORCE):
        # Exact for a bed at rest on average with no support but the fluid (no walls: periodic sides; the fluid has
        # no gravity, the fix gives the spheres their buoyancy): dP A = total hydrodynamic force = W. Allowances:
        # the acoustic mode left in the window (amplitude ~10 % of dP, a window of whole periods of the estimate
        # leaves <= amplitude / (pi N) ~ 1 % for N >= 2 periods of a period known to 20 %), the spheres' momentum
        # change over the window (an expanding bed, centre of mass rising at <= 1e-3 U: < 0.5 %), the plane
        # averages interpolated at H1, H2 (< 0.5 %), a bed touching the distributor now and then (the fluid
        # carries the rest: 1 %). 0.03 in all (the tracker's target too).
        return 0.03, "0.03: force balance of the column (acoustic residue 1 % + bed momentum 0.5 % + plane " \
            "interpolation 0.5 % + distributor contacts 1 %)"
    if quantity == PERMEABILITY:
        # as packed_bed's mem beds: Kozeny-Carman's scatter (0.15) and the staircase's second-order bias at the
        # nominal voidage of a poured bed; the packed level's pressure still rising by e^-(1600/600) ~ 7 % of its
        # step over the window's start (the compressibility time constant) lowers G: the band's top widened by
        # that in quick (a 2500-step level from rest), by 1 % in medium (4000 steps)
        rise = 0.07 if mode == "quick" else 0.01
        hi = 0.15 + staircase_bias(st["eps_nominal"], st["d"]) + rise
        return (-0.15, round(hi, 3)), "-0.15 ... 0.15 (KC's scatter) + 1.5 / (8 R_h^2) (MEM staircase, packed_bed) " \
            f"+ {rise} (pressure still settling)"
    if quantity == U_MF:
        # viscous regime (Re_mf < 1: Ergun's inertial term ~1 % of the viscous one), u_mf ~ k: Ergun's own scatter
        # for random sphere beds, 150 against Carman's 180 (17 %): 0.15 (the tracker's target)
        return 0.15, "0.15: Ergun's scatter in k (150 vs Carman's 180), u_mf ~ k at Re_mf < 1"
    if quantity.startswith(VOIDAGE) and mode == "quick":
        return None, "not asserted: a 2500-step level has not finished expanding"
    if quantity.startswith(VOIDAGE):
        # Richardson & Zaki's fit scatter, worst 6.75 % in U -> 2 % in eps (n ~ 3.3); resolved random suspensions
        # settle with k = 0.86 ... 0.92 (Yin & Koch 2007) below RZ's k = 1, so a resolved bed expands more, by
        # k^(-1/n) - 1 = +2.5 ... +4.7 %: the band's centre is 0 ... +0.05; the sphere's radius (+-0.2 cells,
        # drag ~ a at Re < 1, 2.5 %, / n) 1 %; the interior planes' solid fraction, a window's time mean over the
        # ~100 spheres between bounds set by the median height (+-0.25 d of a ~4 d interior in a bed whose voidage
        # grows towards its top): 4 % of eps. Not steady: no allowance (the notes give the drift).
        return (-0.07, 0.12), "-0.07 ... +0.12: RZ scatter 0.02 + resolved k < 1 (0 ... +0.05) + radius 0.01 + " \
            "interior planes' sampling and bounds 0.04"
    return None, "recorded"


def evaluate(run, work):
    # imported here, not at the top: analysis.py reads this module's constants
    from validation.fluidised_bed.analysis import evaluate_bed
    return evaluate_bed(run, work)


def figure(records, out_dir):
    """The report's plot of dP and voidage against U (curve_plot.py, which reads this module's constants)."""
    from validation.fluidised_bed.curve_plot import figure as draw
    return draw(records, out_dir)


DERIVED_TITLE = "Levels (time averages over the last LBM steps of each level)"


def derived(records):
    lines = []
    for r in records:
        if r["quantity"] != PLATEAU or "_levels" not in r["extra"]:
            continue
        lines.append(f"{r['name']}: level, U [m/s], dP [Pa] (+- block s.e., drift), dP A / W, force / W, "
                     "median height z50 [mm], bed voidage, interior voidage, interior k / k_KC, bottom layer "
                     "mean height [mm], max Mach, channel (the fastest column's u_z over the mean, bed interior, "
                     "end of level)")
        for x in r["extra"]["_levels"]:
            k_ratio = RHO_F * NU * x["u"] / x["grad"] * 180 * (1 - x["eps_in"]) ** 2 / (x["eps_in"] ** 3 * D ** 2)
            lines.append(f"{r['name']} {x['level']} ({'up' if x['up'] else 'down'}): U {x['u']:g}, dP "
                         f"{x['dp']:.4f} (+-{x['dp_sem']:.4f}, {100 * x['drift']:+.2f} %), {x['dpA_W']:.4f}, "
                         f"{x['force_W']:.4f}, {1e3 * x['z50']:.2f}, {x['eps_bed']:.4f}, {x['eps_in']:.4f}, "
                         f"{k_ratio:.3f}, {1e3 * x['z_bottom']:.2f}, {x['mach']:.4f}, "
                         f"{x.get('channel', float('nan')):.1f}")
    return lines
