"""The coupling variants the validation cases run, one vocabulary: each name stands for the fix lbm_couple keywords
it sets besides the defaults (method psm, solid_operator noble, weighting B2), keyed as the fix spells them.
packed_bed (its case and the psm_variants study) and sphere_drag take their coupling variants from here, so that a
name means the same coupling in every case, run name and report."""

COUPLINGS = {
    "noble_B1": {"weighting": "B1"},
    "superposition_B2": {"solid_operator": "superposition"},
    "superposition_B1": {"solid_operator": "superposition", "weighting": "B1"},
    "bounce_back_step": {"solid_operator": "bounce_back", "weighting": "step"},
    "bounce_back_B3": {"solid_operator": "bounce_back", "weighting": "B3"},
    "mem": {"method": "mem"},
    "mem_interpolated": {"method": "mem", "mem_walls": "interpolated", "mem_cells": "no"},
    "mem_interpolated_cells": {"method": "mem", "mem_walls": "interpolated", "mem_cells": "yes"},
    "mem_central": {"method": "mem", "mem_walls": "central"},
}


def couplings(*names):
    """The entries `names` of COUPLINGS, in that order (a case's selection)."""
    return {n: COUPLINGS[n] for n in names}
