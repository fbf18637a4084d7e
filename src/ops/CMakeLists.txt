# Operations features: event files, anomalies, save/restore, recording, batch runs.
target_sources(artss_core PRIVATE evf_cond.c evf_parse.c evf_run.c anom.c snap.c rec.c ops.c batch.c rec_export.c)
