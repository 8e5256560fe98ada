"""Shape templates for LBM-DEM grains: voxel I/O, generators, shape factors, multisphere clump fitting and the
LIGGGHTS writer. The command-line entry point is scripts/lbm-shapes; each job lives in its own module."""
