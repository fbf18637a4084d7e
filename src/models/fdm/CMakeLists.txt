target_sources(artss_core PRIVATE fdm_atmos.c fdm_attitude.c fdm_earth.c fdm_elements.c fdm_ephem.c
               fdm_gravity.c fdm_igrf.c fdm_model.c fdm_orbit.c fdm_mass.c fdm_params.c fdm_srp.c)
