# Operations features: event files, anomalies, save/restore, recording, batch runs.
target_sources(artss_core PRIVATE evf_check.c evf_cond.c evf_parse.c evf_run.c anom.c snap.c snap_fleet.c rec.c rec_journal.c rec_profile.c rec_recover.c rec_store.c ops.c batch.c rec_export.c replay.c)
