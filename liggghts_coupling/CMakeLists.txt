# LIGGGHTS coupling: fix lbm_couple and the liggghts-lbm driver (see README.md here)
